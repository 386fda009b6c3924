#!/usr/bin/python3
"""The study's outlook, computed: the mutual influence of the two inhomogeneities, of the cortex's
thickness and of its growth (docs/outlook.md).

  tools/study/outlook.py [-o DIR] [--T0 0.3] [--ratios 0,0.3,0.6] [--B 0,0.1,0.2,0.3]
        [--cells 2,3,4,6] [--cells-for A/T0=K,K,...] [--seeds 1,2] [--after 10]
        [--compression-theta 1.1] [-j N] [--draw-only] [--publish] [--gyrify PATH]

docs/outlook.md was made by  tools/study/outlook.py -o outlook --cells-for 0=2,3,4,6,8 --publish

The study's 10 cm slab (configs/paper/inhomogeneous.yaml: L_b = L_t = 10 cm, one thickness period)
with the cortex T(x) = T0 + A sin(2 pi x / L_t) and the growth field
theta(x) = 1 + (theta - 1)(1 + B sin(2 pi x / L_g)), L_g = L_t (growth.field.*, configs/README.md):
x = 0 is where T crosses T0 going up, so the thickness maximum is at x = L_t / 4 = 2.5 cm and the
minimum at 7.5 cm; B > 0 puts the growth maximum over the thickness maximum (in phase), B < 0 over
the thickness minimum (antiphase). Every A / T0 of --ratios is run with every B of +-(--B), the
A = 0 cortex too (its B < 0 is its B > 0 shifted by half a period: theta_c must agree, which checks
the seeds' and the mesh's share of the error bar).

Each (A, B) is one sweep (DIR/A<A/T0>/B<B>.yaml): columns that follow the thickness
(mesh.columns follow_thickness, mesh.cells_x 0), the scene's band-limited perturbation (5e-5), the
observables without the theta_bifurcation search (an uneven cortex, or a growth field, has no flat
branch to bifurcate from), refined by mesh.cells_across over --cells and run for every seed, each
run ending --after accepted steps past theta_c with its displacement stored at the last step (the
fold pattern shortly after the onset: later states of an uneven cortex with this small
perturbation may fail, docs/stability.md, Late folded states with a small perturbation).
`gyrify sweep reduce` extrapolates theta_c to the refined mesh with its error
(jobs/Extrapolation.hpp); the error bar is that error combined with the seeds' spread (the largest
standard deviation over the meshes). A rerun skips points that are done; --draw-only reads what
is there.

The fold pattern, from the top surface at the last step (material coordinate X of the top nodes,
deformed height y): the sulci are found as gyrify counts them (engine/observables/
SurfaceObservables.cpp, count_folds: from the highest crest once around the period, a minimum
counts once the height has risen delta = max(0.1 x the height range, 0.25 x the mean reference
cortical thickness over the columns) above it, hysteresis both ways); each sulcus has its position
X_i (its lowest node) and depth d_i (its bottom below the lower of the two crests around it). The
folds gather at X_c = L_b / (2 pi) arg sum d_i exp(2 pi i X_i / L_b) (the depth-weighted circular
mean), their concentration is R = |sum d_i exp(2 pi i X_i / L_b)| / sum d_i (1: one fold, or all at
one place; 0: spread evenly round the slab), and f_half is the share of sum d_i carried by the
sulci within L_b / 4 of X_c (the half-period centred where they gather).

Why the onsets fall as they do: every cortex with B = 0 and +-max(--B) is also run to theta =
--compression-theta (before every onset) on the finest mesh of --cells, and the cortex's mean
compression sigma_xx along the slab is compared with the uniform cortex's and with a membrane on a
half-space (membrane(): 1 + (B - beta A / T0) sin(2 pi X / L) / (1 + beta), beta = 2 (E_GM / E_WM) T0 2 pi / L).

Writes DIR/outlook.csv (one line per run), DIR/outlook.md (one line per (A, B); the compression
table), DIR/outlook_theta_c.png (theta_c with its error bars against B, one curve per A / T0, the
membrane model's estimate beside it; the fold concentration R), DIR/outlook_shapes.png (the cortex
at the last step, the finest mesh of --cells, seed 1, for A / T0 x B in {-max, 0, +max}) and
DIR/outlook_compression.png; --publish copies all but the table to docs/data/outlook.csv and
docs/img/outlook_*.png.
"""
import argparse
import csv
import math
import os
import shutil
import subprocess
import sys

if not __package__:  # run as a file: import tools/ as the package it is (tools/README.md)
    _folder = os.path.dirname(os.path.dirname(os.path.realpath(__file__)))
    sys.path.insert(0, os.path.dirname(_folder))
    __package__ = os.path.basename(_folder) + ".study"
from .. import gyrify_result as gr  # noqa: E402
from .._require import add_gyrify_option, checkout, pyplot, require  # noqa: E402

h5py, np, yaml, _ = require("h5py", "numpy", "yaml", "matplotlib")
from ..accuracy import sweep_text  # noqa: E402

ROOT = checkout()
SCENE = os.path.join(ROOT, "configs", "paper", "inhomogeneous.yaml")
OBSERVABLES = "[contour_length, curvature, thickness, spectrum, self_intersections, folds]"
FIXED = {"mesh.order": 1,  # the order docs/outlook.md measured at
         "mesh.columns": "follow_thickness", "mesh.cells_x": 0, "output.fields_every": 0,  # the last step only
         "observables.compute": OBSERVABLES}
THICK_MAX, THICK_MIN = 0.25, 0.75  # where T(x) is largest and smallest, in periods from x = 0


def numbers(text):
    return [float(v) for v in text.split(",") if v]


def cells_of(args, r):
    """The meshes (mesh.cells_across) of the cortex A / T0 = r: --cells, or its --cells-for."""
    return [int(k) for k in args.cells_for.get(r, args.cells)]


def pattern_k(args):
    """The mesh every cortex has, on which the fold patterns are compared: the finest of --cells."""
    return int(args.cells[-1])


def cells_for(text):
    r, _, ks = text.partition("=")
    return float(r), numbers(ks)


def tag(value):
    return "0" if value == 0 else f"{'p' if value > 0 else 'm'}{abs(value):g}"


def cases(args):
    """(A / T0, B) of every cortex: every ratio with B = 0 and +-b for every b of --B."""
    Bs = sorted({0.0} | {s * b for b in args.B for s in (1, -1) if b != 0})
    return [(r, B) for r in args.ratios for B in Bs]


def phase(r, B):
    if B == 0:
        return "-"
    if r == 0:
        return "growth max at x = 2.5" if B > 0 else "growth max at x = 7.5"
    return "in phase" if B > 0 else "antiphase"


def sweep_path(args, r, B):
    return os.path.join(args.output, f"A{tag(r)}", f"B{tag(B)}.yaml")


def sweep_file(args, r, B):
    path = sweep_path(args, r, B)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(SCENE) as f:
        width = float(yaml.safe_load(f)["geometry"]["width"])
    sets = dict(FIXED, **{"geometry.thickness.base": args.T0, "geometry.thickness.amplitude": round(r * args.T0, 6),
                          "geometry.thickness.period": width, "growth.field.amplitude": B,
                          "growth.field.period": width, "growth.stop_after_onset": args.after})
    axes = [("mesh.cells_across", cells_of(args, r)), ("effects.noise.seed", [int(s) for s in args.seeds])]
    text = sweep_text(SCENE, sets, axes, os.path.splitext(path)[0])
    if not (os.path.exists(path) and open(path).read() == text):
        with open(path, "w") as f:
            f.write(text)
    return path


def gyrify(args, *words):
    cmd = [args.gyrify, *words]
    print("$", " ".join(cmd), flush=True)
    code = subprocess.run(cmd).returncode
    if code not in (0, gr.exit_code.failed):  # failed points count as NaN (gyrify sweep status)
        sys.exit(f"tools/study/outlook.py: {' '.join(cmd)} exited with {code}")


# -- the fold pattern ----------------------------------------------------------------------------

def surface(result, k=-1):
    """(X, x, y, ux of the top nodes sorted by X; (x, y) of the interface nodes sorted by X) at
    stored field k."""
    nodes, cells, region = result.mesh()
    u = result.displacement(k)
    H = nodes[:, 1].max()
    top = np.where(nodes[:, 1] > H - 1e-9)[0]
    top = top[np.argsort(nodes[top, 0])]
    gray = set(cells[region == 1].ravel().tolist())
    white = set(cells[region == 0].ravel().tolist())
    inner = np.array(sorted(gray & white))
    inner = inner[np.argsort(nodes[inner, 0])]
    X = nodes[top, 0]
    return (X, X + u[top, 0], nodes[top, 1] + u[top, 1], u[top, 0],
            nodes[inner, 0] + u[inner, 0], nodes[inner, 1] + u[inner, 1])


def sulci(X, y, fold_depth):
    """The sulci as count_folds finds them: [(X_i, depth_i)]."""
    n = len(y)
    top = int(np.argmax(y))
    hi, lo = y.max(), y.min()
    delta = max(0.1 * (hi - lo), fold_depth)
    if not delta > 0:
        return []
    found = []  # (index of the bottom, crest before)
    descending, extreme, at, crest = True, hi, top, hi
    for step in range(1, n + 1):
        i = (top + step) % n
        if descending:
            if y[i] < extreme:
                extreme, at = y[i], i
            if y[i] >= extreme + delta:
                found.append([at, crest, None])
                descending, extreme = False, y[i]
        else:
            extreme = max(extreme, y[i])
            if y[i] <= extreme - delta:
                found[-1][2] = extreme
                descending, crest, extreme, at = True, extreme, y[i], i
    if found and found[-1][2] is None:  # the last one rises to the highest crest it started from
        found[-1][2] = hi
    return [(float(X[i]), float(min(before, after) - y[i])) for i, before, after in found]


def pattern(found, width):
    """(X_c, R, f_half) of the sulci [(X_i, d_i)]."""
    if not found:
        return float("nan"), float("nan"), float("nan")
    Xs, d = np.array([f[0] for f in found]), np.array([f[1] for f in found])
    z = np.sum(d * np.exp(2j * math.pi * Xs / width))
    Xc = (math.atan2(z.imag, z.real) / (2 * math.pi) % 1.0) * width
    gap = np.abs((Xs - Xc + width / 2) % width - width / 2)
    return Xc, float(abs(z) / d.sum()), float(d[gap < width / 4].sum() / d.sum())


def circular(X, at, width):
    """X - at on the circle of the slab, in (-width/2, width/2]."""
    return (X - at + width / 2) % width - width / 2


def read_run(path, args, r, B, k, seed):
    row = {"A_over_T0": r, "B": B, "phase": phase(r, B), "cells_across": k, "seed": seed, "status": "missing"}
    if not os.path.exists(path):  # pending, or running (a .partial, which a run holds: not opened)
        return row
    with gr.Result(path) as res:
        theta = res.steps(gr.step.theta)
        row.update(status=res.status, theta_c=res.theta_c, last_theta=float(res.attr(gr.attribute.last_converged_theta)),
                   steps=int(res.attr(gr.attribute.accepted_steps, 0)), cuts=int(res.attr(gr.attribute.step_cuts, 0)),
                   seconds=float(res.timings().get("total", float("nan"))),
                   cells=int(res.file[gr.dataset.mesh_cells].shape[0]),
                   folds_engine=float(res.steps(gr.step.folds)[-1]) if len(theta) else float("nan"))
        if not len(res.field_thetas):
            return row
        X, x, y, ux, xi, yi = surface(res)
        width = float(yaml.safe_load(res.scene)["geometry"]["width"])
        T = args.T0 + r * args.T0 * np.sin(2 * math.pi * X / width)
        found = sulci(X, y, 0.25 * float(T.mean()))
        Xc, R, f_half = pattern(found, width)
        row.update(field_theta=float(res.field_thetas[-1]), folds=len(found), X_c=Xc, R=R, f_half=f_half,
                   sulci=" ".join(f"{p:.3f}:{d:.4f}" for p, d in found),
                   deepest=max(found, key=lambda f: f[1])[0] if found else float("nan"),
                   relief=float(y.max() - y.min()))
        row["excess"] = row["field_theta"] - row["theta_c"]
    return row


def runs_of(args, r, B):
    out = []
    folder = os.path.splitext(sweep_path(args, r, B))[0]
    i = 0
    for k in cells_of(args, r):  # the product's order: the first axis outermost (gyrify sweep expand)
        for s in args.seeds:
            out.append(read_run(os.path.join(folder, "points", f"{i:04d}.h5"), args, r, B, int(k), int(s)))
            i += 1
    return out


def check_order(args, r, B, runs):
    """The point files hold the (k, seed) runs_of assumes (their sweep_parameters)."""
    folder = os.path.splitext(sweep_path(args, r, B))[0]
    for i, row in enumerate(runs):
        path = os.path.join(folder, "points", f"{i:04d}.h5")
        if os.path.exists(path):
            with gr.Result(path) as res:
                words = res.attr(gr.attribute.sweep_parameters, "")
            want = f"mesh.cells_across={row['cells_across']}, effects.noise.seed={row['seed']}"
            if words != want:
                sys.exit(f"tools/study/outlook.py: {path} is the point {words!r}, not {want!r}")


def summarise(args, r, B, runs):
    pm = gr.PhaseMap(os.path.join(os.path.splitext(sweep_path(args, r, B))[0], "phase_map.h5"))
    by_k = [float(v) for v in pm.by_resolution["theta_c"][:, 0, 0]]
    spreads = []
    for k in cells_of(args, r):
        vals = [x["theta_c"] for x in runs if x["cells_across"] == int(k) and math.isfinite(x.get("theta_c", math.nan))]
        if len(vals) > 1:
            spreads.append(float(np.std(vals, ddof=1)))
    spread = max(spreads) if spreads else float("nan")
    ext, err = float(pm.extrapolated["theta_c"][0, 0]), float(pm.error["theta_c"][0, 0])
    finest = [x for x in runs if x["cells_across"] == pattern_k(args) and "folds" in x]
    s1 = [x for x in finest if x["seed"] == int(args.seeds[0])]
    row = {"A_over_T0": r, "B": B, "phase": phase(r, B), "by_k": by_k, "theta_c": ext, "error": err,
           "order": float(pm.order["theta_c"][0, 0]), "method": int(pm.method["theta_c"][0, 0]), "spread": spread,
           "bar": math.hypot(err, spread if math.isfinite(spread) else 0.0),
           "failed": [x for x in runs if x["status"] != gr.status.converged],
           "folds_by_k": [sorted({x.get("folds") for x in runs if x["cells_across"] == int(k) and "folds" in x})
                          for k in cells_of(args, r)],
           "cells": cells_of(args, r),
           "finest": finest, "shape": s1[0] if s1 else None}
    for key in ("folds", "R", "f_half", "X_c", "deepest", "excess"):
        vals = [x[key] for x in finest if math.isfinite(x.get(key, math.nan))]
        row[key] = (min(vals), max(vals)) if vals else (math.nan, math.nan)
    return row


def span(pair, fmt):
    lo, hi = pair
    if not math.isfinite(lo):
        return "-"
    return fmt.format(lo) if abs(hi - lo) < 0.5 * 10 ** -int(fmt[-3]) else (fmt + " / " + fmt).format(lo, hi)


def report(args, rows, runs, compression):
    k = pattern_k(args)
    lines = ["| A / T0 | B | phase | theta_c per k | extrapolated +- error (order) | seed spread | "
             f"bar | folds per k | folds (k = {k}) | X of the sulci (k = {k}, seed 1) [cm] | X_c | R | f_half |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        method = {1: f"{r['order']:.2f}", 2: "linear"}.get(r["method"], "-")
        shape = r["shape"]
        where = " ".join(s.split(":")[0] for s in shape["sulci"].split()) if shape else "-"
        lines.append(f"| {r['A_over_T0']:g} | {r['B']:+g} | {r['phase']} | " + ", ".join(f"{k}: {v:.4f}" for k, v in zip(r["cells"], r["by_k"]))
                     + f" | {r['theta_c']:.4f} +- {r['error']:.4f} ({method}) | {r['spread']:.4f} | {r['bar']:.4f} | "
                     + "; ".join("/".join(str(f) for f in fs) for fs in r["folds_by_k"])
                     + f" | {span(r['folds'], '{:.0f}')} | {where} | {span(r['X_c'], '{:.2f}')} | "
                     f"{span(r['R'], '{:.2f}')} | {span(r['f_half'], '{:.2f}')} |")
    failed = [x for x in runs if x["status"] != gr.status.converged]
    lines += ["", f"{len(runs)} runs, {len(failed)} not converged" + (":" if failed else ".")]
    for x in failed:
        lines.append(f"- A / T0 = {x['A_over_T0']:g}, B = {x['B']:+g}, k = {x['cells_across']}, seed {x['seed']}: "
                     f"{x['status']} (last converged theta {x.get('last_theta', math.nan):.4f}, theta_c "
                     f"{x.get('theta_c', math.nan):.4f})")
    if compression:
        lines += ["", "The flat state's compression (the cortex's mean sigma_xx over its thickness, against the uniform "
                  "cortex's at the same theta):", "",
                  "| A / T0 | B | theta | ratio at X = 7.5 (thinnest) | membrane | at X = 2.5 (thickest) | membrane | "
                  "peak ratio c | theta_c (extrapolated) | (theta_c - 1) c |",
                  "|---|---|---|---|---|---|---|---|---|---|"]
        for r, B, t, a, am, b, bm, peak in compression:
            tc = [x for x in rows if x["A_over_T0"] == r and x["B"] == B]
            tc, bar = (tc[0]["theta_c"], tc[0]["bar"]) if tc else (math.nan, math.nan)
            lines.append(f"| {r:g} | {B:+g} | {t:g} | {a:.4f} | {am:.4f} | {b:.4f} | {bm:.4f} | {peak:.4f} | "
                         f"{tc:.4f} +- {bar:.4f} | {(tc - 1) * peak:.4f} +- {bar * peak:.4f} |")
        lines.append("")
    total = sum(x.get("seconds", 0.0) for x in runs if math.isfinite(x.get("seconds", math.nan)))
    lines.append(f"Compute: {total:.0f} s of run time in all (the runs' /timings/total, one rank each).")
    text = "\n".join(lines) + "\n"
    with open(os.path.join(args.output, "outlook.md"), "w") as f:
        f.write(text)
    print(text)


CSV_KEYS = ["A_over_T0", "B", "phase", "cells_across", "seed", "cells", "status", "theta_c", "last_theta", "steps",
            "cuts", "seconds", "field_theta", "excess", "folds_engine", "folds", "sulci", "deepest", "X_c", "R",
            "f_half", "relief"]


def write_csv(args, runs):
    with open(os.path.join(args.output, "outlook.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, CSV_KEYS, extrasaction="ignore")
        w.writeheader()
        for x in runs:
            w.writerow({k: (f"{v:.6g}" if isinstance(v, float) else v) for k, v in x.items()})


# -- pictures ------------------------------------------------------------------------------------

def draw_theta_c(args, rows):
    plt = pyplot()
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.6))
    ax = axes[0]
    for r_over, marker in zip(args.ratios, "osd^v"):
        sel = sorted([r for r in rows if r["A_over_T0"] == r_over], key=lambda r: r["B"])
        B = np.array([r["B"] for r in sel])
        line = ax.errorbar(B, [r["theta_c"] for r in sel], yerr=[r["bar"] for r in sel], fmt=marker + "-", capsize=3,
                           label=f"A / T0 = {r_over:g}, extrapolated")
        ax.plot(B, [r["by_k"][r["cells"].index(pattern_k(args))] for r in sel], marker, mfc="none",
                color=line[0].get_color(), ms=5, label=f"A / T0 = {r_over:g}, k = {pattern_k(args)}")
        zero = [r for r in sel if r["B"] == 0]
        if zero:  # the peak compression of the membrane model reaching what it was at B = 0
            bb = np.linspace(B.min(), B.max(), 61)
            ax.plot(bb, 1 + (zero[0]["theta_c"] - 1) * membrane_peak(args, r_over, 0.0) / membrane_peak(args, r_over, bb),
                    ":", color=line[0].get_color(), lw=1)
    ax.axvline(0, color="k", lw=0.5)
    ax.text(0.98, 0.02, "in phase: growth max\nover thickness max", transform=ax.transAxes, ha="right", va="bottom",
            fontsize=8)
    ax.text(0.02, 0.02, "antiphase: growth max\nover thickness min", transform=ax.transAxes, ha="left", va="bottom",
            fontsize=8)
    ax.set(xlabel="B (growth field amplitude)", ylabel="theta_c",
           title="onset; dotted: the membrane model's peak compression as at B = 0")
    ax.legend(fontsize=7, loc="upper center", ncol=2)
    ax = axes[1]
    for r_over, marker in zip(args.ratios, "osd^v"):
        sel = sorted([r for r in rows if r["A_over_T0"] == r_over], key=lambda r: r["B"])
        B = np.array([r["B"] for r in sel])
        lo = np.array([r["R"][0] for r in sel])
        hi = np.array([r["R"][1] for r in sel])
        ax.errorbar(B, (lo + hi) / 2, yerr=(hi - lo) / 2, fmt=marker + "-", capsize=3, label=f"A / T0 = {r_over:g}")
        for r, b in zip(sel, B):
            ax.annotate(span(r["folds"], "{:.0f}"), (b, (r["R"][0] + r["R"][1]) / 2),
                        textcoords="offset points", xytext=(3, 4), fontsize=7)
    ax.axvline(0, color="k", lw=0.5)
    ax.set(xlabel="B", ylabel="R = |sum d_i exp(2 pi i X_i / L_b)| / sum d_i", ylim=(0, 1.05),
           title=f"localisation, k = {pattern_k(args)} (bars: the seeds); labels: folds")
    ax.legend(fontsize=7)
    fig.suptitle(f"T0 = {args.T0:g} cm, L_b = L_t = L_g = 10 cm; bars: extrapolation error and seeds' spread", fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(args.output, "outlook_theta_c.png"), dpi=120)


def draw_shapes(args, rows):
    plt = pyplot()
    b = max(args.B)
    Bs = [-b, 0.0, b] if b > 0 else [0.0]
    fig, axes = plt.subplots(len(args.ratios), len(Bs), figsize=(4.6 * len(Bs), 1.9 * len(args.ratios) + 0.6),
                             squeeze=False, sharex=True, sharey=True)
    for i, r_over in enumerate(args.ratios):
        for j, B in enumerate(Bs):
            ax = axes[i][j]
            sel = [r for r in rows if r["A_over_T0"] == r_over and r["B"] == B and r["shape"]]
            if not sel:
                ax.set_title(f"A/T0 = {r_over:g}, B = {B:+g}: missing", fontsize=8)
                continue
            x = sel[0]["shape"]
            path = os.path.join(os.path.splitext(sweep_path(args, r_over, B))[0], "points",
                                f"{cells_of(args, r_over).index(pattern_k(args)) * len(args.seeds):04d}.h5")
            with gr.Result(path) as res:
                X, xs, ys, ux, xi, yi = surface(res)
            ax.fill(np.concatenate([xs, xi[::-1]]), np.concatenate([ys, yi[::-1]]), color="0.75", lw=0)
            ax.plot(xs, ys, "k-", lw=0.8)
            ax.plot(xi, yi, "-", color="0.4", lw=0.5)
            for s in x["sulci"].split():
                p = float(s.split(":")[0])
                ax.plot(np.interp(p, X, xs), np.interp(p, X, ys), "rv", ms=4)
            for where, style in ((THICK_MAX, "b--"), (THICK_MIN, "g--")):
                ax.axvline(np.interp(where * 10.0, X, xs), color=style[0], ls="--", lw=0.6)
            ax.set_title(f"A/T0 = {r_over:g}, B = {B:+g} ({phase(r_over, B)}): theta = {x['field_theta']:.2f}, "
                         f"theta_c + {x['excess']:.3f}", fontsize=7.5)
            ax.set_ylim(9.0, 10.3)
    for ax in axes[-1]:
        ax.set_xlabel("x [cm] (deformed)")
    for row in axes:
        row[0].set_ylabel("y [cm]")
    fig.suptitle(f"The cortex (grey) at the last step, k = {pattern_k(args)}, seed {int(args.seeds[0])}; blue dashed: "
                 "thickness maximum (x = 2.5), green: minimum (x = 7.5); red: the sulci counted", fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(args.output, "outlook_shapes.png"), dpi=120)


# -- the compression of the flat state -----------------------------------------------------------

def compression_cases(args):
    """Every cortex with B = 0 and +-max(--B) (A = 0: +max only, its -max is the mirror image)."""
    b = max(args.B)
    out = [(q, B) for q in args.ratios for B in (0.0, b, -b) if not (q == 0 and B < 0)]
    return list(dict.fromkeys(out))


def compression_path(args, r, B):
    return os.path.join(args.output, "compression", f"A{tag(r)}_B{tag(B)}.h5")


def compression_runs(args):
    """Each of compression_cases to theta = --compression-theta, before any onset, on the finest
    mesh, seed 1, its stress stored at the last step."""
    for r, B in compression_cases(args):
        out = compression_path(args, r, B)
        if os.path.exists(out):
            with gr.Result(out) as res:
                if res.status == gr.status.converged:
                    continue
        os.makedirs(os.path.dirname(out), exist_ok=True)
        sets = dict(FIXED, **{"geometry.thickness.base": args.T0, "geometry.thickness.amplitude": round(r * args.T0, 6),
                              "growth.field.amplitude": B, "growth.stop": args.compression_theta,
                              "mesh.cells_across": pattern_k(args), "effects.noise.seed": int(args.seeds[0])})
        cmd = [args.gyrify, "run", SCENE, "-o", out, "--quiet"] + sum((["--set", f"{k}={v}"] for k, v in sets.items()), [])
        print("$", " ".join(cmd), flush=True)
        code = subprocess.run(cmd).returncode
        if code != 0:
            print(f"tools/study/outlook.py: {out}: exit status {code}", file=sys.stderr)


def cortex_stress(path):
    """(X of the columns, the cortex's mean sigma_xx over its thickness, its thickness) at the last
    stored field: the gray cells grouped into columns by their reference centre."""
    with gr.Result(path) as res:
        nodes, cells, region = res.mesh()
        sigma = res.file[gr.dataset.field_cauchy_stress][-1][:, 0]
        theta = float(res.field_thetas[-1])
    gray = region == 1
    centre = nodes[cells[gray]].mean(axis=1)
    X = np.round(centre[:, 0], 9)
    cols, inverse = np.unique(X, return_inverse=True)
    mean = np.bincount(inverse, sigma[gray]) / np.bincount(inverse)
    ys = [nodes[cells[gray]][:, :, 1][inverse == i] for i in range(len(cols))]
    thick = np.array([y.max() - y.min() for y in ys])
    return cols, mean, thick, theta


def membrane(args, r, B, X):
    """The flat state's compression against the uniform cortex's, from a membrane on a half-space
    (docs/outlook.md, Why): 1 + (B - beta a) sin(k X) / (1 + beta), a = A / T0, k = 2 pi / L,
    beta = 2 (E_GM / E_WM) T0 k, the cortex's axial stiffness against the substrate's tangential one."""
    with open(SCENE) as f:
        scene = yaml.safe_load(f)
    width = float(scene["geometry"]["width"])
    ratio = 3.0  # E_GM / E_WM, the default (configs/README.md); the scene sets no moduli
    k = 2 * math.pi / width
    beta = 2 * ratio * args.T0 * k
    return 1 + (B - beta * r) * np.sin(k * np.asarray(X)) / (1 + beta)


def membrane_peak(args, r, B):
    """The largest compression ratio along the slab of membrane(): 1 + |B - beta a| / (1 + beta)."""
    X = np.linspace(0.0, 10.0, 401)
    return np.array([np.max(membrane(args, r, b, X)) for b in np.atleast_1d(B)]).squeeze()


def draw_compression(args):
    cases = [c for c in compression_cases(args) if os.path.exists(compression_path(args, *c))]
    if (0.0, 0.0) not in cases:
        return []
    plt = pyplot()
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.2))
    ref = cortex_stress(compression_path(args, 0.0, 0.0))
    lines = []
    for r, B in cases:
        X, s, t, theta = cortex_stress(compression_path(args, r, B))
        s0 = np.interp(X, ref[0], ref[1])
        label = f"A/T0 = {r:g}, B = {B:+g}"
        line, = axes[0].plot(X, s / s0, label=label)
        axes[0].plot(X, membrane(args, r, B, X), ":", color=line.get_color(), lw=1)
        axes[1].plot(X, s * t / (s0 * args.T0), label=label)
        lines.append((r, B, theta, float(np.interp(7.5, X, s / s0)), float(membrane(args, r, B, 7.5)),
                      float(np.interp(2.5, X, s / s0)), float(membrane(args, r, B, 2.5)), float(np.max(s / s0))))
    axes[0].set(xlabel="X [cm]", ylabel="sigma_xx / sigma_xx(A = 0, B = 0)",
                title=f"mean compression of the cortex, theta = {ref[3]:g}; dotted: membrane model")
    axes[1].set(xlabel="X [cm]", ylabel="N / N(A = 0, B = 0)",
                title="force per unit length, sigma_xx T / (sigma_xx,0 T0)")
    for ax in axes:
        for where in (2.5, 7.5):
            ax.axvline(where, color="0.6", lw=0.5, ls="--")
    axes[0].legend(fontsize=7, ncol=2)
    fig.tight_layout()
    fig.savefig(os.path.join(args.output, "outlook_compression.png"), dpi=120)
    return lines


def publish(args):
    pairs = [("outlook.csv", os.path.join(ROOT, "docs", "data", "outlook.csv")),
             ("outlook_theta_c.png", os.path.join(ROOT, "docs", "img", "outlook_theta_c.png")),
             ("outlook_shapes.png", os.path.join(ROOT, "docs", "img", "outlook_shapes.png")),
             ("outlook_compression.png", os.path.join(ROOT, "docs", "img", "outlook_compression.png"))]
    for name, target in pairs:
        shutil.copyfile(os.path.join(args.output, name), target)
        print("wrote", target)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("-o", "--output", default="outlook")
    ap.add_argument("--T0", type=float, default=0.3)
    ap.add_argument("--ratios", type=numbers, default=[0.0, 0.3, 0.6], help="A / T0 of the cortices")
    ap.add_argument("--B", type=numbers, default=[0.0, 0.1, 0.2, 0.3], help="|B|: each is run with both signs")
    ap.add_argument("--cells", type=numbers, default=[2, 3, 4, 6])
    ap.add_argument("--cells-for", type=cells_for, action="append", default=[], metavar="A/T0=K,K,...",
                    help="other meshes for one cortex (a superset of --cells), e.g. 0=2,3,4,6,8")
    ap.add_argument("--seeds", type=numbers, default=[1, 2])
    ap.add_argument("--after", type=int, default=10, help="growth.stop_after_onset: steps past theta_c")
    ap.add_argument("--compression-theta", type=float, default=1.1,
                    help="the growth of the flat-state stress runs (before every onset)")
    ap.add_argument("-j", "--jobs", default="1")
    ap.add_argument("--draw-only", action="store_true")
    ap.add_argument("--publish", action="store_true", help="copy the csv and pictures into docs/")
    add_gyrify_option(ap)
    args = ap.parse_args()
    args.output = os.path.abspath(args.output)
    if len(args.cells) < 2:
        ap.error("--cells: at least two meshes (an extrapolation needs two)")
    args.cells_for = dict(args.cells_for)
    for r, ks in args.cells_for.items():
        if r not in args.ratios or not set(args.cells) <= set(ks) or ks != sorted(ks):
            ap.error(f"--cells-for {r:g}: a ratio of --ratios, its meshes increasing and holding every one of --cells")
    if any(not 0 <= r < 1 for r in args.ratios) or any(not 0 <= b < 1 for b in args.B):
        ap.error("--ratios and --B: in [0, 1)")
    rows, runs = [], []
    for r, B in cases(args):
        path = sweep_file(args, r, B)
        if not args.draw_only:
            gyrify(args, "sweep", "run", path, "-j", args.jobs, "--quiet")
            gyrify(args, "sweep", "reduce", path)
        these = runs_of(args, r, B)
        check_order(args, r, B, these)
        runs += these
        rows.append(summarise(args, r, B, these))
    if not args.draw_only:
        compression_runs(args)
    write_csv(args, runs)
    report(args, rows, runs, draw_compression(args))
    draw_theta_c(args, rows)
    draw_shapes(args, rows)
    if args.publish:
        publish(args)
    return 0


if __name__ == "__main__":
    sys.exit(main())
