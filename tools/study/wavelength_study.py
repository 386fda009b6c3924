#!/usr/bin/python3
"""Wavelength study of the homogeneous cortex (docs/physics.md, The runs of the study; docs/wavelength.md).

In a homogeneous slab whose box (L_b = H = box x T), cells (dx = T / c) and perturbation
(nodal force ~ area x E_GM / T0) all scale with T, the whole problem is the same in the
coordinates x / T: displacements scale with T, curvatures with 1 / T, and the fold wavelength is
exactly proportional to T. The study uses that:
  * full runs (theta 1 to 2.5, self-contact) at T = 0.1 and 0.2, each at dx = T/1.5 and T/2:
    the two T must agree in x / T (a check of the scaling and of the implementation);
  * <lambda_F> / T at theta = 2.5 and at the first step past theta_c, extrapolated linearly in
    dx to dx -> 0; <lambda_F> = c T for every T with that c;
  * theta_c for every T in 0.1 ... 0.5 from the T = 0.1 runs' <C^2>(theta) scaled by (0.1/T)^2
    (the threshold is an absolute curvature, the only thing that breaks the scaling), checked
    against the T = 0.2 runs, and extrapolated in dx;
  * a box check: T = 0.5 in the study's L_b = H = 100 cm (200 T) at dx = T/1.5;
  * the noise (amplitude halved and doubled, two more seeds) at T = 0.1, dx = T/1.5;
  * theta_c and theta_bifurcation against dx at T = 0.25 (each run stopped two steps past
    theta_c).
Results go to OUT/ (one HDF5 file per run, reused when present: the study resumes) and the
report (tables, figure) between the markers of docs/wavelength.md.

  tools/study/wavelength_study.py run [--parallel 2]   # the runs that are missing
  tools/study/wavelength_study.py report               # tables and figure from the runs present
  tools/study/wavelength_study.py all                  # both
"""
import argparse
import math
import os
import re
import subprocess
import sys
import time

if not __package__:  # run as a file: import tools/ as the package it is (tools/README.md)
    _folder = os.path.dirname(os.path.dirname(os.path.realpath(__file__)))
    sys.path.insert(0, os.path.dirname(_folder))
    __package__ = os.path.basename(_folder) + ".study"
from .. import gyrify_result as gr  # noqa: E402
from .._require import add_gyrify_option, checkout, pyplot, require  # noqa: E402

h5py, np = require("h5py", "numpy")

ROOT = checkout()
SCENE = os.path.join(ROOT, "configs", "paper", "homogeneous.yaml")
BEGIN, END = "<!-- study:begin -->", "<!-- study:end -->"
FILM_SUBSTRATE_SLOPE = math.pi * (2 * 3.0 / ((1 - 0.35 ** 2) * 1.0)) ** (1.0 / 3.0)  # 5.96


def run_name(T, c, tag=""):
    return f"T{T:.2f}_c{c:g}{tag}.h5"


def runs(args):
    """(file name, --set overrides) of the full runs of the study."""
    out = []
    common = ["output.fields_every=10",
              "observables.compute=[contour_length, curvature, thickness, spectrum, self_intersections]"]
    for T in args.thicknesses:
        for c in args.refinements:
            out.append((run_name(T, c), common + geometry_of(args, T, c)))
    T, c = args.noise_thickness, args.noise_refinement
    base = common + geometry_of(args, T, c)
    for a in (0.035, 0.14):
        out.append((run_name(T, c, f"_a{a:g}"), base + [f"effects.noise.amplitude={a}"]))
    for seed in (2, 3):
        out.append((run_name(T, c, f"_seed{seed}"), base + [f"effects.noise.seed={seed}"]))
    out.append((run_name(0.5, 1.5, "_L100"), common + [
        "geometry.thickness.base=0.5", "geometry.width=100", "geometry.height=100", "mesh.cells_x=300"]))
    return out


def bifurcation_runs(args):
    """theta_c and theta_bifurcation against the mesh size at T = noise_thickness: each run
    stops two steps past theta_c."""
    T = args.bifurcation_thickness
    sets = ["output.fields_every=0", "growth.stop_after_onset=2", "observables.compute=[curvature, bifurcation]"]
    return [(run_name(T, c, "_bif"), sets + geometry_of(args, T, c)) for c in args.bifurcation_refinements]


def geometry_of(args, T, c):
    width = args.box * T if args.box > 0 else 100.0
    return [f"geometry.thickness.base={T}", f"geometry.width={width:g}", f"geometry.height={width:g}",
            f"mesh.cells_x={int(round(c * width / T))}"]


def do_runs(args):
    os.makedirs(args.out, exist_ok=True)
    # A run whose file (or .partial file: another process may be writing it) exists is skipped.
    pending = [(n, s) for n, s in runs(args) + ([] if args.skip_bifurcation else bifurcation_runs(args))
               if not os.path.exists(os.path.join(args.out, n)) and not os.path.exists(os.path.join(args.out, n + ".partial"))]
    if args.only_bifurcation:
        pending = [(n, s) for n, s in pending if n.endswith("_bif.h5")]
    print(f"{len(pending)} runs to start in {args.out}, {args.parallel} at a time", flush=True)
    running = []
    while pending or running:
        while pending and len(running) < args.parallel:
            name, sets = pending.pop(0)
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
        peak = np.nan
        if final and "fields/spectrum" in f and abs(f["fields/theta"][-1] - 2.5) < 1e-9:
            sp = f["fields/spectrum"][-1]
            peak = width / (1 + int(np.argmax(sp)))
        return dict(
            status=f["status"][()].decode(), theta_c=float(f.attrs["theta_c"]),
            lam=float(s["mean_wavelength"][i]) if i is not None else np.nan,
            lam_end=float(s["mean_wavelength"][last]) if final else np.nan,
            theta_first=float(s["theta"][i]) if i is not None else np.nan,
            theta_last=float(s["theta"][last]),
            sulcal=float(s["sulcal_thickness"][last]), gyral=float(s["gyral_thickness"][last]),
            crossings=int(np.max(s["self_intersections"][()])),
            cells=cells, dx=width / nx, width=width, peak=peak, seconds=float(f["timings/total"][()]),
            ranks=f.attrs["ranks"].decode() if isinstance(f.attrs["ranks"], bytes) else str(f.attrs["ranks"]))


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


def scaled_theta_c(path, T):
    """theta_c of thickness T from a run at thickness T_run: <C^2> scales as (T_run / T)^2; the
    run's own threshold and theta_c's rule (gyrify_result.first_crossing)."""
    with gr.Result(path) as r:
        T_run = float(re.search(r"base: ([0-9.eE+-]+)", r.scene).group(1))
        c2 = r.steps(gr.step.mean_sq_curvature) * (T_run / T) ** 2
        return gr.first_crossing(r.steps(gr.step.theta), c2, float(r.attr(gr.attribute.curvature_threshold)))


def report(args):
    rows = []
    for T in args.thicknesses:
        for c in args.refinements:
            p = os.path.join(args.out, run_name(T, c))
            if os.path.exists(p):
                m = measure(p)
                m.update(T=T, c=c, path=p, label="")
                rows.append(m)
    box_path = os.path.join(args.out, run_name(0.5, 1.5, "_L100"))
    box = None
    if os.path.exists(box_path):
        box = measure(box_path)
        box.update(T=0.5, c=1.5, path=box_path, label=" (L_b = 100 cm)")
    noise = []
    Tn, cn = args.noise_thickness, args.noise_refinement
    for tag, label in [("", "a = 0.07, seed 1"), ("_a0.035", "a = 0.035"), ("_a0.14", "a = 0.14"),
                       ("_seed2", "seed 2"), ("_seed3", "seed 3")]:
        p = os.path.join(args.out, run_name(Tn, cn, tag))
        if os.path.exists(p):
            noise.append((label, measure(p)))

    lines = [BEGIN, "",
             f"Generated by `tools/study/wavelength_study.py report` on {time.strftime('%Y-%m-%d')} "
             f"from the runs in its `--out` directory (one rank per run; times on a "
             f"2-core machine running two or more runs at once).", "",
             "### Full runs (theta 1 to 2.5, self-contact on)", "",
             "| T (cm) | box | dx | cells | theta_c | <lambda_F> / T at the first step past theta_c | "
             "<lambda_F> / T at theta 2.5 | peak of the spectrum at 2.5, lambda / T | sulcal / gyral thickness at 2.5 (cm) | "
             "max crossing segment pairs | run time (s) | status |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for m in rows + ([box] if box else []):
        lines.append(
            f"| {m['T']:.2f} | {m['width'] / m['T']:.0f} T | T/{m['c']:g} | {m['cells']} | {m['theta_c']:.4f} | "
            f"{m['lam'] / m['T']:.3f} (theta {m['theta_first']:.2f}) | {m['lam_end'] / m['T']:.3f} | "
            f"{m['peak'] / m['T']:.3f} | {m['sulcal']:.4f} / {m['gyral']:.4f} | {m['crossings']} | "
            f"{m['seconds']:.0f} | {m['status']} |")

    # Extrapolation in dx / T of the dimensionless results, per T run.
    extrap = {}
    for T in args.thicknesses:
        ms = [dict(m, dx=m["dx"] / T, lam=m["lam"] / T, lam_end=m["lam_end"] / T) for m in rows if m["T"] == T]
        if len(ms) >= 2:
            extrap[T] = {k: extrapolate(ms, k)[0] for k in ("lam", "lam_end", "theta_c")}
    if extrap:
        lines += ["", "### Extrapolated linearly in dx to dx -> 0", "",
                  "| T run (cm) | <lambda_F> / T past theta_c | <lambda_F> / T at 2.5 | theta_c |", "|---|---|---|---|"]
        for t in sorted(extrap):
            e = extrap[t]
            lines.append(f"| {t:.2f} | {e['lam']:.3f} | {e['lam_end']:.3f} | {e['theta_c']:.4f} |")
    ref_T = min(extrap) if extrap else None
    if ref_T is not None:
        c_end, c_first = extrap[ref_T]["lam_end"], extrap[ref_T]["lam"]
        # theta_c of every T from the reference runs (scaling), per dx, then extrapolated.
        ref_runs = [m for m in rows if m["T"] == ref_T]
        lines += ["", f"### Every thickness, from the scaling of the T = {ref_T} runs", "",
                  "<lambda_F> = c T with c the extrapolated <lambda_F> / T above (exact in the scaled "
                  "problem: R^2 = 1 by construction); theta_c from <C^2>(theta) scaled by "
                  f"({ref_T}/T)^2 at each dx, extrapolated in dx. Where a T was also run, its own theta_c "
                  "is given for comparison.", "",
                  "| T (cm) | <lambda_F> at 2.5 (cm), dx -> 0 | <lambda_F> past theta_c (cm), dx -> 0 | "
                  "theta_c (scaled) at " + ", ".join(f"dx = T/{m['c']:g}" for m in ref_runs) + " | dx -> 0 | "
                  "theta_c of the runs at that T |", "|---|---|---|---|---|---|"]
        for t in (0.1, 0.2, 0.25, 0.3, 0.4, 0.5):
            pts = [(m["dx"] / ref_T, scaled_theta_c(m["path"], t)) for m in ref_runs]
            ok = [(x, y) for x, y in pts if np.isfinite(y)]
            tc = linear_fit(*map(np.array, zip(*ok)))[0] if len(ok) >= 2 else np.nan
            own = [f"{m['theta_c']:.4f}" for m in rows if abs(m["T"] - t) < 1e-9]
            per_dx = ", ".join(f"{y:.4f}" for _, y in pts)
            lines.append(f"| {t:.2f} | {c_end * t:.4f} | {c_first * t:.4f} | {per_dx} | {tc:.4f} | "
                         f"{', '.join(own) or '-'} |")
        lines += ["", f"Slope at theta = 2.5: **c = {c_end:.3f}** (film-on-substrate estimate "
                  f"{FILM_SUBSTRATE_SLOPE:.2f}: ratio {c_end / FILM_SUBSTRATE_SLOPE:.3f}); at the first step past "
                  f"theta_c: c = {c_first:.3f}."]
        if box:
            lines += ["", f"Box check: T = 0.5 in L_b = H = 100 cm (200 T) at dx = T/1.5: <lambda_F> / T = "
                      f"{box['lam_end'] / 0.5:.3f} at theta 2.5 (spectrum peak {box['peak'] / 0.5:.3f}), against "
                      f"{[m for m in ref_runs if m['c'] == 1.5][0]['lam_end'] / ref_T:.3f} in the 100 T box at the same "
                      f"dx / T; theta_c: {box['theta_c']:.4f}."]
        plot(args, rows, box, c_end)
        lines += ["", "![wavelength against thickness](img/wavelength.png)"]
    if noise:
        ref, ref_end = noise[0][1]["lam"], noise[0][1]["lam_end"]
        lines += ["", f"### Noise sensitivity (T = {Tn}, dx = T/{cn:g}, 100 T box)", "",
                  "| perturbation | theta_c | <lambda_F> / T past theta_c | change | <lambda_F> / T at 2.5 | change | peak lambda / T |",
                  "|---|---|---|---|---|---|---|"]
        for label, m in noise:
            lines.append(f"| {label} | {m['theta_c']:.4f} | {m['lam'] / Tn:.3f} | {100 * (m['lam'] / ref - 1):+.1f}% | "
                         f"{m['lam_end'] / Tn:.3f} | {100 * (m['lam_end'] / ref_end - 1):+.1f}% | {m['peak'] / Tn:.3f} |")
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
                                run=float(t["total"][()]) - float(t["bifurcation"][()]),
                                search=float(t["bifurcation"][()])))
    if bif:
        Tb = args.bifurcation_thickness
        lines += ["", f"### theta_c and theta_bifurcation against the mesh size (T = {Tb}, 100 T box)", "",
                  "| dx | cells | theta_c | theta_bifurcation | run to theta_c + 2 steps (s) | bifurcation search (s) |",
                  "|---|---|---|---|---|---|"]
        for b in bif:
            lines.append(f"| T/{Tb / b['dx']:.3g} | {b['cells']} | {b['theta_c']:.4f} | {b['theta_b']:.4f} | "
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


def plot(args, rows, box, c_end):
    plt = pyplot()
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    for T, colour in zip(sorted({m["T"] for m in rows}), ("C0", "C1", "C2")):
        ms = [m for m in rows if m["T"] == T]
        for key, marker, ls in (("lam", "o", "--"), ("lam_end", "s", "-")):
            x = np.array([m["dx"] / T for m in ms])
            y = np.array([m[key] / T for m in ms])
            ax[0].plot(x, y, marker, color=colour, mfc="none" if T != min(m["T"] for m in rows) else colour,
                       label=f"T = {T:.2f}, {'past theta_c' if key == 'lam' else 'theta 2.5'}")
            if len(ms) >= 2:
                a, b = linear_fit(x, y)
                xx = np.array([0.0, x.max()])
                ax[0].plot(xx, a + b * xx, ls, color=colour, lw=0.8)
    ax[0].axhline(FILM_SUBSTRATE_SLOPE, ls=":", color="k", lw=0.8, label="5.96 (film on substrate)")
    ax[0].set_xlabel("dx / T")
    ax[0].set_ylabel("<lambda_F> / T")
    ax[0].set_xlim(left=0)
    ax[0].legend(fontsize=7)
    tt = np.linspace(0, 0.55, 10)
    ref_T = max(sorted({m["T"] for m in rows if sum(r["T"] == m["T"] for r in rows) >= 2}) or [rows[0]["T"]])
    for m, ls in zip(sorted([m for m in rows if m["T"] == ref_T], key=lambda m: m["c"]), ("-", "-.")):
        ax[1].plot(tt, m["lam_end"] / ref_T * tt, ls, color="C0", lw=1.0,
                   label=f"{m['lam_end'] / ref_T:.2f} T (100 T box, dx = T/{m['c']:g})")
    ax[1].plot(tt, c_end * tt, "--", color="0.6", lw=0.8, label=f"{c_end:.2f} T (linear in dx to 0; see text)")
    ax[1].plot(tt, FILM_SUBSTRATE_SLOPE * tt, ":", color="k", lw=0.8, label="5.96 T")
    for m in rows:
        if m["c"] == min(r["c"] for r in rows):
            ax[1].plot(m["T"], m["lam_end"], "s", color="C0")
    if box:
        ax[1].plot(0.5, box["lam_end"], "D", color="C3", label="T = 0.5 in L_b = 100 cm, dx = T/1.5")
    ax[1].set_xlabel("T (cm)")
    ax[1].set_ylabel("<lambda_F> at theta = 2.5 (cm)")
    ax[1].legend(fontsize=8)
    fig.tight_layout()
    img = os.path.join(os.path.dirname(args.report), "img", "wavelength.png")
    os.makedirs(os.path.dirname(img), exist_ok=True)
    fig.savefig(img, dpi=110)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("what", choices=["run", "report", "all"])
    add_gyrify_option(p)
    p.add_argument("--out", default=os.path.join(ROOT, "build", "studies", "wavelength"))
    p.add_argument("--report", default=os.path.join(ROOT, "docs", "wavelength.md"))
    p.add_argument("--ranks", type=int, default=1)
    p.add_argument("--thicknesses", type=float, nargs="+", default=[0.1, 0.2], help="full runs")
    p.add_argument("--refinements", type=float, nargs="+", default=[1.5, 2.0],
                   help="c in dx = T / c")
    p.add_argument("--box", type=float, default=100.0, help="L_b = H = box x T (0: 100 cm)")
    p.add_argument("--parallel", type=int, default=1, help="runs at a time")
    p.add_argument("--noise-thickness", type=float, default=0.1)
    p.add_argument("--bifurcation-thickness", type=float, default=0.25)
    p.add_argument("--noise-refinement", type=float, default=1.5)
    p.add_argument("--bifurcation-refinements", type=float, nargs="+", default=[1.5, 2.0, 3.0, 4.0])
    p.add_argument("--only-bifurcation", action="store_true", help="run only the theta_bifurcation runs")
    p.add_argument("--skip-bifurcation", action="store_true", help="leave the theta_bifurcation runs out")
    args = p.parse_args()
    args.out = os.path.abspath(args.out)
    if args.what in ("run", "all"):
        do_runs(args)
    if args.what in ("report", "all"):
        report(args)


if __name__ == "__main__":
    sys.exit(main())
