#!/usr/bin/python3
"""Wavelength study of the homogeneous cortex (SPEC.md section 6; docs/wavelength.md).

Runs configs/paper/homogeneous.yaml (A = 0) for several thicknesses T at several cell widths
dx = T / c, from theta = 1 to 2.5 with self-contact, then:
  * the mean wavelength <lambda_F> at the first step past theta_c and at theta = 2.5, per run;
  * their linear extrapolation in dx to dx -> 0, per T;
  * the fit <lambda> = c_fit T of the extrapolated points, with R^2;
  * theta_c and sulcal / gyral thickness per run;
  * the sensitivity to the noise (amplitude halved and doubled, two more seeds) at one T.
The box is L_b = H = box T (default 100 T, about 17 film-on-substrate wavelengths) rather than
the study's 100 cm for every T: the runs then cost the same for every T at a given c, and the
thin cortices stay affordable on a small machine (docs/wavelength.md). --box 0 keeps 100 cm.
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
    common = ["output.fields_every=10",
              "observables.compute=[contour_length, curvature, thickness, spectrum, self_intersections]"]

    def geometry(T, c):
        return geometry_of(args, T, c)

    for T in args.thicknesses:
        for c in args.refinements:
            out.append((run_name(T, c), common + geometry(T, c)))
    T, c = args.noise_thickness, args.noise_refinement
    base = common + geometry(T, c)
    for a in (0.035, 0.14):
        out.append((run_name(T, c, f"_a{a:g}"), base + [f"effects.noise.amplitude={a}"]))
    for seed in (2, 3):
        out.append((run_name(T, c, f"_seed{seed}"), base + [f"effects.noise.seed={seed}"]))
    return out


def bifurcation_runs(args):
    """theta_c and theta_bifurcation against the mesh size at T = noise_thickness: each run
    stops two steps past theta_c."""
    T = args.noise_thickness
    sets = ["output.fields_every=0", "growth.stop_after_onset=2", "observables.compute=[curvature, bifurcation]"]
    return [(run_name(T, c, "_bif"), sets + geometry_of(args, T, c)) for c in args.bifurcation_refinements]


def geometry_of(args, T, c):
    width = args.box * T if args.box > 0 else 100.0
    return [f"geometry.thickness.base={T}", f"geometry.width={width:g}", f"geometry.height={width:g}",
            f"mesh.cells_x={int(round(c * width / T))}"]


def do_runs(args):
    os.makedirs(args.out, exist_ok=True)
    todo = [(n, s) for n, s in runs(args) + bifurcation_runs(args)
            if not os.path.exists(os.path.join(args.out, n))]
    if args.only_bifurcation:
        todo = [(n, s) for n, s in todo if n.endswith("_bif.h5")]
    print(f"{len(todo)} runs to do in {args.out}, {args.parallel} at a time", flush=True)
    running = []
    while todo or running:
        while todo and len(running) < args.parallel:
            name, sets = todo.pop(0)
            cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(args.ranks),
                   args.gyrify, "run", SCENE, "--quiet", "-o", os.path.join(args.out, name)]
            for s in sets:
                cmd += ["--set", s]
            running.append((name, time.time(), subprocess.Popen(cmd)))
        time.sleep(2)
        for job in list(running):
            name, t0, proc = job
            if proc.poll() is not None:
                print(f"{name}: exit {proc.returncode}, {time.time() - t0:.0f} s", flush=True)
                running.remove(job)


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
        width = float(np.max(f["mesh/nodes"][:, 0])) * nx / (nx - 1)
        final = abs(s["theta"][last] - 2.5) < 1e-9
        return dict(
            status=f["status"][()].decode(), theta_c=float(f.attrs["theta_c"]),
            lam=float(s["mean_wavelength"][i]) if i is not None else np.nan,
            lam_end=float(s["mean_wavelength"][last]) if final else np.nan,
            theta_first=float(s["theta"][i]) if i is not None else np.nan,
            theta_last=float(s["theta"][last]),
            sulcal=float(s["sulcal_thickness"][last]), gyral=float(s["gyral_thickness"][last]),
            crossings=int(np.max(s["self_intersections"][()])),
            cells=cells, dx=width / nx, width=width, seconds=float(f["timings/total"][()]),
            ranks=f.attrs["ranks"].decode() if isinstance(f.attrs["ranks"], bytes) else str(f.attrs["ranks"]))


def plot_text(value):
    return value.decode() if isinstance(value, bytes) else str(value)


def linear_fit(x, y):
    """y = a + b x by least squares: (a, b)."""
    b, a = np.polyfit(x, y, 1)
    return a, b


def extrapolate(ms, key):
    """Intercept at dx = 0 of the line through (dx, m[key]) of the runs ms (NaN if < 2 points)."""
    pts = [(m["dx"], m[key]) for m in ms if np.isfinite(m[key])]
    if len(pts) < 2:
        return np.nan, len(pts)
    dx, y = map(np.array, zip(*pts))
    return linear_fit(dx, y)[0], len(pts)


def slope_fit(Ts, lam):
    """lambda = c T through the origin: (c, R^2, free-line slope, free-line intercept)."""
    c_fit = float(np.sum(Ts * lam) / np.sum(Ts * Ts))
    r2 = 1.0 - np.sum((lam - c_fit * Ts) ** 2) / np.sum((lam - lam.mean()) ** 2)
    a_free, b_free = linear_fit(Ts, lam)
    return c_fit, r2, b_free, a_free


def report(args):
    rows, extrap = [], {}
    for T in args.thicknesses:
        ms = []
        for c in args.refinements:
            p = os.path.join(args.out, run_name(T, c))
            if os.path.exists(p):
                m = measure(p)
                m.update(T=T, c=c)
                ms.append(m)
        rows += ms
        e = {k: extrapolate(ms, k) for k in ("lam", "lam_end", "theta_c")}
        extrap[T] = e
    noise = []
    T, c = args.noise_thickness, args.noise_refinement
    for tag, label in [("", "a = 0.07, seed 1"), ("_a0.035", "a = 0.035"), ("_a0.14", "a = 0.14"),
                       ("_seed2", "seed 2"), ("_seed3", "seed 3")]:
        p = os.path.join(args.out, run_name(T, c, tag))
        if os.path.exists(p):
            noise.append((label, measure(p)))

    box = f"L_b = H = {args.box:g} T" if args.box > 0 else "L_b = H = 100 cm"
    lines = [BEGIN, "",
             f"Generated by `tools/study/wavelength_study.py report` on {time.strftime('%Y-%m-%d')} "
             f"from the runs in `{os.path.relpath(args.out, ROOT)}` ({box}, theta 1 to 2.5, "
             f"self-contact on, {rows[0]['ranks'] if rows else '?'} rank(s) per run).", "",
             "### Every run", "",
             "| T (cm) | dx | cells | theta_c | <lambda_F> / T at the first step past theta_c | "
             "<lambda_F> / T at theta 2.5 | sulcal / gyral thickness at the last step | "
             "max crossing segment pairs | run time (s) | status |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for m in rows:
        lines.append(
            f"| {m['T']:.2f} | T/{m['c']:g} | {m['cells']} | {m['theta_c']:.4f} | {m['lam'] / m['T']:.3f} "
            f"(theta {m['theta_first']:.2f}) | {m['lam_end'] / m['T']:.3f} | {m['sulcal']:.4f} / {m['gyral']:.4f} "
            f"(theta {m['theta_last']:.2f}) | {m['crossings']} | {m['seconds']:.0f} | {m['status']} |")
    lines += ["", "### Extrapolated linearly in dx to dx -> 0", "",
              "| T (cm) | runs | theta_c | <lambda_F> past theta_c (cm) | / T | <lambda_F> at theta 2.5 (cm) | / T |",
              "|---|---|---|---|---|---|---|"]
    for t in sorted(extrap):
        e = extrap[t]
        lines.append(f"| {t:.2f} | {e['lam'][1]} | {e['theta_c'][0]:.4f} | {e['lam'][0]:.4f} | "
                     f"{e['lam'][0] / t:.3f} | {e['lam_end'][0]:.4f} | {e['lam_end'][0] / t:.3f} |")
    fits = {}
    for key, label in (("lam", "first step past theta_c"), ("lam_end", "theta = 2.5")):
        Ts = np.array([t for t in sorted(extrap) if np.isfinite(extrap[t][key][0])])
        if len(Ts) >= 2:
            lam = np.array([extrap[t][key][0] for t in Ts])
            c_fit, r2, b_free, a_free = slope_fit(Ts, lam)
            fits[key] = c_fit
            lines += ["", f"At the {label}: **<lambda_F> = {c_fit:.3f} T**, R^2 = {r2:.4f} "
                      f"(film-on-substrate estimate {FILM_SUBSTRATE_SLOPE:.2f} T: ratio "
                      f"{c_fit / FILM_SUBSTRATE_SLOPE:.3f}); free line {b_free:.3f} T {a_free:+.4f} cm "
                      f"({len(Ts)} thicknesses)."]
    if fits:
        plot(args, rows, extrap, fits)
        lines += ["", "![wavelength against thickness](img/wavelength.png)"]
    if noise:
        ref, ref_end = noise[0][1]["lam"], noise[0][1]["lam_end"]
        lines += ["", f"### Noise sensitivity (T = {T}, dx = T/{c:g})", "",
                  "| perturbation | theta_c | <lambda_F> past theta_c (cm) | change | <lambda_F> at 2.5 (cm) | change |",
                  "|---|---|---|---|---|---|"]
        for label, m in noise:
            lines.append(f"| {label} | {m['theta_c']:.4f} | {m['lam']:.4f} | {100 * (m['lam'] / ref - 1):+.1f}% | "
                         f"{m['lam_end']:.4f} | {100 * (m['lam_end'] / ref_end - 1):+.1f}% |")
    bif = []
    for name, sets in bifurcation_runs(args):
        p = os.path.join(args.out, name)
        if os.path.exists(p):
            with h5py.File(p, "r") as f:
                nx = len(np.unique(np.round(f["mesh/nodes"][:, 0], 9)))
                width = float(np.max(f["mesh/nodes"][:, 0])) * nx / (nx - 1)
                t = f["timings"]
                bif.append(dict(dx=width / nx, cells=f["mesh/cells"].shape[0], theta_c=float(f.attrs["theta_c"]),
                                theta_b=float(f.attrs["theta_bifurcation"]),
                                reason=plot_text(f.attrs["theta_bifurcation_reason"]),
                                run=float(t["total"][()]) - float(t["bifurcation"][()]),
                                search=float(t["bifurcation"][()])))
    if bif:
        T = args.noise_thickness
        lines += ["", f"### theta_c and theta_bifurcation against the mesh size (T = {T})", "",
                  "| dx | cells | theta_c | theta_bifurcation | run to theta_c + 2 steps (s) | bifurcation search (s) |",
                  "|---|---|---|---|---|---|"]
        for b in bif:
            lines.append(f"| T/{T / b['dx']:.3g} | {b['cells']} | {b['theta_c']:.4f} | {b['theta_b']:.4f} | "
                         f"{b['run']:.0f} | {b['search']:.0f} |")
        if len(bif) >= 2:
            dx = np.array([b["dx"] for b in bif])
            for key, label in (("theta_c", "theta_c"), ("theta_b", "theta_bifurcation")):
                y = np.array([b[key] for b in bif])
                ok = np.isfinite(y)
                if ok.sum() >= 2:
                    lines.append(f"\n{label} extrapolated linearly in dx to dx -> 0: {linear_fit(dx[ok], y[ok])[0]:.4f}")
    lines += ["", END]
    text = open(args.report).read() if os.path.exists(args.report) else f"# Wavelength study\n\n{BEGIN}\n{END}\n"
    if BEGIN not in text:
        text += f"\n{BEGIN}\n{END}\n"
    text = re.sub(re.escape(BEGIN) + ".*?" + re.escape(END), lambda _: "\n".join(lines), text, flags=re.S)
    open(args.report, "w").write(text)
    print("\n".join(lines))


def plot(args, rows, extrap, fits):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    colour = lambda t: plt.cm.viridis(t / 0.55)
    for key, marker, ls in (("lam", "o", "-"), ("lam_end", "s", ":")):
        for t in sorted(extrap):
            ms = [m for m in rows if m["T"] == t and np.isfinite(m[key])]
            if not ms:
                continue
            ax[0].plot([m["dx"] / t for m in ms], [m[key] / t for m in ms], marker, color=colour(t))
            a, n = extrapolate(ms, key)
            if n >= 2:
                x = np.array([0.0] + [m["dx"] / t for m in ms])
                b = linear_fit([m["dx"] for m in ms], [m[key] for m in ms])[1]
                ax[0].plot(x, (a + b * x * t) / t, ls, color=colour(t),
                           label=f"T = {t:.2f}" if key == "lam" else None)
    ax[0].axhline(FILM_SUBSTRATE_SLOPE, ls="--", color="k", lw=0.8, label="5.96 (film on substrate)")
    ax[0].set_xlabel("dx / T")
    ax[0].set_ylabel("<lambda_F> / T   (o past theta_c, s at theta 2.5)")
    ax[0].set_xlim(left=0)
    ax[0].legend(fontsize=7)
    tt = np.linspace(0, 0.55, 10)
    for key, marker, label in (("lam", "o", "past theta_c"), ("lam_end", "s", "theta = 2.5")):
        Ts = [t for t in sorted(extrap) if np.isfinite(extrap[t][key][0])]
        if key in fits:
            ax[1].plot(Ts, [extrap[t][key][0] for t in Ts], marker, label=f"{label}, dx -> 0")
            ax[1].plot(tt, fits[key] * tt, "-", lw=0.8, label=f"fit {fits[key]:.2f} T")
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
    p.add_argument("--thicknesses", type=float, nargs="+", default=[0.1, 0.2, 0.25, 0.3, 0.4, 0.5])
    p.add_argument("--refinements", type=float, nargs="+", default=[1.5, 2.0],
                   help="c in dx = T / c")
    p.add_argument("--box", type=float, default=100.0, help="L_b = H = box x T (0: 100 cm)")
    p.add_argument("--parallel", type=int, default=1, help="runs at a time")
    p.add_argument("--noise-thickness", type=float, default=0.25)
    p.add_argument("--noise-refinement", type=float, default=1.5)
    p.add_argument("--bifurcation-refinements", type=float, nargs="+", default=[1.5, 2.0, 3.0, 4.0])
    p.add_argument("--only-bifurcation", action="store_true", help="run only the theta_bifurcation runs")
    args = p.parse_args()
    args.out = os.path.abspath(args.out)
    if args.what in ("run", "all"):
        do_runs(args)
    if args.what in ("report", "all"):
        report(args)


if __name__ == "__main__":
    sys.exit(main())
