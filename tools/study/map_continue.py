#!/usr/bin/python3
"""Continue the study's phase map: run the points its ledger lacks, row by row (docs/phase_map.md).

  tools/study/map_continue.py [--output DIR] [--T0 V ...] [-j N] [--dry-run] [--gyrify PATH]

The map (configs/sweeps/phase_map_paper*.yaml, 90 points, a few hundred runs) takes more core-hours
than one sitting, and a machine need not keep its files from one sitting to the next. What has been
run is the ledger docs/data/phase_map_runs.csv (tools/study/phase_map.py). For each row of the map
(T0 from the thickest, the cheapest, down; with --T0 only those rows) and each of its sweep
files, this writes a copy narrowed to the points the ledger lacks (`combine: zip` over those points:
the same scene, settings, seeds and meshes) into DIR/narrowed (default build/phase_map), runs it
there with `gyrify sweep run -j N` (which resumes a copy interrupted in the same DIR), first
printing its predicted core-hours (core-seconds = a cells^b fitted to the ledger's runs of the
same kind, with and without theta_bifurcation's search, each point's mesh from `gyrify check`),
and after each such sweep reduces DIR's runs and the ledger with tools/study/phase_map.py (and
decides the conjecture again on the map, tools/study/thickness_gradient.py --map), so the
ledger, the map and its figures in docs/ grow row by row; committing docs/ keeps them. --dry-run prints the runs a row
would make, each with its mesh and predicted core-seconds, and runs nothing.

Seeds 2 and 3 (phase_map_paper_seeds.yaml) are run only where they can move theta_c, decided from
the row's seed-1 runs once they are in the ledger (so a dry run of a row not yet begun lists none):
where seed 1 does not snap at the end of its unfolded branch (the folds grow past a bifurcation,
A/T0 <= 0.1 to 0.5 on the rows measured), and at the first A/T0 of the row where it does, to check
the bound the other snapping points take (phase_map.seeds_wanted, docs/phase_map.md, The seeds).
Seed 1 on k = 4 (phase_map_paper_refine.yaml) is run only where a point's bar from k = 2 and 3
exceeds its target once the seeds are in, or its two meshes disagree on the snap, and k = 5, then
6, where the bar from the two finest still exceeds it (phase_map.refinement_wanted,
docs/phase_map.md, The refinement where a bar needs it). Exit status: 0; 1 when gyrify or the reduction fails.
"""
import argparse
import hashlib
import itertools
import math
import os
import subprocess
import sys

if not __package__:  # run as a file: import tools/ as the package it is (tools/README.md)
    _folder = os.path.dirname(os.path.dirname(os.path.realpath(__file__)))
    sys.path.insert(0, os.path.dirname(_folder))
    __package__ = os.path.basename(_folder) + ".study"
from .. import gyrify_result as gr  # noqa: E402
from .._require import add_gyrify_option, checkout, require  # noqa: E402
from . import map_cost, phase_map  # noqa: E402

yaml = require("yaml")

SWEEPS = os.path.join(checkout(), "configs", "sweeps")
LEDGER = os.path.join(checkout(), "docs", "data", "phase_map_runs.csv")
KEYS = {"geometry.thickness.base": "T0", "A_over_T0": "A_over_T0", "effects.noise.seed": "seed",
        "mesh.cells_across": "k"}
WHOLE = ("effects.noise.seed", "mesh.cells_across")


def sweep_file(name):
    """The sweep's spec, its scene made absolute (the narrowed copies live elsewhere)."""
    with open(os.path.join(SWEEPS, name + ".yaml")) as f:
        spec = yaml.safe_load(f)
    spec["scene"] = os.path.normpath(os.path.join(SWEEPS, spec["scene"]))
    return spec


def points(spec):
    """[{axis key: value}] of a product sweep over the map's four axes."""
    axes = [(a["key"], [int(v) if a["key"] in WHOLE else v for v in phase_map.axis_values(a)]) for a in spec["axes"]]
    if spec.get("combine", "product") != "product" or sorted(k for k, _ in axes) != sorted(KEYS):
        sys.exit("tools/study/map_continue.py: the map's sweeps are products over " + ", ".join(KEYS))
    return [dict(zip((k for k, _ in axes), values)) for values in itertools.product(*(v for _, v in axes))]


def ledger_key(point):
    return phase_map.run_key({KEYS[k]: v for k, v in point.items()})


def narrowed(name, spec, missing, T0, folder):
    """Writes the copy of sweep `name` holding the missing points of row T0; its path. Its name and
    output folder carry a digest of those points: the same runs asked for again (an interrupted
    sitting) resume in the same folder, other runs of the row get their own, so no run's result
    takes the place of another's."""
    digest = hashlib.sha1(repr(sorted(ledger_key(p) for p in missing)).encode()).hexdigest()[:8]
    stem = f"{name}_T0_{T0:.2f}_{digest}"
    copy = dict(spec, combine="zip", output=f"sweeps/{stem}")
    copy["axes"] = [{"key": key, "values": [p[key] for p in missing]} for key in KEYS]
    os.makedirs(os.path.join(folder, "narrowed"), exist_ok=True)
    path = os.path.join(folder, "narrowed", stem + ".yaml")
    with open(path + ".partial", "w") as f:
        yaml.safe_dump(copy, f, sort_keys=False)
    os.replace(path + ".partial", path)
    return path


def missing(spec, T0, done):
    """The points of row T0 of a sweep whose run keys (phase_map.run_key) are not in `done`."""
    return [p for p in points(spec) if abs(p["geometry.thickness.base"] - T0) < 1e-9 and ledger_key(p) not in done]


def with_search(spec):
    return "bifurcation" in spec["set"].get("observables.compute", [])


def cost_model(ledger):
    """{with theta_bifurcation's search?: (a, b)} of core-seconds = a cells^b over the ledger's
    converged runs of each kind (those with a search cost about twice as much)."""
    model = {}
    for search in (True, False):
        runs = [r for r in ledger if (r["bifurcation_seconds"] > 0) == search and r["status"] == "converged"]
        if len(runs) >= 2:
            model[search] = map_cost.fit([r["cells"] for r in runs], [r["core_seconds"] for r in runs])
    return model


def predicted(spec, missing_points, model, args):
    """[(point, cells, predicted core-seconds or NaN)] from each point's mesh (gyrify check)."""
    a, b = model.get(with_search(spec), (math.nan, 1.0))
    out = []
    for p in missing_points:
        sets = [f"{k}={v}" for k, v in spec["set"].items()] + [f"{k}={v}" for k, v in p.items()]
        cells, _ = map_cost.mesh_of(args.gyrify, spec["scene"], sets)
        out.append((p, cells, a * cells ** b))
    return out


# The sweeps run only at the points a rule of phase_map asks for, from the row's runs in the ledger
# (p_min: the lowest orders of convergence the refinement's bars assume): {A/T0: the one k to run
# there, or None for every k of the sweep}.
ONLY_WHERE = {"phase_map_paper_seeds": lambda points, T0, p_min: dict.fromkeys(phase_map.seeds_wanted(points, T0)),
              "phase_map_paper_refine": lambda points, T0, p_min: phase_map.refinement_wanted(points, p_min, T0)}


def wanted(name, spec, T0, ledger, p_min=None, A_over_T0=None):
    """The runs of row T0 of the sweep `name` (with A_over_T0, of that point alone) that the map
    still needs: those the ledger lacks, and of the seeds' and the refinement's sweeps only at the
    points their rule asks for (ONLY_WHERE; p_min by default the ledger's lowest orders)."""
    needed = missing(spec, T0, {phase_map.run_key(r) for r in ledger})
    if A_over_T0 is not None:
        needed = [p for p in needed if abs(p["A_over_T0"] - A_over_T0) < 1e-9]
    if name in ONLY_WHERE:
        points = phase_map.group_points(ledger)
        p_min = p_min or phase_map.lowest_orders(phase_map.orders(points))
        want = ONLY_WHERE[name](points, T0, p_min)
        needed = [p for p in needed for a, k in want.items()
                  if abs(p["A_over_T0"] - a) < 1e-9 and k in (None, p["mesh.cells_across"])]
    return needed


def run_narrowed(name, spec, points, T0, folder, jobs, gyrify):
    """Runs the copy of sweep `name` narrowed to `points` in folder (gyrify sweep run, which resumes
    one interrupted there); exits when gyrify fails."""
    cmd = [gyrify, "sweep", "run", narrowed(name, spec, points, T0, folder), "-j", str(jobs), "--quiet"]
    code = subprocess.call(cmd, cwd=folder)
    if code not in (0, gr.exit_code.failed):
        sys.exit(f"{os.path.relpath(sys.argv[0])}: {' '.join(cmd)} exited with {code}")


def announce(name, T0, costs, dry_run):
    total = sum(c for _, _, c in costs) / 3600
    print(f"T0 = {T0:g}: {name}: {len(costs)} runs, "
          + (f"predicted {total:.2f} core-hours" if math.isfinite(total) else
             "not predicted (the ledger has no run of this kind yet)"), flush=True)
    for p, cells, seconds in costs if dry_run else []:
        print(f"  A/T0 = {p['A_over_T0']:g}, seed {p['effects.noise.seed']}, k = {p['mesh.cells_across']}: "
              f"{cells} cells, {seconds:.0f} core-seconds")


def repeat(run_once):
    """Calls run_once() (the run keys it ran) again while it runs new ones: a refined point may ask
    for the next mesh of its family; asking for a run again (one that left no result) ends it."""
    ran = set()
    while True:
        new = run_once()
        if not new or new & ran:
            return
        ran |= new


def run_sweep(name, spec, T0, args):
    """Runs what row T0 of one sweep still needs, then adds it to the ledger (phase_map.py); the run
    keys it ran (a refined point may then ask for the next mesh), empty when none."""
    ledger = phase_map.read_ledger(LEDGER)
    points = wanted(name, spec, T0, ledger)
    if not points:
        return set()
    announce(name, T0, predicted(spec, points, cost_model(ledger), args), args.dry_run)
    if args.dry_run:
        return set()
    run_narrowed(name, spec, points, T0, args.output, args.j, args.gyrify)
    here = os.path.dirname(os.path.realpath(__file__))
    for reduce in ([sys.executable, os.path.join(here, "phase_map.py"), "--runs", args.output],
                   [sys.executable, os.path.join(here, "thickness_gradient.py"), "--map"]):
        if subprocess.call(reduce, stdout=subprocess.DEVNULL) != 0:
            sys.exit("tools/study/map_continue.py: the reduction failed: " + " ".join(reduce))
    return {ledger_key(p) for p in points}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--output", default=os.path.join(checkout(), "build", "phase_map"), metavar="DIR")
    ap.add_argument("--T0", type=float, action="append", help="only this row (repeatable)")
    ap.add_argument("-j", type=int, default=2, help="runs at once (one rank each; default 2)")
    ap.add_argument("--dry-run", action="store_true")
    add_gyrify_option(ap)
    args = ap.parse_args(argv)
    os.makedirs(args.output, exist_ok=True)
    specs = {name: sweep_file(name) for name in phase_map.SWEEPS}
    rows = next(phase_map.axis_values(a) for a in specs[phase_map.SWEEPS[0]]["axes"]
                if a["key"] == "geometry.thickness.base")
    for T0 in rows if not args.T0 else [v for v in rows if any(abs(v - t) < 1e-9 for t in args.T0)]:
        for name, spec in specs.items():
            repeat(lambda: run_sweep(name, spec, T0, args))
    return 0


if __name__ == "__main__":
    sys.exit(main())
