#!/usr/bin/python3
"""Draw the deformed slab of a gyrify result file: gray matter and white matter coloured.

usage: tools/plot_shape.py RESULT.h5 [-o OUT.png] [--field K] [--mesh] [--ylim Y0 Y1]
"""
import argparse

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.collections import PolyCollection


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("result")
    ap.add_argument("-o", "--output", default=None)
    ap.add_argument("--field", type=int, default=-1, help="stored field index (default: last)")
    ap.add_argument("--mesh", action="store_true", help="draw cell edges")
    ap.add_argument("--ylim", type=float, nargs=2, default=None)
    a = ap.parse_args()
    with h5py.File(a.result, "r") as f:
        X = f["mesh/nodes"][:]
        cells = f["mesh/cells"][:]
        region = f["mesh/region"][:]
        u = f["fields/displacement"][a.field]
        theta = f["fields/theta"][a.field]
        status = f["status"][()].decode()
        width = float(X[:, 0].max() + (X[1, 0] - X[0, 0]))
    x = X + u
    polys = x[cells]
    # Cells across the periodic seam: move their right-hand nodes by one period.
    seam = X[cells][:, :, 0].max(axis=1) - X[cells][:, :, 0].min(axis=1) > 0.5 * width
    for c in np.nonzero(seam)[0]:
        for a_ in range(4):
            if X[cells[c, a_], 0] < 0.5 * width:
                polys[c, a_, 0] += width
    colours = np.where(region[:, None] == 1, [0.80, 0.45, 0.45], [0.93, 0.90, 0.80])
    fig, ax = plt.subplots(figsize=(10, 4))
    # The slab is periodic: draw the neighbouring periods too, so material carried across x = 0
    # or x = L_b by u_x shows in the window [0, L_b).
    for shift in (-width, 0.0, width):
        moved = polys.copy()
        moved[:, :, 0] += shift
        ax.add_collection(PolyCollection(moved, facecolors=colours, edgecolors="k" if a.mesh else "face",
                                         linewidths=0.1 if a.mesh else 0.2))
    ax.set_xlim(0, width)
    ax.set_ylim(*(a.ylim or (x[:, 1].min(), x[:, 1].max() * 1.02)))
    ax.set_aspect("equal")
    ax.set_title(f"{a.result}: theta = {theta:.3f} ({status})")
    fig.tight_layout()
    fig.savefig(a.output or a.result.replace(".h5", "") + "_shape.png", dpi=130)


if __name__ == "__main__":
    main()
