#!/usr/bin/python3
"""Wavelength study of the homogeneous cortex (SPEC.md section 6; docs/wavelength.md).

Runs configs/paper/homogeneous.yaml (A = 0, L_b = 100) for several thicknesses T at several
cell widths dx = T / c, each up to a few steps past theta_c (growth.stop_after_onset), then:
  * the mean wavelength <lambda_F> at the first step past theta_c, per run;
  * its linear extrapolation in dx to dx -> 0, per T;
  * the fit <lambda> = c_fit T of the extrapolated points, with R^2;
  * theta_c and sulcal / gyral thickness per run;
  * the sensitivity to the noise (amplitude halved and doubled, two more seeds) at one T.
Results go to OUT/ (one HDF5 file per run, reused when present: the study resumes) and the
report (table, figure) between the markers of docs/wavelength.md.

  tools/study/wavelength_study.py run      # the runs that are missing
  tools/study/wavelength_study.py report   # the table and the figure from the runs present
  tools/study/wavelength_study.py all      # both
"""
import argparse
import os
import re
import subprocess
import sys
import time

import h5py
import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCENE = os.path.join(ROOT, "configs", "paper", "homogeneous.yaml")
BEGIN, END = "<!-- study:begin -->", "<!-- study:end -->"
FILM_SUBSTRATE_SLOPE = np.pi * (2 * 3.0 / ((1 - 0.35 ** 2) * 1.0)) ** (1.0 / 3.0)  # 5.96


def run_name(T, c, tag=""):
    return f"T{T:.2f}_c{c:g}{tag}.h5"


def runs(args):
    """(file name, --set overrides) of every run of the study."""
    out = []
    common = ["growth.stop_after_onset=%d" % args.past_onset, "output.fields_every=10",
              "observables.compute=[contour_length, curvature, thickness, spectrum, self_intersections]"]
    for T in args.thicknesses:
        for c in args.refinements:
            cells = int(round(c * 100.0 / T))
            out.append((run_name(T, c), common + [f"geometry.thickness.base={T}", f"mesh.cells_x={cells}"]))
    T, c = args.noise_thickness, args.noise_refinement
    cells = int(round(c * 100.0 / T))
    base = common + [f"geometry.thickness.base={T}", f"mesh.cells_x={cells}"]
    for a in (0.035, 0.14):
        out.append((run_name(T, c, f"_a{a:g}"), base + [f"effects.noise.amplitude={a}"]))
    for seed in (2, 3):
        out.append((run_name(T, c, f"_seed{seed}"), base + [f"effects.noise.seed={seed}"]))
    return out


def do_runs(args):
    os.makedirs(args.out, exist_ok=True)
    todo = [(n, s) for n, s in runs(args) if not os.path.exists(os.path.join(args.out, n))]
    print(f"{len(todo)} runs to do in {args.out}", flush=True)
    for name, sets in todo:
        cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(args.ranks),
               args.gyrify, "run", SCENE, "--quiet", "-o", os.path.join(args.out, name)]
        for s in sets:
            cmd += ["--set", s]
        t0 = time.time()
        rc = subprocess.call(cmd)
        print(f"{name}: exit {rc}, {time.time() - t0:.0f} s", flush=True)


def first_past_onset(f):
    """Index of the first step with <C^2> >= threshold, or None."""
    c2 = f["steps/mean_sq_curvature"][()]
    hit = np.nonzero(c2 >= f.attrs["curvature_threshold"])[0]
    return int(hit[0]) if hit.size else None


def measure(path):
    with h5py.File(path, "r") as f:
        s = f["steps"]
        i = first_past_onset(f)
        last = len(s["theta"]) - 1
        cells = f["mesh/cells"].shape[0]
        nx = len(np.unique(np.round(f["mesh/nodes"][:, 0], 9)))
        return dict(
            status=f["status"][()].decode(), theta_c=float(f.attrs["theta_c"]),
            lam=float(s["mean_wavelength"][i]) if i is not None else np.nan,
            theta_first=float(s["theta"][i]) if i is not None else np.nan,
            theta_last=float(s["theta"][last]),
            sulcal=float(s["sulcal_thickness"][last]), gyral=float(s["gyral_thickness"][last]),
            crossings=int(np.max(s["self_intersections"][()])),
            cells=cells, dx=100.0 / nx, seconds=float(f["timings/total"][()]),
            ranks=f.attrs["ranks"].decode() if isinstance(f.attrs["ranks"], bytes) else str(f.attrs["ranks"]))


def linear_fit(x, y):
    """y = a + b x by least squares: (a, b)."""
    b, a = np.polyfit(x, y, 1)
    return a, b


def report(args):
    rows, extrap = [], {}
    for T in args.thicknesses:
        pts = []
        for c in args.refinements:
            p = os.path.join(args.out, run_name(T, c))
            if not os.path.exists(p):
                continue
            m = measure(p)
            m.update(T=T, c=c)
            rows.append(m)
            if np.isfinite(m["lam"]):
                pts.append((m["dx"], m["lam"], m["theta_c"]))
        if len(pts) >= 2:
            dx, lam, tc = map(np.array, zip(*pts))
            extrap[T] = dict(lam=linear_fit(dx, lam)[0], theta_c=linear_fit(dx, tc)[0], n=len(pts))
    noise = []
    T, c = args.noise_thickness, args.noise_refinement
    for tag, label in [("", "a = 0.07, seed 1"), ("_a0.035", "a = 0.035"), ("_a0.14", "a = 0.14"),
                       ("_seed2", "seed 2"), ("_seed3", "seed 3")]:
        p = os.path.join(args.out, run_name(T, c, tag))
        if os.path.exists(p):
            noise.append((label, measure(p)))

    lines = [BEGIN, "",
             f"Generated by `tools/study/wavelength_study.py report` on {time.strftime('%Y-%m-%d')} "
             f"from the runs in `{os.path.relpath(args.out, ROOT)}` "
             f"(each stopped {args.past_onset} steps past theta_c).", "",
             "### Every run", "",
             "| T (cm) | dx = T/c | cells | theta_c | <lambda_F> at first step past theta_c (cm) | "
             "<lambda_F> / T | sulcal / gyral thickness at the last step (theta) | crossing segment pairs | run time (s) | status |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for m in rows:
        lines.append(
            f"| {m['T']:.2f} | T/{m['c']:g} | {m['cells']} | {m['theta_c']:.4f} | {m['lam']:.4f} "
            f"(theta {m['theta_first']:.2f}) | {m['lam'] / m['T']:.3f} | {m['sulcal']:.4f} / {m['gyral']:.4f} "
            f"({m['theta_last']:.2f}) | {m['crossings']} | {m['seconds']:.0f} | {m['status']} |")
    fit_text = []
    if len(extrap) >= 2:
        Ts = np.array(sorted(extrap))
        lam = np.array([extrap[t]["lam"] for t in Ts])
        c_fit = float(np.sum(Ts * lam) / np.sum(Ts * Ts))  # through the origin
        r2 = 1.0 - np.sum((lam - c_fit * Ts) ** 2) / np.sum((lam - lam.mean()) ** 2)
        a_free, b_free = linear_fit(Ts, lam)
        lines += ["", "### Extrapolated to dx -> 0 (linear in dx)", "",
                  "| T (cm) | runs | <lambda_F> (cm) | <lambda_F> / T | theta_c |", "|---|---|---|---|---|"]
        for t in Ts:
            e = extrap[t]
            lines.append(f"| {t:.2f} | {e['n']} | {e['lam']:.4f} | {e['lam'] / t:.3f} | {e['theta_c']:.4f} |")
        fit_text = [
            "", f"Fit through the origin: **<lambda_F> = {c_fit:.3f} T**, R^2 = {r2:.4f} "
            f"(film-on-substrate estimate: {FILM_SUBSTRATE_SLOPE:.2f} T; ratio {c_fit / FILM_SUBSTRATE_SLOPE:.3f}). "
            f"Free line: <lambda_F> = {b_free:.3f} T + {a_free:+.4f} cm."]
        lines += fit_text
        plot(args, rows, extrap, c_fit)
        lines += ["", "![wavelength against thickness](img/wavelength.png)"]
    if noise:
        ref = noise[0][1]["lam"]
        lines += ["", f"### Noise sensitivity (T = {T}, dx = T/{c:g})", "",
                  "| perturbation | theta_c | <lambda_F> (cm) | change |", "|---|---|---|---|"]
        for label, m in noise:
            lines.append(f"| {label} | {m['theta_c']:.4f} | {m['lam']:.4f} | {100 * (m['lam'] / ref - 1):+.1f}% |")
    lines += ["", END]
    text = open(args.report).read() if os.path.exists(args.report) else f"# Wavelength study\n\n{BEGIN}\n{END}\n"
    if BEGIN not in text:
        text += f"\n{BEGIN}\n{END}\n"
    text = re.sub(re.escape(BEGIN) + ".*?" + re.escape(END), lambda _: "\n".join(lines), text, flags=re.S)
    open(args.report, "w").write(text)
    print("\n".join(lines))


def plot(args, rows, extrap, c_fit):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    Ts = np.array(sorted(extrap))
    for m in rows:
        ax[0].plot(m["dx"] / m["T"], m["lam"] / m["T"], "o", color=plt.cm.viridis(m["T"] / 0.55))
    for t in Ts:
        ms = [m for m in rows if m["T"] == t and np.isfinite(m["lam"])]
        x = np.array([0.0] + [m["dx"] / t for m in ms])
        a, b = linear_fit([m["dx"] for m in ms], [m["lam"] for m in ms])
        ax[0].plot(x, (a + b * x * t) / t, "-", color=plt.cm.viridis(t / 0.55), label=f"T = {t:.2f}")
    ax[0].axhline(FILM_SUBSTRATE_SLOPE, ls="--", color="k", lw=0.8, label="5.96 (film on substrate)")
    ax[0].set_xlabel("dx / T")
    ax[0].set_ylabel("<lambda_F> / T at the first step past theta_c")
    ax[0].set_xlim(left=0)
    ax[0].legend(fontsize=7)
    lam = np.array([extrap[t]["lam"] for t in Ts])
    ax[1].plot(Ts, lam, "o", label="extrapolated to dx -> 0")
    tt = np.linspace(0, 0.55, 10)
    ax[1].plot(tt, c_fit * tt, "-", label=f"fit {c_fit:.2f} T")
    ax[1].plot(tt, FILM_SUBSTRATE_SLOPE * tt, "--", color="k", lw=0.8, label="5.96 T")
    ax[1].set_xlabel("T (cm)")
    ax[1].set_ylabel("<lambda_F> (cm)")
    ax[1].legend(fontsize=8)
    fig.tight_layout()
    img = os.path.join(os.path.dirname(args.report), "img", "wavelength.png")
    os.makedirs(os.path.dirname(img), exist_ok=True)
    fig.savefig(img, dpi=110)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("what", choices=["run", "report", "all"])
    p.add_argument("--gyrify", default=os.path.join(ROOT, "build", "gyrify"))
    p.add_argument("--out", default=os.path.join(ROOT, "build", "studies", "wavelength"))
    p.add_argument("--report", default=os.path.join(ROOT, "docs", "wavelength.md"))
    p.add_argument("--ranks", type=int, default=1)
    p.add_argument("--thicknesses", type=float, nargs="+", default=[0.5, 0.4, 0.3, 0.25, 0.2, 0.1])
    p.add_argument("--refinements", type=float, nargs="+", default=[1.5, 2.0, 3.0],
                   help="c in dx = T / c")
    p.add_argument("--past-onset", type=int, default=3, help="steps run past theta_c")
    p.add_argument("--noise-thickness", type=float, default=0.25)
    p.add_argument("--noise-refinement", type=float, default=2.0)
    args = p.parse_args()
    args.out = os.path.abspath(args.out)
    if args.what in ("run", "all"):
        do_runs(args)
    if args.what in ("report", "all"):
        report(args)


if __name__ == "__main__":
    sys.exit(main())
