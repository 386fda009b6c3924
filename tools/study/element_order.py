#!/usr/bin/python3
"""What accuracy costs in time for each element order (docs/accuracy.md, Element order).

  tools/study/element_order.py [-o DIR] [--order1 2,3,4,6,8,12,16] [--order2 2,3,4,6,8]
        [--uneven1 2,3,4,6,8] [--uneven2 2,3,4,6] [--draw-only] [--gyrify PATH]

Two scenes, each on the self-similar family mesh.cells_across = k (docs/accuracy.md, Self-similar
refinement) for mesh.order 1 (bilinear cells) and 2 (biquadratic), one run per (order, k), one
after the other (their times are comparable; the machine is shared, so they are rough):
  bilayer box   configs/accuracy/bilayer_box.yaml: the homogeneous cortex T = 0.25 in a 6 x 3 box.
                theta_bifurcation against the box's theta_b of the 1-D Fourier-mode problem
                (gyrify stability --bilayer, an independent discretisation converged to 1e-10),
                the critical mode's wavelength against that problem's box mode, and theta_c
                against its extrapolation on the order-2 family.
  uneven cortex configs/accuracy/tiny_fit.yaml: T0 = 0.2, A = 0.1 on a 2 x 2 slab, with the study's
                perturbation (band-limited, the same field on every mesh: docs/perturbation.md;
                the scene's own nodal one draws another field on every mesh, and theta_c then
                jumps between meshes by 0.03). theta_c against its extrapolation on the order-2
                family (Richardson through the finest three). The bilayer box keeps its own
                perturbation: theta_bifurcation does not depend on it.
Each run's CPU time, wall time (the result's timings), peak memory and Newton / Krylov totals are
kept. The cost is the CPU time: on a shared machine a run's wall time grows with what else runs
(the same run took 4.8 s and 16 s of wall, 4.1 s of CPU both times).

Writes DIR/element_order.csv (one row per run), DIR/element_order.md (the tables, the observed
orders, the cheapest run of each order within 0.1 % of (theta_b - 1) of theta_b and the ratio of
their costs) and DIR/element_order.png (error against wall time, both orders, every quantity:
the Pareto picture). A rerun skips the runs whose results are there; --draw-only runs nothing.
"""
import argparse
import csv
import math
import os
import subprocess
import sys

if not __package__:  # run as a file: import tools/ as the package it is (tools/README.md)
    _folder = os.path.dirname(os.path.dirname(os.path.realpath(__file__)))
    sys.path.insert(0, os.path.dirname(_folder))
    __package__ = os.path.basename(_folder) + ".study"
from .. import gyrify_result as gr  # noqa: E402
from .._require import add_gyrify_option, checkout, pyplot, require  # noqa: E402
from ..accuracy import study_perturbation  # noqa: E402

h5py, np = require("h5py", "numpy")

ROOT = checkout()
SCENES = {"bilayer": os.path.join(ROOT, "configs", "accuracy", "bilayer_box.yaml"),
          "uneven": os.path.join(ROOT, "configs", "accuracy", "tiny_fit.yaml")}
TARGET = 1e-3  # theta_bifurcation within 0.1 % of theta_b - 1
COLUMNS = ["scene", "order", "k", "cells", "dofs", "theta_c", "theta_bifurcation", "wavelength", "cpu_s", "wall_s",
           "peak_MB",
           "newton_iterations", "krylov_iterations", "status"]


def integers(text):
    return [int(v) for v in text.split(",") if v]


def parse_args(argv):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("-o", "--output", default="element_order", help="study folder (default element_order)")
    ap.add_argument("--order1", type=integers, default=[2, 3, 4, 6, 8, 12, 16], help="k of the bilinear bilayer runs")
    ap.add_argument("--order2", type=integers, default=[2, 3, 4, 6, 8], help="k of the biquadratic bilayer runs")
    ap.add_argument("--uneven1", type=integers, default=[2, 3, 4, 6, 8], help="k of the bilinear uneven runs")
    ap.add_argument("--uneven2", type=integers, default=[2, 3, 4, 6], help="k of the biquadratic uneven runs")
    ap.add_argument("--draw-only", action="store_true", help="run nothing; tabulate and draw what is there")
    add_gyrify_option(ap)
    return ap.parse_args(argv)


def result_path(args, scene, order, k):
    return os.path.join(os.path.abspath(args.output), f"{scene}_order{order}_k{k}.h5")


def run(args, scene, order, k):
    path = result_path(args, scene, order, k)
    if os.path.exists(path) or args.draw_only:
        return path
    cmd = [args.gyrify, "run", SCENES[scene], "-o", path, "--quiet", "--set", "mesh.cells_x=0",
           "--set", f"mesh.cells_across={k}", "--set", f"mesh.order={order}", "--set", "output.fields_every=0"]
    if scene == "bilayer":  # the onset and the critical mode; no step past it is needed
        cmd += ["--set", "observables.compute=[curvature, bifurcation]"]
    else:
        cmd += sum((["--set", f"{key}={value}"] for key, value in study_perturbation().items()), [])
    print("$", " ".join(cmd), flush=True)
    code = subprocess.run(cmd).returncode
    if code not in (0, gr.exit_code.failed):
        sys.exit(f"tools/study/element_order.py: {' '.join(cmd)} exited with {code}")
    return path


def row(scene, order, k, path):
    r = {c: math.nan for c in COLUMNS}
    r.update(scene=scene, order=order, k=k, status="missing")
    if not os.path.exists(path):
        return r
    with gr.Result(path) as f:
        nodes = f.mesh()[0]
        r.update(cells=int(f.file[gr.dataset.mesh_cells].shape[0]), dofs=2 * int(np.count_nonzero(nodes[:, 1] > 0.0)),
                 theta_c=f.theta_c, theta_bifurcation=f.theta_bifurcation,
                 wavelength=float(f.attr(gr.attribute.theta_bifurcation_wavelength, math.nan)),
                 wall_s=f.timings().get("total", math.nan), cpu_s=float(f.attr(gr.attribute.cpu_seconds, math.nan)),
                 peak_MB=float(f.attr(gr.attribute.peak_memory_bytes, math.nan)) / 1e6,
                 newton_iterations=int(np.sum(f.steps(gr.step.newton_iterations))),
                 krylov_iterations=int(np.sum(f.steps(gr.step.linear_iterations))), status=f.status)
    return r


def bilayer_reference(args):
    """theta_b and the wavelength of the box's critical mode from the 1-D Fourier-mode problem."""
    out = os.path.join(os.path.abspath(args.output), "bilayer_stability.h5")
    if not os.path.exists(out):
        subprocess.run([args.gyrify, "stability", "--bilayer", SCENES["bilayer"], "--out", out], check=True,
                       capture_output=True)
    with h5py.File(out, "r") as f:
        return float(f.attrs["box_theta_b"]), float(f.attrs["box_wavelength"])


def richardson(rows, quantity):
    """(value, error, order) through the finest three finite values of the rows (by k), the error
    the change from the next-coarser three, at least a tenth of the correction."""
    pts = [(1.0 / r["k"], r[quantity]) for r in sorted(rows, key=lambda r: r["k"]) if math.isfinite(r[quantity])]

    def through(p):
        (h1, v1), (h2, v2), (h3, v3) = p
        lo, hi = 0.25, 8.0
        ratio = (v1 - v2) / (v2 - v3) if v2 != v3 else math.nan
        if not (ratio > 0):
            return None
        f = lambda q: (h1 ** q - h2 ** q) / (h2 ** q - h3 ** q) - ratio  # noqa: E731
        if f(lo) * f(hi) > 0:
            return None
        for _ in range(100):
            mid = 0.5 * (lo + hi)
            (lo, hi) = (mid, hi) if f(lo) * f(mid) > 0 else (lo, mid)
        q = 0.5 * (lo + hi)
        return v3 - (v2 - v3) * h3 ** q / (h2 ** q - h3 ** q), q

    if len(pts) < 3:
        return math.nan, math.nan, math.nan
    fine = through(pts[-3:])
    if fine is None:
        return math.nan, math.nan, math.nan
    coarse = through(pts[-4:-1]) if len(pts) >= 4 else None
    correction = abs(fine[0] - pts[-1][1])
    error = max(abs(fine[0] - coarse[0]), 0.1 * correction) if coarse else correction
    return fine[0], error, fine[1]


def observed_order(rows, quantity, exact):
    """Least-squares slope of log |v - exact| against log k over the rows (the order p of h^p)."""
    pts = [(math.log(r["k"]), math.log(abs(r[quantity] - exact))) for r in rows
           if math.isfinite(r[quantity]) and r[quantity] != exact]
    if len(pts) < 2:
        return math.nan
    return -float(np.polyfit([p[0] for p in pts], [p[1] for p in pts], 1)[0])


def cheapest(rows, quantity, exact, tolerance):
    meeting = [r for r in rows if math.isfinite(r[quantity]) and abs(r[quantity] - exact) <= tolerance]
    return min(meeting, key=lambda r: r["cpu_s"]) if meeting else None


def write_table(args, rows, refs):
    out = os.path.abspath(args.output)
    with open(os.path.join(out, "element_order.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(COLUMNS)
        for r in rows:
            w.writerow([r[c] for c in COLUMNS])
    theta_b, wavelength = refs["bilayer"]["theta_bifurcation"][0], refs["bilayer"]["wavelength"][0]
    lines = ["# Element order: what accuracy costs", "",
             f"Bilayer box: theta_b = {theta_b:.10f}, box wavelength {wavelength:g} (gyrify stability --bilayer); "
             "theta_c references extrapolated on the order-2 family (value +- error, observed order):", ""]
    for scene, quantities in refs.items():
        for q, (v, e, p) in quantities.items():
            lines.append(f"- {scene} {q}: {v:.7g} +- {e:.2g} (order {p:.3g})")
    lines += ["", "| scene | order | k | cells | dofs | theta_c (error) | theta_bifurcation (error) | wavelength | "
              "CPU [s] | wall [s] | peak [MB] | Newton | Krylov |", "|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        ref = refs[r["scene"]]
        err = {q: abs(r[q] - ref[q][0]) if q in ref else math.nan for q in ("theta_c", "theta_bifurcation")}
        lines.append(f"| {r['scene']} | {r['order']} | {r['k']} | {r['cells']} | {r['dofs']} | "
                     f"{r['theta_c']:.6f} ({err['theta_c']:.2g}) | {r['theta_bifurcation']:.7f} "
                     f"({err['theta_bifurcation']:.2g}) | {r['wavelength']:g} | {r['cpu_s']:.2f} | {r['wall_s']:.2f} | "
                     f"{r['peak_MB']:.0f} | {r['newton_iterations']} | {r['krylov_iterations']} |")
    lines.append("")
    bil = [r for r in rows if r["scene"] == "bilayer"]
    for order in (1, 2):
        mine = [r for r in bil if r["order"] == order]
        lines.append(f"- order {order}: theta_bifurcation converges at order "
                     f"{observed_order(mine, 'theta_bifurcation', theta_b):.2f} (fit of log error against log k)")
    best = {o: cheapest([r for r in bil if r["order"] == o], "theta_bifurcation", theta_b, TARGET * (theta_b - 1.0))
            for o in (1, 2)}
    for o, r in best.items():
        lines.append(f"- cheapest order-{o} run within 0.1 % of theta_b - 1 ({TARGET * (theta_b - 1):.2g}): "
                     + (f"k = {r['k']}, {r['cpu_s']:.2f} s CPU, {r['peak_MB']:.0f} MB" if r else "none of the runs"))
    if best[1] and best[2]:
        lines.append(f"- cost ratio order 1 / order 2: {best[1]['cpu_s'] / best[2]['cpu_s']:.1f} in CPU time, "
                     f"{best[1]['peak_MB'] / best[2]['peak_MB']:.1f} in memory")
    with open(os.path.join(out, "element_order.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))


def draw(args, rows, refs):
    plt = pyplot()
    panels = [("bilayer", "theta_bifurcation"), ("bilayer", "theta_c"), ("uneven", "theta_c")]
    fig, axes = plt.subplots(1, len(panels), figsize=(13, 4))
    for ax, (scene, q) in zip(axes, panels):
        ref = refs[scene][q][0]
        for order, marker in ((1, "o"), (2, "s")):
            sel = sorted((r for r in rows if r["scene"] == scene and r["order"] == order and math.isfinite(r[q])),
                         key=lambda r: r["k"])
            if not sel or not math.isfinite(ref):
                continue
            ax.plot([r["cpu_s"] for r in sel], [abs(r[q] - ref) for r in sel], marker=marker, label=f"order {order}")
            for r in sel:
                ax.annotate(f"{r['k']}", (r["cpu_s"], abs(r[q] - ref)), fontsize=7, xytext=(3, 3),
                            textcoords="offset points")
        if q == "theta_bifurcation":
            ax.axhline(TARGET * (ref - 1.0), color="gray", lw=0.8, ls="--", label="0.1 % of theta_b - 1")
        if not ax.lines:
            continue
        ax.set(xscale="log", yscale="log", xlabel="CPU time [s], 1 rank", ylabel=f"|{q} - reference|",
               title=f"{scene}: {q}")
        ax.legend(fontsize=8)
    fig.suptitle("Error against cost, k = cells across the thinnest cortex at each point")
    fig.tight_layout()
    fig.savefig(os.path.join(os.path.abspath(args.output), "element_order.png"), dpi=120)


def main(argv=None):
    args = parse_args(argv)
    os.makedirs(args.output, exist_ok=True)
    plan = [("bilayer", 1, k) for k in args.order1] + [("bilayer", 2, k) for k in args.order2] + \
           [("uneven", 1, k) for k in args.uneven1] + [("uneven", 2, k) for k in args.uneven2]
    rows = [row(s, o, k, run(args, s, o, k)) for s, o, k in plan]
    theta_b, wavelength = bilayer_reference(args)
    refs = {"bilayer": {"theta_bifurcation": (theta_b, 0.0, math.nan), "wavelength": (wavelength, 0.0, math.nan),
                        "theta_c": richardson([r for r in rows if r["scene"] == "bilayer" and r["order"] == 2],
                                              "theta_c")},
            "uneven": {"theta_c": richardson([r for r in rows if r["scene"] == "uneven" and r["order"] == 2],
                                             "theta_c")}}
    write_table(args, rows, refs)
    draw(args, rows, refs)
    return 0


if __name__ == "__main__":
    sys.exit(main())
