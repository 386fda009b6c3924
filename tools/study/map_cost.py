#!/usr/bin/python3
"""What a sweep costs, point by point, from runs like its own (docs/study.md, The phase map).

  tools/study/map_cost.py SWEEP.yaml --measured RESULT.h5 [RESULT.h5 ...] [--exponent B] [--time cpu] [--gyrify PATH]

Fits wall = a cells^b (one rank) to the measured result files (each: its mesh's cell count and
its total wall time; they should be runs like the sweep's: the same stop and observables; with
--exponent, b is given and a fitted, to see how far a prediction beyond the measured meshes
depends on it), then
asks `gyrify check` for the cell count and estimated memory of every distinct mesh of the sweep
(the seed does not change it) and prints per point the predicted core-seconds, and for the whole
sweep the core-hours (one rank per point), the largest point and a SLURM plan: array size, time
per task with a margin of 2, memory per task. Predictions beyond the largest measured mesh are
marked as extrapolated.
"""
import argparse
import math
import os
import re
import subprocess
import sys

if not __package__:  # run as a file: import tools/ as the package it is (tools/README.md)
    _folder = os.path.dirname(os.path.dirname(os.path.realpath(__file__)))
    sys.path.insert(0, os.path.dirname(_folder))
    __package__ = os.path.basename(_folder) + ".study"
from .. import gyrify_result as gr  # noqa: E402
from .._require import add_gyrify_option, require  # noqa: E402

np, yaml, _ = require("numpy", "yaml", "h5py")


def measured(paths, kind="wall"):
    """(cells, seconds) of the converged runs: the wall time, or with kind "cpu" the CPU time of
    all ranks (the core-seconds, which a shared machine disturbs less)."""
    cells, wall = [], []
    for p in paths:
        with gr.Result(p) as r:
            if gr.run_status(r.status) != gr.status.converged:
                continue
            cells.append(int(r.file[gr.dataset.mesh_cells].shape[0]))
            cpu = float(r.attr(gr.attribute.cpu_seconds, "nan")) * int(r.attr(gr.attribute.ranks, 1))
            wall.append(cpu if kind == "cpu" else r.timings()["total"])
    return np.array(cells, float), np.array(wall, float)


def points(args):
    """(parameters text, --set list) of every point, from gyrify sweep expand --dry-run."""
    out = subprocess.run([args.gyrify, "sweep", "expand", args.sweep, "--dry-run"], capture_output=True, text=True,
                         check=True).stdout
    with open(args.sweep) as f:
        spec = yaml.safe_load(f)
    base = [f"{k}={v}" for k, v in (spec.get("set") or {}).items()]
    rows = []
    for line in out.splitlines():
        m = re.match(r"\s+\d+\s+[0-9a-f]{16}\s+(.*)$", line)
        if m:
            params = [kv.strip() for kv in m.group(1).split(", ")]
            rows.append((m.group(1), base + params))
    return spec, rows


def mesh_of(gyrify, scene, sets):
    """(cells, estimated peak bytes) of a point's mesh (scene with the --set list `sets`) from gyrify check."""
    t0 = next(float(s.split("=")[1]) for s in sets if s.startswith("geometry.thickness.base="))
    cmd = [gyrify, "check", scene]
    for s in sets:
        if s.startswith("A_over_T0="):  # the sweep's derived axis: the amplitude in cm
            s = f"geometry.thickness.amplitude={float(s.split('=')[1]) * t0:.10g}"
        if not s.startswith("effects.noise.seed="):
            cmd += ["--set", s]
    out = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
    cells = int(re.search(r"^cells: (\d+)", out, re.M).group(1))
    peak = re.search(r"estimated peak: ([0-9.]+) (\w+)", out)
    scale = {"KiB": 2 ** 10, "MiB": 2 ** 20, "GiB": 2 ** 30, "TiB": 2 ** 40}
    return cells, float(peak.group(1)) * scale.get(peak.group(2), 1)


def fit(cells, seconds, exponent=None):
    """(a, b) of seconds = a cells^b, least squares in the logarithms (b given: a alone)."""
    cells, seconds = np.asarray(cells, float), np.asarray(seconds, float)
    if exponent is None:
        b, log_a = np.polyfit(np.log(cells), np.log(seconds), 1)
    else:
        b, log_a = exponent, float(np.mean(np.log(seconds) - exponent * np.log(cells)))
    return math.exp(log_a), b


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("sweep")
    ap.add_argument("--measured", nargs="+", required=True)
    ap.add_argument("--exponent", type=float, help="b of wall = a cells^b, given instead of fitted")
    ap.add_argument("--time", choices=("wall", "cpu"), default="wall",
                    help="fit the runs' wall time (default) or their CPU time of all ranks")
    add_gyrify_option(ap)
    args = ap.parse_args()
    cells, wall = measured(args.measured, args.time)
    if len(cells) < 2:
        sys.exit("tools/study/map_cost.py: need at least two converged measured runs")
    a, b = fit(cells, wall, args.exponent)
    print(f"fit over {len(cells)} runs ({int(cells.min())} to {int(cells.max())} cells): "
          f"{args.time} = {a:.3g} s x cells^{b:.3f} on one rank")
    spec, rows = points(args)
    scene = os.path.join(os.path.dirname(os.path.abspath(args.sweep)), spec["scene"])
    sizes = {}
    total, largest = 0.0, (0.0, None, 0, 0.0)
    beyond = 0
    for params, sets in rows:
        key = tuple(s for s in sets if not s.startswith("effects.noise.seed="))
        if key not in sizes:
            sizes[key] = mesh_of(args.gyrify, scene, sets)
        n, peak = sizes[key]
        seconds = a * n ** b
        beyond += n > cells.max()
        print(f"  {params}: {n} cells, {seconds:.0f} s{' (extrapolated)' if n > cells.max() else ''}")
        total += seconds
        if seconds > largest[0]:
            largest = (seconds, params, n, peak)
    seconds, params, n, peak = largest
    print(f"{len(rows)} points, {len(sizes)} distinct meshes; {beyond} beyond the largest measured mesh (extrapolated)")
    print(f"total: {total / 3600:.1f} core-hours on one rank per point ({total / 3600 / 2:.1f} h on 2 cores here)")
    print(f"largest point: {params}: {n} cells, {seconds / 3600:.2f} h, estimated peak {peak / 2 ** 30:.1f} GiB")
    print(f"SLURM plan: --array=0-{len(rows) - 1}, time per task {2 * seconds / 3600:.1f} h (twice the largest) on "
          f"one rank, --mem={math.ceil(1.5 * peak / 2 ** 30)}G (1.5 x the largest estimated peak)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
