#!/usr/bin/python3
"""The phase map of a sweep (gyrify sweep reduce; layout in jobs/PhaseMap.hpp):

  (a) theta_c over (T0, A) as a heat map with contours: A/T0 (or A) across, T0 up; each cell
      labelled with its mean over the seeds; failed points crossed, missing ones circled;
  (b) cuts theta_c(A) at each T0, with the seeds' standard deviation as error bars.

and a Markdown table of theta_c (mean +- std) on stdout. A sweep with a refinement axis
(mesh.cells_across, mesh.level, ...) is shown extrapolated to the refined mesh: the map holds
the extrapolated values, the cuts carry two error bars (the extrapolation's error, wide caps; its
sum with the seeds' spread at the finest mesh, thin), the finest mesh's values are drawn beside
them, and the table gives value +- discretisation error +- seed spread with the method
(R: Richardson, L: linear, -: none).

  tools/plot_phase_map.py phase_map.h5 [-o PREFIX] [--quantity theta_c|theta_bifurcation|wavelength|thickness_ratio|folds]

writes PREFIX_map.png and PREFIX_cuts.png (PREFIX: the file's name without .h5).
"""
import argparse
import os
import sys

if not __package__:  # run as a file: import its folder as the package it is (tools/README.md)
    _folder = os.path.dirname(os.path.realpath(__file__))
    sys.path.insert(0, os.path.dirname(_folder))
    __package__ = os.path.basename(_folder)
from . import gyrify_result as gr  # noqa: E402
from ._require import pyplot, require  # noqa: E402

np, _ = require("numpy", "h5py")
plt = pyplot()

LABELS = {"theta_c": r"$\theta_c$", "theta_bifurcation": r"$\theta_{\rm bifurcation}$",
          "wavelength": r"$\langle\lambda_F\rangle$ [cm]", "thickness_ratio": "sulcal / gyral thickness",
          "folds": "folds"}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("phase_map")
    ap.add_argument("-o", "--output", help="prefix of the pictures")
    ap.add_argument("--quantity", default="theta_c", choices=sorted(LABELS))
    args = ap.parse_args()
    prefix = args.output or os.path.splitext(args.phase_map)[0]
    q = args.quantity
    m = gr.PhaseMap(args.phase_map)
    T0, a, a_name, status = m.T0, m.a_axis, m.a_axis_name, m.status
    mean, std, per_seed = m.mean[q], m.std[q], m.per_seed[q]
    refined = bool(m.extrapolated)
    finest, error = mean, None
    if refined:  # the map shows the extrapolation; the seeds' spread is the finest mesh's
        mean, error = m.extrapolated[q], m.error[q]
    pm = gr.phase_map
    counts = {k: int(m.attrs[k]) for k in (pm.points, pm.points_done, pm.points_failed, pm.points_missing)}
    a_label = "A / T0" if a_name == "A_over_T0" else "A [cm]"
    nT, nA, nS = per_seed.shape

    # (a) the map: cells centred on the sampled values.
    def edges(v):
        if len(v) == 1:
            return np.array([v[0] - 0.5, v[0] + 0.5])
        mid = 0.5 * (v[1:] + v[:-1])
        return np.concatenate([[2 * v[0] - mid[0]], mid, [2 * v[-1] - mid[-1]]])

    fig, ax = plt.subplots(figsize=(6.4, 4.8))
    image = ax.pcolormesh(edges(a), edges(T0), np.ma.masked_invalid(mean), cmap="viridis_r", shading="flat")
    fig.colorbar(image, ax=ax, label=LABELS[q] + (" (extrapolated)" if refined else " (mean over seeds)"))
    if nT > 1 and nA > 1 and np.isfinite(mean).sum() >= 4:
        A_grid, T_grid = np.meshgrid(a, T0)
        contours = ax.contour(A_grid, T_grid, np.ma.masked_invalid(mean), colors="white", linewidths=0.8)
        ax.clabel(contours, fmt="%.3g", fontsize=7)
    for t in range(nT):
        for k in range(nA):
            if np.isfinite(mean[t, k]):
                ax.text(a[k], T0[t], "%.3f" % mean[t, k], ha="center", va="center", fontsize=7, color="k",
                        bbox=dict(boxstyle="round,pad=0.1", fc="white", alpha=0.6, lw=0))
            failed = np.sum(status[t, k] == 1)
            missing = np.sum((status[t, k] != 0) & (status[t, k] != 1))
            if failed:
                ax.plot(a[k], T0[t], "rx", ms=12, mew=2)
            if missing:
                ax.plot(a[k], T0[t], "o", mfc="none", mec="orange", ms=14, mew=1.5)
    ax.set_xlabel(a_label)
    ax.set_ylabel("T0 [cm]")
    ax.set_title("%s: %d/%d points done, %d failed (x), %d missing (o)" % (
        LABELS[q], counts["points_done"], counts["points"], counts["points_failed"], counts["points_missing"]),
        fontsize=9)
    fig.tight_layout()
    fig.savefig(prefix + "_map.png", dpi=130)

    # (b) cuts at fixed T0.
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    for t in range(nT):
        if refined:
            total = np.hypot(np.nan_to_num(error[t]), np.nan_to_num(std[t]))
            line = ax.errorbar(a, mean[t], yerr=total, marker="o", capsize=2, elinewidth=0.8,
                               label="T0 = %.3g cm, extrapolated" % T0[t])
            ax.errorbar(a, mean[t], yerr=np.nan_to_num(error[t]), fmt="none", capsize=5, color=line[0].get_color())
            ax.plot(a, finest[t], "--", color=line[0].get_color(), alpha=0.5, lw=0.8)
        else:
            line = ax.errorbar(a, mean[t], yerr=np.nan_to_num(std[t]), marker="o", capsize=3,
                               label="T0 = %.3g cm" % T0[t])
        for s in range(nS):
            ax.plot(a, per_seed[t, :, s], ".", color=line[0].get_color(), alpha=0.4)
    ax.set_xlabel(a_label)
    ax.set_ylabel(LABELS[q])
    ax.legend(fontsize=8)
    ax.set_title(("extrapolated to the refined mesh (wide caps: its error; thin: with the seeds' spread)\n"
                  "dashed: the finest mesh; dots: its %d seeds" if refined else
                  "cuts at fixed T0 (dots: the %d seeds, bars: their standard deviation)") % nS, fontsize=7 if refined else 9)
    fig.tight_layout()
    fig.savefig(prefix + "_cuts.png", dpi=130)

    methods = {gr.extrapolation_method.richardson: "R", gr.extrapolation_method.linear: "L"}
    print("| T0 \\ %s | %s |" % (a_label, " | ".join("%.3g" % x for x in a)))
    print("|---|%s" % ("---|" * nA))
    for t in range(nT):
        cells = []
        for k in range(nA):
            if not np.isfinite(mean[t, k]):
                cells.append("—")
            elif refined:
                cells.append("%.4f ± %.4f ± %.4f %s" % (mean[t, k], error[t, k], std[t, k],
                                                       methods.get(int(m.method[q][t, k]), "-")))
            else:
                cells.append("%.4f ± %.4f" % (mean[t, k], std[t, k]))
        print("| %.3g | %s |" % (T0[t], " | ".join(cells)))
    if refined:
        print("\n(value ± discretisation error ± seeds' spread at the finest mesh; R Richardson, L linear)")
    print("\nwrote %s_map.png and %s_cuts.png" % (prefix, prefix), file=sys.stderr)


if __name__ == "__main__":
    main()
