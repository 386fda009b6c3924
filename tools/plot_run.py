#!/usr/bin/python3
"""Pictures of a gyrify result file.

  (a) the deformed slab at chosen stored steps, gray matter and white matter coloured, the
      mesh optionally drawn: one panel per step;
  (b) the observables against theta (contour length, <C^2>, thickness in sulci and gyri,
      mean wavelength, self-intersections), theta_c and theta_bifurcation marked.

usage: tools/plot_run.py RESULT.h5 [-o PREFIX] [--theta 1.5 2.0 2.5 | --fields 0 -1]
                         [--mesh] [--ylim Y0 Y1] [--xlim X0 X1]
writes PREFIX_shapes.png and PREFIX_observables.png (PREFIX: the result's name without .h5).
Use Debian's /usr/bin/python3 (python3-h5py, python3-matplotlib).
"""
import argparse
import math
import os
import sys

if not __package__:  # run as a file: import its folder as the package it is (tools/README.md)
    _folder = os.path.dirname(os.path.realpath(__file__))
    sys.path.insert(0, os.path.dirname(_folder))
    __package__ = os.path.basename(_folder)
from . import gyrify_result as gr  # noqa: E402
from ._require import pyplot, require  # noqa: E402

h5py, np, yaml, collections, patches = require("h5py", "numpy", "yaml", "matplotlib.collections",
                                               "matplotlib.patches")
plt = pyplot()

# The conventional colours of brain sections (also tools/render_paraview.py's).
GRAY_MATTER = (0.50, 0.50, 0.50)
WHITE_MATTER = (0.91, 0.89, 0.84)


def slab_width(f):
    """L_b, the period of the slab: geometry.width of the resolved scene the result holds (the
    columns need not be uniform: mesh.columns = follow_thickness)."""
    return float(yaml.safe_load(gr.text(f[gr.dataset.scene][()]))["geometry"]["width"])


def deformed_cells(f, index):
    """Deformed cell polygons [n_cells][m][2] of stored field `index`, cells across the seam
    unwrapped, and the region of each cell: the 4 corners of a bilinear cell, the 8 boundary
    nodes in turn of a biquadratic one (mesh.order 2: corners, then mid-edges, then the centre)."""
    X = f[gr.dataset.mesh_nodes][:]
    cells = f[gr.dataset.mesh_cells][:]
    if cells.shape[1] == 9:
        cells = cells[:, [0, 4, 1, 5, 2, 6, 3, 7]]
    width = slab_width(f)
    polys = (X + f[gr.dataset.field_displacement][index])[cells]
    ref = X[cells][:, :, 0]
    seam = ref.max(axis=1) - ref.min(axis=1) > 0.5 * width
    right = (ref < 0.5 * width) & seam[:, None]  # nodes of seam cells at x ~ 0 belong at x ~ L_b
    polys[:, :, 0] += np.where(right, width, 0.0)
    return polys, f[gr.dataset.mesh_region][:], width


def draw_slab(ax, f, index, mesh=False, xlim=None, ylim=None):
    polys, region, width = deformed_cells(f, index)
    colours = np.where(region[:, None] == 1, GRAY_MATTER, WHITE_MATTER)
    # The slab is periodic: draw the neighbouring periods too, so that material carried across
    # x = 0 or x = L_b shows in the window.
    for shift in (-width, 0.0, width):
        moved = polys.copy()
        moved[:, :, 0] += shift
        ax.add_collection(collections.PolyCollection(moved, facecolors=colours, edgecolors="k" if mesh else "face",
                                         linewidths=0.1 if mesh else 0.2))
    top = polys[region == 1][:, :, 1]
    ax.set_xlim(*(xlim or (0.0, width)))
    if ylim:
        ax.set_ylim(*ylim)
    else:  # the cortex and a band of white matter below it as deep as the folds
        lo, hi = top.min(), top.max()
        ax.set_ylim(lo - 0.5 * (hi - lo) - 0.1, hi + 0.05 * (hi - lo) + 0.05)
    ax.set_aspect("equal")
    ax.set_xlabel("x [cm]", fontsize=8)
    ax.set_ylabel("y [cm]", fontsize=8)
    ax.tick_params(labelsize=7)
    ax.set_title(f"theta = {f[gr.dataset.field_theta][index]:.3f}", fontsize=9)


def stored_indices(f, thetas, fields):
    stored = f[gr.dataset.field_theta][:]
    if thetas:
        return sorted({int(np.argmin(np.abs(stored - t))) for t in thetas})
    if fields:
        return [i % len(stored) for i in fields]
    picks = np.linspace(0, len(stored) - 1, min(4, len(stored)))
    return sorted({int(round(p)) for p in picks})


def plot_shapes(f, indices, args, out):
    n = len(indices)
    fig, axes = plt.subplots(n, 1, figsize=(10, 2.6 * n), squeeze=False)
    for ax, k in zip(axes[:, 0], indices):
        draw_slab(ax, f, k, mesh=args.mesh, xlim=args.xlim, ylim=args.ylim)
    axes[0, 0].legend(handles=[patches.Patch(facecolor=GRAY_MATTER, label="gray matter"),
                               patches.Patch(facecolor=WHITE_MATTER, edgecolor="0.6", label="white matter")],
                      fontsize=7, loc="lower right")
    fig.suptitle(f"{args.result} ({gr.text(f[gr.dataset.status][()])})", fontsize=10)
    fig.tight_layout()
    fig.savefig(out, dpi=130)


PANELS = [  # (series, label)
    ((gr.step.contour_length,), "contour length (cm)"),
    ((gr.step.mean_sq_curvature,), "<C^2> (cm^-2)"),
    ((gr.step.mean_thickness, gr.step.sulcal_thickness, gr.step.gyral_thickness), "thickness (cm)"),
    ((gr.step.mean_wavelength,), "<lambda_F> (cm)"),
    ((gr.step.self_intersections,), "crossing segment pairs"),
]


def plot_observables(f, args, out):
    steps = f[gr.dataset.steps]
    theta = steps[gr.step.theta][:]
    panels = [(names, label) for names, label in PANELS if all(n in steps for n in names)]
    if not panels:
        return False
    theta_c = float(f.attrs.get(gr.attribute.theta_c, math.nan))
    theta_b = float(f.attrs.get(gr.attribute.theta_bifurcation, math.nan))
    cols = 2
    rows = (len(panels) + 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(10, 2.8 * rows), squeeze=False)
    for ax, (names, label) in zip(axes.flat, panels):
        for name in names:
            ax.plot(theta, steps[name][:], lw=1.2, label=name.replace("_", " "))
        if gr.step.mean_sq_curvature in names:
            ax.axhline(float(f.attrs[gr.attribute.curvature_threshold]), color="0.5", lw=0.6, ls=":")
            ax.set_yscale("log")
        if gr.step.mean_wavelength in names:
            ax.set_yscale("log")
        if np.isfinite(theta_c):
            ax.axvline(theta_c, color="r", lw=0.8, ls="--", label=f"theta_c = {theta_c:.4f}")
        if np.isfinite(theta_b):
            ax.axvline(theta_b, color="b", lw=0.8, ls=":", label=f"theta_bifurcation = {theta_b:.4f}")
        ax.set_xlabel("theta")
        ax.set_ylabel(label)
        ax.legend(fontsize=7)
    for ax in list(axes.flat)[len(panels):]:
        ax.axis("off")
    fig.suptitle(f"{args.result} ({gr.text(f[gr.dataset.status][()])})", fontsize=10)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    return True


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("result")
    ap.add_argument("-o", "--output", default=None, help="prefix of the pictures")
    ap.add_argument("--theta", type=float, nargs="+", help="stored steps nearest these growths")
    ap.add_argument("--fields", type=int, nargs="+", help="stored field indices (-1: last)")
    ap.add_argument("--mesh", action="store_true", help="draw cell edges")
    ap.add_argument("--xlim", type=float, nargs=2, default=None)
    ap.add_argument("--ylim", type=float, nargs=2, default=None)
    args = ap.parse_args()
    prefix = args.output or (args.result[:-3] if args.result.endswith(".h5") else args.result)
    with h5py.File(args.result, "r") as f:
        if gr.dataset.fields in f:
            plot_shapes(f, stored_indices(f, args.theta, args.fields), args, prefix + "_shapes.png")
            print(prefix + "_shapes.png")
        if plot_observables(f, args, prefix + "_observables.png"):
            print(prefix + "_observables.png")


if __name__ == "__main__":
    main()
