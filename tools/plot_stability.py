#!/usr/bin/python3
"""Figures and tables of the plate stability model (docs/physics.md, The analytic model, docs/plate_stability.md),
from `gyrify stability` runs:
  (a) the critical modes for kappa1/kappa0 in {0, 0.3, 0.5, 0.7, 0.9} at E_hat = 2000 kappa0/L^3;
  (b) for kappa1/kappa0 = 0.5, the unstable modes at several gamma below gamma_c;
  (c) the threshold table gamma_c(kappa1/kappa0) and its convergence in the truncation N.

  tools/plot_stability.py [--gyrify build/gyrify] [--out build/studies/plate] [--report docs/plate_stability.md]

The critical eigenvalue is exactly double (docs/plate_stability.md); each figure shows, within
the critical pair, the deflection most concentrated at the rigidity minimum x = 3L/4 (and, dashed,
the one orthogonal to it).
"""
import argparse
import os
import re
import subprocess
import sys
import time

if not __package__:  # run as a file: import its folder as the package it is (tools/README.md)
    _folder = os.path.dirname(os.path.realpath(__file__))
    sys.path.insert(0, os.path.dirname(_folder))
    __package__ = os.path.basename(_folder)
from . import gyrify_result as gr  # noqa: E402
from ._require import add_gyrify_option, checkout, pyplot, require  # noqa: E402

h5py, np = require("h5py", "numpy")
plt = pyplot()

ROOT = checkout()
BEGIN, END = "<!-- plate:begin -->", "<!-- plate:end -->"
RATIOS = (0.0, 0.3, 0.5, 0.7, 0.9)


def stability(args, name, *options):
    out = os.path.join(args.out, name + ".h5")
    cmd = [args.gyrify, "stability", "--E-hat", str(args.E_hat), "--modes", str(args.modes), "-o", out, *options]
    text = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    return h5py.File(out, "r"), text


def localised_pair(x, h0, h1):
    """The combinations of h0, h1 most and least concentrated within L/8 of x = 3/4."""
    near = np.abs(x - 0.75) < 0.125
    H = np.vstack([h0, h1])
    A = H[:, near] @ H[:, near].T
    B = H @ H.T
    w, v = np.linalg.eig(np.linalg.solve(B, A))
    order = np.argsort(-w.real)
    out = []
    for i in order:
        h = v[:, i].real @ H
        h /= h[np.argmax(np.abs(h))]
        out.append((h, w[i].real))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    add_gyrify_option(ap)
    ap.add_argument("--out", default=os.path.join(ROOT, "build", "studies", "plate"))
    ap.add_argument("--report", default=os.path.join(ROOT, "docs", "plate_stability.md"))
    ap.add_argument("--E-hat", dest="E_hat", type=float, default=2000.0)
    ap.add_argument("--modes", type=int, default=64)
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)

    rows = []
    fig, axes = plt.subplots(len(RATIOS), 1, figsize=(7, 1.6 * len(RATIOS)), sharex=True)
    for ax, r in zip(axes, RATIOS):
        f, text = stability(args, f"critical_{r:g}", "--threshold", "--kappa-ratio", str(r), "--count", "3")
        conv = dict(zip(f[gr.plate.convergence_modes][()].astype(int), f[gr.plate.convergence_gamma_c][()]))
        x, P, ev = f[gr.plate.x][()], f[gr.plate.profiles][()], f[gr.plate.eigenvalues][()]
        (h, frac), (h_other, frac_other) = localised_pair(x, P[0], P[1])
        rows.append((r, float(f.attrs[gr.plate.gamma_c]), conv, frac, ev))
        ax.plot(x, h, "-", label=f"{100 * frac:.0f}% of h^2 near the minimum")
        ax.plot(x, h_other, "--", lw=0.8, label=f"{100 * frac_other:.0f}%")
        ax.plot(x, 0.4 * np.sin(2 * np.pi * x) - 1.6, ":", color="0.5", lw=0.8)  # kappa(x), shifted
        ax.set_ylabel(f"k1/k0 = {r:g}", fontsize=8)
        ax.legend(fontsize=6, loc="upper left")
        ax.set_ylim(-2.2, 1.2)
    axes[-1].set_xlabel("x / L   (dotted: kappa(x); minimum at x = 3L/4)")
    fig.suptitle(f"critical modes at gamma_c, E_hat = {args.E_hat:g} kappa0 / L^3", fontsize=9)
    fig.tight_layout()
    img_dir = os.path.join(os.path.dirname(args.report), "img")
    os.makedirs(img_dir, exist_ok=True)
    fig.savefig(os.path.join(img_dir, "plate_critical_modes.png"), dpi=110)

    gamma_c = [g for r, g, *_ in rows if r == 0.5][0]
    factors = (1.0, 1.25, 1.5, 2.0)
    fig, axes = plt.subplots(len(factors), 1, figsize=(7, 1.8 * len(factors)), sharex=True)
    below = []
    for ax, s in zip(axes, factors):
        f, _ = stability(args, f"below_{s:g}", "--kappa-ratio", "0.5", "--gamma", repr(s * gamma_c), "--count", "8")
        x, P, ev = f[gr.plate.x][()], f[gr.plate.profiles][()], f[gr.plate.eigenvalues][()]
        unstable = int(np.sum(ev < 1e-6 * abs(gamma_c)))
        below.append((s, s * gamma_c, unstable, ev))
        for k in range(0, unstable, 2):  # one of each (double) pair: the most localised
            h, frac = localised_pair(x, P[k], P[k + 1])[0] if k + 1 < len(ev) else (P[k], 0)
            ax.plot(x, h, lw=1.0, label=f"eigenvalue {ev[k]:.4g}")
        ax.set_ylabel(f"gamma = {s:g} gamma_c", fontsize=8)
        ax.legend(fontsize=6, loc="upper left")
    axes[-1].set_xlabel("x / L")
    fig.suptitle("unstable modes below gamma_c, kappa1/kappa0 = 0.5", fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(img_dir, "plate_modes_below_threshold.png"), dpi=110)

    Ns = sorted(rows[0][2])
    lines = [BEGIN, "", f"Generated by `tools/plot_stability.py` on {time.strftime('%Y-%m-%d')}: "
             f"E_hat = {args.E_hat:g} kappa0 / L^3, N = {args.modes} (bisection to 1e-8 relative).", "",
             "| kappa1 / kappa0 | gamma_c (kappa0 / L^2) | " + " | ".join(f"N = {n}" for n in Ns) +
             " | h^2 within L/8 of the minimum |",
             "|---|---|" + "---|" * len(Ns) + "---|"]
    for r, g, conv, frac, ev in rows:
        lines.append(f"| {r:g} | {g:.10g} | " + " | ".join(f"{conv[n]:.10g}" for n in Ns) + f" | {100 * frac:.1f}% |")
    lines += ["", "Below gamma_c (kappa1 / kappa0 = 0.5): eigenvalues <= 0 (within 1e-6 |gamma_c|) among the 8 lowest computed; each double eigenvalue counts twice.", "",
              "| gamma / gamma_c | gamma | eigenvalues <= 0 | lowest eigenvalues |", "|---|---|---|---|"]
    for s, g, unstable, ev in below:
        lines.append(f"| {s:g} | {g:.6g} | {unstable} | {', '.join(f'{e:.4g}' for e in ev[:6])} |")
    lines += ["", "![critical modes](img/plate_critical_modes.png)", "",
              "![modes below the threshold](img/plate_modes_below_threshold.png)", "", END]
    text = open(args.report).read()
    text = re.sub(re.escape(BEGIN) + ".*?" + re.escape(END), lambda _: "\n".join(lines), text, flags=re.S)
    open(args.report, "w").write(text)
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    sys.exit(main())
