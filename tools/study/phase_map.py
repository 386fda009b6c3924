#!/usr/bin/python3
"""The study's phase map with its error bars, from the runs of its three sweeps (docs/phase_map.md).

  tools/study/phase_map.py [--runs DIR] [--data DIR] [--figures DIR]

DIR of --runs (default: the working folder) holds, in DIR/sweeps, the folders that `gyrify sweep
run` fills for configs/sweeps/phase_map_paper.yaml (seed 1 on k = 2 and 3 square cells across the
thinnest cortex, with theta_bifurcation), phase_map_paper_seeds.yaml (seeds 2 and 3 on k = 2) and
phase_map_paper_order.yaml (seed 1 on k = 4 at twelve points), or for copies of them narrowed to
some of their points (every folder there with a manifest.yaml is read). The map is computed over
several sittings, on machines that need not keep their files: the runs of earlier sittings are
the ledger --data/phase_map_runs.csv, which is read first and to which the runs found are added
(a run found replaces the ledger's of the same point, seed and mesh). Points not yet run are left
out, so the tool can follow a map that is still being computed. Writes into --data (default
docs/data):
  phase_map.csv         one row per (T0, A/T0): theta_c, theta_c_error, theta_c_spread,
                        theta_bifurcation, theta_bifurcation_error, cells, core_seconds
  phase_map_runs.csv    the ledger: every run, its mesh, theta_c and theta_bifurcation with their
                        brackets (9 digits), its cost, the engine (git hash) that ran it
  phase_map_orders.csv  the observed orders of convergence where three meshes exist
into --figures (default docs/img) phase_map_theta_c.png (the map and the cuts at fixed T0 with
their error bars), and the tables, orders and cost into the map:begin / map:end section of --report
(default docs/phase_map.md), and the study's claims, each marked reproduced or not, into the
claims:begin / claims:end section of --claims (default docs/study.md); it prints the cost by T0,
by mesh and by phase of the run.

The error bars (docs/phase_map.md, The error bars). On a self-similar family the value on cells h
is v(h) = v + C h^p + ..., with p at least the lowest order p_min the family shows. Between the two
finest meshes (ratio r of their cell sizes, values v_c and v_f, each known to its bracket w_c, w_f:
theta_c's onset bracket, theta_bifurcation's bisection bracket) the converged value lies in
  [v_f, v_f + c],  c = (v_f - v_c) / (r^p_min - 1),
widened by the brackets (w_f, and (w_c + w_f) / (r^p_min - 1) on c). The quoted value is that
interval's midpoint and the discretisation error its half-width. p_min is the lowest order observed
at the points with three meshes (phase_map_orders.csv), else the method's (ORDER_IF_UNMEASURED).
theta_c also depends on the perturbation's seed: each seed's value on k = 2 is moved by seed 1's
discretisation correction; theta_c is the midpoint of those, theta_c_spread their range, and
theta_c_error = discretisation error + spread / 2 + the largest k = 2 bracket of seeds 2 and 3
(bounds added, not in quadrature: every seed's converged value lies inside the bar).
"""
import argparse
import csv
import glob
import math
import os
import sys

if not __package__:  # run as a file: import tools/ as the package it is (tools/README.md)
    _folder = os.path.dirname(os.path.dirname(os.path.realpath(__file__)))
    sys.path.insert(0, os.path.dirname(_folder))
    __package__ = os.path.basename(_folder) + ".study"
from .. import gyrify_result as gr  # noqa: E402
from .._require import checkout, pyplot, require  # noqa: E402
from . import element_order  # noqa: E402

np, yaml, _ = require("numpy", "yaml", "h5py")

SWEEPS = ("phase_map_paper", "phase_map_paper_seeds", "phase_map_paper_order", "phase_map_paper_refine")
# The map's targets for the error bars (docs/phase_map.md, The error bars); a point above either
# takes seed 1 on the next mesh of its family, up to the refinement sweep's finest (refinement_wanted).
TARGET_ERRORS = {"theta_c": 0.005, "theta_bifurcation": 0.002}
# The orders assumed where no point has three meshes: theta_c 2 (docs/accuracy.md measured 2.3 to
# 2.7 on biquadratic cells), theta_bifurcation 4 (the energy's h^(2p), measured 4.00).
ORDER_IF_UNMEASURED = {"theta_c": 2.0, "theta_bifurcation": 4.0}
MAP_COLUMNS = ("T0", "A_over_T0", "theta_c", "theta_c_error", "theta_c_spread", "theta_bifurcation",
               "theta_bifurcation_error", "cells", "core_seconds")
RUN_COLUMNS = ("T0", "A_over_T0", "seed", "k", "cells", "unknowns", "theta_c", "theta_c_low", "theta_c_high",
               "theta_bifurcation", "theta_bifurcation_low", "theta_bifurcation_high", "steps", "newton",
               "core_seconds", "stable_branch_seconds", "onset_seconds", "bifurcation_seconds", "status", "engine")
ORDER_COLUMNS = ("T0", "A_over_T0", "order_theta_c", "order_theta_bifurcation")
NAN = math.nan


def point_key(T0, a):
    return (round(float(T0), 6), round(float(a), 6))


def resumed_theta(result):
    """The growth at the run's last resumption from a checkpoint (its `resumed_at` entries read
    "theta = V (date, N ranks)", separated by "; "), or None for a run that was never interrupted."""
    entries = str(result.attr(gr.attribute.resumed_at, "")).strip()
    if not entries:
        return None
    return float(entries.split(";")[-1].split("theta =")[1].split("(")[0])


def read_run(path):
    """What the map needs of one finished run's result file. A resumed run's timings and CPU time are
    its last process's (docs/sweeps.md); the steps it had taken before the resumption keep their
    wall seconds, which are added at that process's share of the CPU (what an earlier process spent
    beyond its steps, a theta_c bracket before the checkpoint, is not recorded and not counted)."""
    with gr.Result(path) as r:
        at = gr.attribute
        times = r.timings()
        theta = r.steps(gr.step.theta)
        wall = r.steps(gr.step.wall_seconds)
        low = float(r.attr(at.theta_c_low, NAN))
        stable = float(np.sum(wall[theta <= low])) if math.isfinite(low) else NAN
        resumed = resumed_theta(r)
        before = float(np.sum(wall[theta <= resumed + 1e-9])) if resumed is not None else 0.0
        wall_last = times.get(gr.timing.total, NAN)
        share = float(r.attr(at.cpu_seconds, NAN)) * int(r.attr(at.ranks, 1)) / wall_last  # CPU per wall second
        wall_total = wall_last + before
        core = wall_total * share  # the phases are timed in wall seconds: each gets its share of the CPU time
        bif = times.get(gr.timing.bifurcation, 0.0)
        cells = int(r.file[gr.dataset.mesh_cells].shape[0])
        nodes = int(r.file[gr.dataset.mesh_nodes].shape[0])
        return dict(cells=cells, unknowns=2 * nodes, theta_c=r.theta_c, theta_c_low=low,
                    theta_c_high=float(r.attr(at.theta_c_high, NAN)), theta_bifurcation=r.theta_bifurcation,
                    theta_bifurcation_low=float(r.attr(at.theta_bifurcation_low, NAN)),
                    theta_bifurcation_high=float(r.attr(at.theta_bifurcation_high, NAN)),
                    steps=int(r.attr(at.accepted_steps, 0)), newton=int(np.sum(r.steps(gr.step.newton_iterations))),
                    core_seconds=core, stable_branch_seconds=stable * share,
                    onset_seconds=(wall_total - bif - stable) * share, bifurcation_seconds=bif * share,
                    status=r.status, engine=str(r.attr(at.git_hash, "")))


def axis_values(axis):
    """The values of a sweep axis ({key, values} or {key, range: {from, to, step}})."""
    if "values" in axis:
        return [float(v) for v in axis["values"]]
    r = axis["range"]
    n = int(round((r["to"] - r["from"]) / r["step"])) + 1
    return [round(r["from"] + i * r["step"], 9) for i in range(n)]


def read_ledger(path):
    """[run dict] of a phase_map_runs.csv (the runs of earlier sittings); [] without the file."""
    if not os.path.exists(path):
        return []
    whole = ("seed", "k", "cells", "unknowns", "steps", "newton")
    with open(path) as f:
        return [{k: (v if k in ("status", "engine") else int(v) if k in whole else float(v)) for k, v in r.items()}
                for r in csv.DictReader(f)]


def run_key(run):
    return point_key(run["T0"], run["A_over_T0"]) + (run["seed"], run["k"])


def merged(found, ledger):
    """The runs found, and those of the ledger that were not run again (sorted by point, seed, mesh)."""
    runs = {run_key(r): r for r in ledger}
    runs.update({run_key(r): r for r in found})
    return [runs[key] for key in sorted(runs)]


def sweep_runs(folder):
    """[run dict] of one sweep folder's finished points (manifest order)."""
    manifest = os.path.join(folder, "manifest.yaml")
    if not os.path.exists(manifest):
        return []
    with open(manifest) as f:
        points = yaml.safe_load(f)["points"]
    runs = []
    for p in points:
        path = os.path.join(folder, p["result"])
        if not os.path.exists(path):
            continue
        q = p["parameters"]
        run = dict(T0=float(q["geometry.thickness.base"]), A_over_T0=float(q["A_over_T0"]),
                   seed=int(q["effects.noise.seed"]), k=int(q["mesh.cells_across"]))
        run.update(read_run(path))
        runs.append(run)
    return runs


def half_width(run, name):
    w = 0.5 * (run[name + "_high"] - run[name + "_low"])
    return w if math.isfinite(w) else 0.0


def converged_interval(coarse, fine, name, order):
    """[lo, hi] holding the converged value of `name` from two runs of the family (coarse, fine)."""
    g = (fine["k"] / coarse["k"]) ** order - 1.0
    w_c, w_f = half_width(coarse, name), half_width(fine, name)
    c = (fine[name] - coarse[name]) / g
    d = (w_c + w_f) / g
    return fine[name] - w_f + min(0.0, c - d), fine[name] + w_f + max(0.0, c + d)


# An order is read only from differences this many times the brackets they could come from.
BRACKETS_APART = 3.0


def observed_order(runs, name):
    """The order p of v(k) = v + C k^-p through three runs of k = 2, 3, 4; NaN if they are not
    monotone, or if a difference is within BRACKETS_APART times the two values' brackets (the
    brackets, not the mesh, would set the order)."""
    v = [r[name] for r in runs]
    w = [half_width(r, name) for r in runs]
    if min(abs(v[0] - v[1]) / (w[0] + w[1] + 1e-300), abs(v[1] - v[2]) / (w[1] + w[2] + 1e-300)) < BRACKETS_APART:
        return NAN
    return element_order.richardson(runs, name)[2]  # NaN unless monotone with an order in [0.25, 8]


def group_points(runs):
    points = {}
    for r in runs:
        points.setdefault(point_key(r["T0"], r["A_over_T0"]), []).append(r)
    return points


def orders(points):
    """[(T0, A/T0, order of theta_c, of theta_bifurcation)] where seed 1 has k = 2, 3 and 4 (finer
    meshes of a refined point aside) and the
    three agree on whether the body snaps at its limit point: where they do not, the coarse mesh
    is on another branch's side (theta_bifurcation a limit point there, a bifurcation below it on the
    finer meshes), and no order of one value joins them."""
    rows = []
    for (T0, a), runs in sorted(points.items()):
        family = sorted((r for r in runs if r["seed"] == 1 and r["k"] <= 4), key=lambda r: r["k"])
        if [r["k"] for r in family] == [2, 3, 4] and len({snaps_at_limit_point(r) for r in family}) == 1:
            rows.append((T0, a, observed_order(family, "theta_c"), observed_order(family, "theta_bifurcation")))
    return rows


def lowest_orders(order_rows):
    """p_min of each quantity: the lowest order observed, else ORDER_IF_UNMEASURED."""
    found = {}
    for i, name in ((2, "theta_c"), (3, "theta_bifurcation")):
        values = [row[i] for row in order_rows if math.isfinite(row[i])]
        found[name] = min(values) if values else ORDER_IF_UNMEASURED[name]
    return found


def snaps_at_limit_point(run):
    """Whether the run's theta_c lies at the end of its unfolded branch: the brackets of theta_c and
    theta_bifurcation overlap (an uneven cortex snaps there; docs/phase_map.md, The seeds)."""
    touch = 1e-9
    return (run["theta_c_low"] <= run["theta_bifurcation_high"] + touch
            and run["theta_bifurcation_low"] <= run["theta_c_high"] + touch)


def snaps(runs):
    """Whether every seed-1 run of a point (each mesh) snaps at its limit point (False without any)."""
    family = [r for r in runs if r["seed"] == 1]
    return bool(family) and all(snaps_at_limit_point(r) for r in family)


def seeds_wanted(points, T0):
    """The A/T0 of row T0 whose points need seeds 2 and 3: those where seed 1 does not snap at its
    limit point (the folds grow past a bifurcation, and where they start depends on the seed), and
    the first of the row where it does (the check of the bound, limit_point_spread)."""
    row = sorted((a, runs) for (t, a), runs in points.items() if abs(t - T0) < 1e-9)
    wanted = [a for a, runs in row if not snaps(runs)]
    first = next((a for a, runs in row if snaps(runs)), None)
    return sorted(wanted + ([first] if first is not None else []))


def refinement_wanted(points, p_min, T0):
    """{A/T0: the next k} of row T0's points that need seed 1 on a finer mesh of their family
    (phase_map_paper_refine.yaml, which bounds k): where seed 1's finest mesh is k = 3 and the bar
    exceeds its target (TARGET_ERRORS) or the two meshes disagree on whether the body snaps at its
    limit point (their values are then of two different points of the branch, and the bar between
    them means nothing), k = 4; where it is k = 4 or finer and the bar from the two finest still
    exceeds its target, the next k."""
    out = {}
    for r in estimates(points, p_min):
        if abs(r["T0"] - T0) > 1e-9:
            continue
        family = [x for x in points[point_key(r["T0"], r["A_over_T0"])] if x["seed"] == 1]
        finest = max(x["k"] for x in family)
        over = any(r[n + "_error"] > t for n, t in TARGET_ERRORS.items())
        disagree = len({snaps_at_limit_point(x) for x in family}) > 1
        if over or (finest == 3 and disagree):
            out[r["A_over_T0"]] = finest + 1
    return out


def seeded(runs):
    """The runs of a point on seed 1's coarsest mesh, of every seed."""
    k = min(r["k"] for r in runs if r["seed"] == 1)
    return [r for r in runs if r["k"] == k]


def limit_point_spread(points):
    """The largest theta_c spread over the seeds at the points that have them and snap at their
    limit point; what bounds the spread where seeds 2 and 3 are not run (NaN if none is measured)."""
    spreads = []
    for runs in points.values():
        seeds = seeded(runs) if snaps(runs) else []
        if len(seeds) > 1:
            spreads.append(max(r["theta_c"] for r in seeds) - min(r["theta_c"] for r in seeds))
    return max(spreads) if spreads else NAN


def estimate(runs, p_min, unseeded_spread=NAN):
    """The map's row of one point from its runs (None until seed 1 has two meshes). Without seeds 2
    and 3 the spread is unseeded_spread where seed 1 snaps at its limit point, else unknown (NaN)."""
    family = sorted((r for r in runs if r["seed"] == 1), key=lambda r: r["k"])
    if len(family) < 2:
        return None
    coarse, fine = family[-2], family[-1]
    c_lo, c_hi = converged_interval(coarse, fine, "theta_c", p_min["theta_c"])
    correction = 0.5 * (c_lo + c_hi) - family[0]["theta_c"]
    seeds = seeded(runs)
    moved = [r["theta_c"] + correction for r in seeds]
    spread = max(moved) - min(moved)
    others = max([half_width(r, "theta_c") for r in seeds if r["seed"] != 1] or [0.0])
    if len(seeds) == 1:
        spread, others = (unseeded_spread, half_width(family[0], "theta_c")) if snaps(runs) else (NAN, NAN)
    b_lo, b_hi = converged_interval(coarse, fine, "theta_bifurcation", p_min["theta_bifurcation"])
    return dict(T0=fine["T0"], A_over_T0=fine["A_over_T0"], theta_c=0.5 * (max(moved) + min(moved)),
                theta_c_error=0.5 * (c_hi - c_lo) + 0.5 * spread + others, theta_c_spread=spread,
                theta_bifurcation=0.5 * (b_lo + b_hi), theta_bifurcation_error=0.5 * (b_hi - b_lo),
                cells=fine["cells"], core_seconds=sum(r["core_seconds"] for r in runs), seeds=len(seeds),
                meshes=len(family))


def map_orders(path):
    """p_min of the map (lowest_orders) from its phase_map_orders.csv."""
    rows = []
    if os.path.exists(path):
        with open(path) as f:
            rows = [(float(r["T0"]), float(r["A_over_T0"]), float(r["order_theta_c"]),
                     float(r["order_theta_bifurcation"])) for r in csv.DictReader(f)]
    return lowest_orders(rows)


def stored_map(path):
    """{point_key: row} of a phase_map.csv (values as floats); {} without the file."""
    if not os.path.exists(path):
        return {}
    with open(path) as f:
        rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]
    return {point_key(r["T0"], r["A_over_T0"]): r for r in rows}


def collect(folder, p_min=None, ledger=()):
    """(runs, order rows, p_min, map rows) of the sweeps in folder/sweeps (every folder there with a
    manifest) and of the ledger's runs not found there; p_min, if not given, from the points that
    have three meshes."""
    found = []
    for manifest in sorted(glob.glob(os.path.join(folder, "sweeps", "*", "manifest.yaml"))):
        found += sweep_runs(os.path.dirname(manifest))
    runs = merged(found, ledger)
    points = group_points(runs)
    order_rows = orders(points)
    p_min = p_min or lowest_orders(order_rows)
    return runs, order_rows, p_min, estimates(points, p_min)


def estimates(points, p_min):
    """The map's rows of the points that have two meshes of seed 1 (sorted by T0, A/T0)."""
    bound = limit_point_spread(points)
    return [row for row in (estimate(points[key], p_min, bound) for key in sorted(points)) if row]


def write_csv(path, columns, rows, digits=6):
    tmp = path + ".partial"
    with open(tmp, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(columns)
        for row in rows:
            values = [row[c] for c in columns] if isinstance(row, dict) else list(row)
            w.writerow([f"{v:.{digits}g}" if isinstance(v, float) else v for v in values])
    os.replace(tmp, path)


def run_element_order(run):
    """The run's element order from its nodes per cell: about 1 on bilinear meshes, 4 on biquadratic."""
    return 2 if run["unknowns"] / 2 > 2.5 * run["cells"] else 1


def cost_lines(runs):
    """Where the core-hours went: in all, by T0, by element order, by mesh, by seed and by phase of the run."""
    total = sum(r["core_seconds"] for r in runs)
    lines = [f"{len(runs)} runs, {total / 3600:.2f} core-hours (CPU time of one rank per run)."]
    for label, key in (("T0", lambda r: r["T0"]), ("element order", run_element_order), ("k", lambda r: r["k"]),
                       ("seed", lambda r: r["seed"])):
        parts = {}
        for r in runs:
            parts[key(r)] = parts.get(key(r), 0.0) + r["core_seconds"]
        lines.append(f"By {label}: " + ", ".join(f"{v:g}: {parts[v] / 3600:.2f} h" for v in sorted(parts)) + ".")
    shares = []
    for phase, text in (("stable_branch_seconds", "the stable branch before the onset"),
                        ("onset_seconds", "the onset (the snap, theta_c's bracket, the step after)"),
                        ("bifurcation_seconds", "theta_bifurcation's search")):
        s = sum(r[phase] for r in runs if math.isfinite(r[phase]))
        shares.append(f"{text} {s / 3600:.2f} h ({100 * s / total:.0f} %)")
    lines.append("By phase: " + "; ".join(shares) + ".")
    return lines


def print_cost(runs):
    print("\n".join(cost_lines(runs)))


def value_table(rows, name):
    T0s = sorted({r["T0"] for r in rows})
    As = sorted({r["A_over_T0"] for r in rows})
    cell = {point_key(r["T0"], r["A_over_T0"]): r for r in rows}
    lines = ["| T0 \\ A/T0 | " + " | ".join(f"{a:g}" for a in As) + " |", "|---" * (len(As) + 1) + "|"]
    for T0 in T0s:
        values = []
        for a in As:
            r = cell.get(point_key(T0, a))
            values.append(f"{r[name]:.4f} +- {r[name + '_error']:.1g}" if r else "")
        lines.append(f"| {T0:.2f} | " + " | ".join(values) + " |")
    return lines


def largest(rows, name):
    values = [r[name] for r in rows if math.isfinite(r[name])]
    return max(values) if values else NAN


def largest_errors(rows):
    waiting = sum(1 for r in rows if not math.isfinite(r["theta_bifurcation"]))
    return (f"Largest theta_c error {largest(rows, 'theta_c_error'):.4f}, largest theta_bifurcation error "
            f"{largest(rows, 'theta_bifurcation_error'):.4f}" +
            (f" ({waiting} points without theta_bifurcation)." if waiting else "."))


def seeds_line(rows):
    """How the seeds' spread enters the bars (docs/phase_map.md, The seeds)."""
    measured = [r for r in rows if r["seeds"] >= 3]
    bounded = [r for r in rows if r["seeds"] == 1 and math.isfinite(r["theta_c_spread"])]
    waiting = len(rows) - len(measured) - len(bounded)
    text = (f"{len(measured)} of the {len(rows)} points have all three seeds (largest spread "
            f"{largest(measured, 'theta_c_spread'):.2e})")
    if bounded:
        text += f"; {len(bounded)} snap at their limit point and take the bound {bounded[0]['theta_c_spread']:.2e}"
    if waiting:
        text += f"; {waiting} wait for their seeds (no bar yet)"
    return text + "."


BEGIN, END = "<!-- map:begin -->", "<!-- map:end -->"


def write_report(path, runs, order_rows, p_min, rows):
    """The map's tables, orders and cost between BEGIN and END of the markdown file `path`."""
    import time
    lines = [BEGIN, "", f"Generated by `tools/study/phase_map.py` on {time.strftime('%Y-%m-%d')} from "
             f"{len(runs)} runs ({len(rows)} of the 90 points with two meshes or more).", "",
             "**theta_c** (the study's definition; +- its error bar, docs/phase_map.md, The error bars):", ""]
    lines += value_table(rows, "theta_c")
    lines += ["", "**theta_bifurcation** (+- its error bar):", ""] + value_table(rows, "theta_bifurcation")
    lines += ["", f"Orders observed on k = 2, 3, 4 (p_min used: theta_c {p_min['theta_c']:.2f}, "
              f"theta_bifurcation {p_min['theta_bifurcation']:.2f}):", "",
              "| T0 | A/T0 | order of theta_c | order of theta_bifurcation |", "|---|---|---|---|"]
    lines += [f"| {T0:.2f} | {a:g} | {oc:.2f} | {ob:.2f} |" for T0, a, oc, ob in order_rows]
    lines += ["", largest_errors(rows) + " " + seeds_line(rows), ""]
    lines += cost_lines(runs) + ["", END]
    replace_section(path, BEGIN, END, lines)


CLAIMS_BEGIN, CLAIMS_END = "<!-- claims:begin -->", "<!-- claims:end -->"


def fall_with_A(rows):
    """Per T0: (drop theta_c(A = 0) - theta_c(largest A), its bar, the significant rises between
    neighbouring A: (A, A', rise, bar)), over the points computed."""
    out = {}
    for T0 in sorted({r["T0"] for r in rows}):
        cut = sorted((r for r in rows if r["T0"] == T0), key=lambda r: r["A_over_T0"])
        if len(cut) < 2 or cut[0]["A_over_T0"] != 0.0:
            continue
        rises = [(a["A_over_T0"], b["A_over_T0"], b["theta_c"] - a["theta_c"], a["theta_c_error"] + b["theta_c_error"])
                 for a, b in zip(cut, cut[1:]) if b["theta_c"] - a["theta_c"] > a["theta_c_error"] + b["theta_c_error"]]
        out[T0] = (cut[0]["theta_c"] - cut[-1]["theta_c"], cut[0]["theta_c_error"] + cut[-1]["theta_c_error"],
                   cut[-1]["A_over_T0"], rises)
    return out


def claim_lines(rows):
    """docs/study.md's claims of the phase map, each marked reproduced or not, with its numbers: from
    the points whose theta_c has its bar (a point waiting for its seeds decides nothing yet)."""
    rows = [r for r in rows if math.isfinite(r["theta_c_error"])]
    lines = [CLAIMS_BEGIN, "", f"Written by `tools/study/phase_map.py` from the {len(rows)} points computed with "
             "their bars (docs/phase_map.md has the map):", "", "| the study says | here | |", "|---|---|---|"]
    falls = fall_with_A(rows)
    for T0, (drop, bar, a_max, rises) in falls.items():
        ok = drop > bar and not rises
        rise_text = "; rises beyond the bars: " + ", ".join(f"A/T0 {a:g} to {b:g} by {d:.4f} (bar {e:.4f})"
                                                           for a, b, d, e in rises) if rises else ""
        lines.append(f"| theta_c falls as A grows (T0 = {T0:.2f}) | theta_c(0) - theta_c({a_max:g} T0) = {drop:.4f} "
                     f"+- {bar:.4f}{rise_text} | {'reproduced' if ok else 'not reproduced'} |")
    homogeneous = sorted((r for r in rows if r["A_over_T0"] == 0.0), key=lambda r: r["T0"])
    if len(homogeneous) >= 2:
        lo, hi = homogeneous[0], homogeneous[-1]
        lines.append(f"| thin and thick cortices differ (A = 0) | theta_c {lo['theta_c']:.4f} +- {lo['theta_c_error']:.4f} "
                     f"at T0 = {lo['T0']:.2f}, {hi['theta_c']:.4f} +- {hi['theta_c_error']:.4f} at T0 = {hi['T0']:.2f} "
                     f"(the threshold is an absolute curvature) | "
                     f"{'reproduced' if abs(hi['theta_c'] - lo['theta_c']) > lo['theta_c_error'] + hi['theta_c_error'] else 'not reproduced'} |")
    complete = {T0: f for T0, f in falls.items() if f[2] == 0.9}  # the falls compared over the same range of A
    if len(complete) >= 2:
        thin, thick = min(complete), max(complete)
        (d1, e1, a1, _), (d2, e2, a2, _) = complete[thin], complete[thick]
        lines.append(f"| thin and thick cortices differ (the fall with A) | {d1:.4f} +- {e1:.4f} at T0 = {thin:.2f} "
                     f"(to A/T0 = {a1:g}), {d2:.4f} +- {e2:.4f} at T0 = {thick:.2f} (to {a2:g}) | "
                     f"{'reproduced' if abs(d1 - d2) > e1 + e2 else 'not reproduced'} |")
    return lines + ["", CLAIMS_END]


def replace_section(path, begin, end, lines):
    """Rewrites the text between the markers begin and end of a markdown file (appended if absent)."""
    import re
    text = open(path).read()
    if begin not in text:
        text += f"\n{begin}\n{end}\n"
    text = re.sub(re.escape(begin) + ".*?" + re.escape(end), lambda _: "\n".join(lines), text, flags=re.S)
    tmp = path + ".partial"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def draw(rows, figures):
    plt = pyplot()
    T0s = sorted({r["T0"] for r in rows})
    As = sorted({r["A_over_T0"] for r in rows})
    grid = np.full((len(T0s), len(As)), np.nan)
    for r in rows:
        grid[T0s.index(r["T0"]), As.index(r["A_over_T0"])] = r["theta_c"]
    fig, (ax, cuts) = plt.subplots(1, 2, figsize=(12, 4.8))
    mesh = ax.pcolormesh(As, T0s, grid, shading="nearest", cmap="viridis")
    fig.colorbar(mesh, ax=ax, label="theta_c")
    ax.set_xlabel("A / T0")
    ax.set_ylabel("T0 [cm]")
    ax.set_title("theta_c on the study's 10 cm slab (order 2, extrapolated)")
    for T0 in T0s:
        cut = sorted((r for r in rows if r["T0"] == T0), key=lambda r: r["A_over_T0"])
        cuts.errorbar([r["A_over_T0"] for r in cut], [r["theta_c"] for r in cut],
                      yerr=[r["theta_c_error"] if math.isfinite(r["theta_c_error"]) else 0.0 for r in cut],
                      capsize=2, marker="o", ms=3, label=f"T0 = {T0:.2f}")  # no bar until the seeds are in
    cuts.set_xlabel("A / T0")
    cuts.set_ylabel("theta_c")
    cuts.legend(fontsize=7, ncol=2)
    cuts.set_title("cuts at fixed T0, with the error bars")
    fig.tight_layout()
    fig.savefig(os.path.join(figures, "phase_map_theta_c.png"), dpi=120)
    plt.close(fig)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--runs", default=".")
    ap.add_argument("--data", default=os.path.join(checkout(), "docs", "data"))
    ap.add_argument("--figures", default=os.path.join(checkout(), "docs", "img"))
    ap.add_argument("--report", default=os.path.join(checkout(), "docs", "phase_map.md"),
                    help="the markdown file whose map:begin / map:end section is rewritten")
    ap.add_argument("--claims", default=os.path.join(checkout(), "docs", "study.md"),
                    help="the markdown file whose claims:begin / claims:end section is rewritten")
    args = ap.parse_args(argv)
    ledger_path = os.path.join(args.data, "phase_map_runs.csv")
    runs, order_rows, p_min, rows = collect(args.runs, ledger=read_ledger(ledger_path))
    if not rows:
        sys.exit(f"tools/study/phase_map.py: no point of {args.runs}/sweeps has two meshes yet")
    write_csv(os.path.join(args.data, "phase_map.csv"), MAP_COLUMNS, rows)
    write_csv(ledger_path, RUN_COLUMNS, runs, digits=9)
    write_csv(os.path.join(args.data, "phase_map_orders.csv"), ORDER_COLUMNS, order_rows)
    print(f"{len(rows)} points; p_min: theta_c {p_min['theta_c']:.2f}, theta_bifurcation "
          f"{p_min['theta_bifurcation']:.2f}; {largest_errors(rows)} {seeds_line(rows)}")
    print_cost(runs)
    draw(rows, args.figures)
    write_report(args.report, runs, order_rows, p_min, rows)
    replace_section(args.claims, CLAIMS_BEGIN, CLAIMS_END, claim_lines(rows))
    return 0


if __name__ == "__main__":
    sys.exit(main())
