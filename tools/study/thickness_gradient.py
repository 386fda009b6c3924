#!/usr/bin/python3
"""Does the thickness gradient, or only the ratio of the thickest to the thinnest cortex, set the
onset? (docs/study.md, The study's conjecture)

  tools/study/thickness_gradient.py [-o DIR] [--T0 0.3] [--width 20] [--periods 2.5,5,10,20]
        [--ratio-fraction 0.6] [--gradient 0.0848] [--cells 2,3,4] [--seeds 1,2] [-j N]
        [--draw-only] [--gyrify PATH]
  tools/study/thickness_gradient.py --map [docs/data/phase_map.csv] [--docs docs/study.md]
        [--figures docs/img]

Two families of uneven cortices T(x) = T0 + A sin(2 pi x / L_t), from
configs/paper/inhomogeneous.yaml on a slab of width L_b holding a whole number of periods (on a
slab only one period wide, L_b = L_t, a short period holds one or two fold wavelengths, and the
fit of the folds to the slab moved theta_c by 0.065 between two seeds at L_t = 2.5 cm):
  fixed ratio     A = ratio-fraction x T0 for every period: T_max / T_min fixed, the largest
                  gradient 2 pi A / L_t falling as the period grows;
  fixed gradient  A = gradient x L_t / (2 pi): the largest gradient fixed, the ratio growing
                  with the period (the default gradient puts A = 0.9 T0 at L_t = 20 cm);
and the homogeneous cortex (A = 0) as the anchor. Each cortex is one sweep (DIR/<family>/L<L_t>.yaml:
columns that follow the thickness, the band-limited perturbation, three steps past theta_c), refined
by mesh.cells_across over --cells and run for every seed; `gyrify sweep reduce` extrapolates
theta_c to the refined mesh with its error (jobs/Extrapolation.hpp). A rerun skips points that
are done; --draw-only reads what is there.

The plate model's prediction for the same cortices (gyrify stability, docs/plate_stability.md):
a plate of rigidity kappa0 + kappa1 sin(2 pi x / L_t) with kappa1 / kappa0 = (3a + a^3) / (1 + 3a^2),
a = A / T0 (the extremes of kappa ~ T^3), on a half-space whose E_hat makes the homogeneous
plate's wavelength the film-on-substrate 5.96 T0 (E_hat L_t^3 / kappa0 = 2 (2 pi L_t / 5.96 T0)^3);
its onset relative to the homogeneous plate, gamma_c / gamma_c(0), stands beside the simulations'
(theta_c - 1) / (theta_c(A = 0) - 1) (the compression grows with theta - 1).

Writes DIR/thickness_gradient.md (per cortex: period, A / T0, ratio, gradient, theta_c per mesh,
extrapolated +- error, seed spread, the two relative onsets), DIR/thickness_gradient.png (theta_c
against the ratio and against the gradient; the relative onsets against each other) and the
fits of theta_c = c0 + c1 ln(ratio) + c2 gradient and of each variable alone, weighted by the
error bars, with chi^2 per degree of freedom: a model whose chi^2 is near 1 explains the onset
within the error bars.

--map decides the question again on the phase map's converged points (docs/phase_map.md) instead:
there L_t = L_b, so at a fixed A / T0 (one ratio) the gradient grows with T0, at a fixed A (one
gradient) the ratio changes with T0, and at a fixed T0 the period against the fold wavelength
L_t / lambda (lambda = 6.26 T0, the onset's) is one. If the ratio alone set the onset, the points
of one A / T0 would agree within their bars; if the gradient alone did, the points of one A; if
the period against the wavelength did, the points of one T0. For theta_bifurcation and theta_c it
groups the points the three ways and writes each grouping's chi^2 per degree of freedom about the
groups' weighted means (the bars are bounds, docs/phase_map.md, so a variable that explains the
onset gives chi^2 below 1), the largest deviation, and the homogeneous cortex's own spread over T0
(A = 0: the slab's effect on the onset). The three are tied (gradient = 2 pi (A / T0) / (6.26
L_t / lambda)), so two of them say what the third does; which pair is the law is a question of the
shape: at one ratio it writes the rise of theta_bifurcation over the homogeneous cortex as a share
of the thickest row's against L_t / lambda (a rise F(ratio) G(L_t / lambda) gives the same shares
at every ratio). Into the conjecture:begin / conjecture:end section of --docs, with the figure
study_conjecture_map.png in --figures.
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

h5py, np, yaml, _ = require("h5py", "numpy", "yaml", "matplotlib")
from ..accuracy import sweep_text  # noqa: E402
from .phase_map import replace_section  # noqa: E402
from .wavelength_study import FILM_SUBSTRATE_SLOPE  # noqa: E402

ROOT = checkout()
SCENE = os.path.join(ROOT, "configs", "paper", "inhomogeneous.yaml")
FIXED = {"mesh.order": 1,  # the order docs/study.md measured at
         "mesh.columns": "follow_thickness", "mesh.cells_x": 0,  # the scene's perturbation (docs/perturbation.md)
         "growth.stop_after_onset": 3, "output.fields_every": 0}


def numbers(text):
    return [float(v) for v in text.split(",") if v]


def cortices(args):
    """(family, L_t, A) of every cortex of the study."""
    out = [("homogeneous", args.width, 0.0)]
    out += [("fixed_ratio", L, args.ratio_fraction * args.T0) for L in args.periods]
    out += [("fixed_gradient", L, args.gradient * L / (2 * math.pi)) for L in args.periods]
    return out


def sweep_file(args, family, L, A):
    folder = os.path.join(args.output, family)
    os.makedirs(folder, exist_ok=True)
    path = os.path.join(folder, f"L{L:g}.yaml")
    sets = dict(FIXED, **{"geometry.width": args.width, "geometry.thickness.period": L, "geometry.thickness.base": args.T0,
                          "geometry.thickness.amplitude": round(A, 6)})
    axes = [("mesh.cells_across", [int(k) for k in args.cells]), ("effects.noise.seed", [int(s) for s in args.seeds])]
    with open(path, "w") as f:
        f.write(sweep_text(SCENE, sets, axes, os.path.splitext(path)[0]))
    return path


def gyrify(args, *words):
    cmd = [args.gyrify, *words]
    print("$", " ".join(cmd), flush=True)
    code = subprocess.run(cmd).returncode
    if code not in (0, gr.exit_code.failed):  # failed points count as NaN (gyrify sweep status)
        sys.exit(f"tools/study/thickness_gradient.py: {' '.join(cmd)} exited with {code}")


def measure(args, family, L, A):
    """One cortex's row: its parameters, theta_c per mesh, extrapolated value, error, seed spread."""
    pm = gr.PhaseMap(os.path.join(args.output, family, f"L{L:g}", "phase_map.h5"))
    T0 = args.T0
    return {"family": family, "L_t": L, "A_over_T0": A / T0, "ratio": (T0 + A) / (T0 - A),
            "gradient": 2 * math.pi * A / L, "by_k": [float(v) for v in pm.by_resolution["theta_c"][:, 0, 0]],
            "theta_c": float(pm.extrapolated["theta_c"][0, 0]), "error": float(pm.error["theta_c"][0, 0]),
            "method": int(pm.method["theta_c"][0, 0]), "spread": float(pm.std["theta_c"][0, 0])}


def plate_onset(args, L, A):
    """gamma_c / gamma_c(homogeneous) of the plate standing in for the cortex (module text)."""
    a = A / args.T0
    E_hat = 2.0 * (2.0 * math.pi * L / (FILM_SUBSTRATE_SLOPE * args.T0)) ** 3
    modes = max(64, int(16 * L / (FILM_SUBSTRATE_SLOPE * args.T0)))

    def gamma_c(ratio):
        out = os.path.join(args.output, "plate.h5")
        subprocess.run([args.gyrify, "stability", "--kappa-ratio", f"{ratio:.12g}", "--E-hat", f"{E_hat:.12g}",
                        "--modes", str(modes), "--threshold", "-o", out], check=True, capture_output=True)
        with h5py.File(out, "r") as f:
            return float(f.attrs[gr.plate.gamma_c])

    return gamma_c((3 * a + a ** 3) / (1 + 3 * a ** 2)) / gamma_c(0.0)


def bar(r, value):
    """The error bar of a row's value: the seeds' spread, and for the extrapolated value its error."""
    spread = r["spread"] if math.isfinite(r["spread"]) else 0.0
    return math.hypot(r["error"], spread) if value == "theta_c" else max(spread, 1e-4)


def fit(rows, columns, value):
    """Weighted least squares of `value` on [1, columns...]: (coefficients, their errors, chi^2/dof)."""
    X = np.array([[1.0] + [c(r) for c in columns] for r in rows])
    y = np.array([r[value] for r in rows])
    w = 1.0 / np.array([bar(r, value) ** 2 for r in rows])
    A = X * np.sqrt(w)[:, None]
    coef, *_ = np.linalg.lstsq(A, y * np.sqrt(w), rcond=None)
    cov = np.linalg.inv(A.T @ A)
    chi2 = float(np.sum(w * (X @ coef - y) ** 2))
    dof = max(len(rows) - len(coef), 1)
    return coef, np.sqrt(np.diag(cov)), chi2 / dof


MODELS = {"ln(ratio) and gradient": [lambda r: math.log(r["ratio"]), lambda r: r["gradient"]],
          "ln(ratio) alone": [lambda r: math.log(r["ratio"])],
          "gradient alone": [lambda r: r["gradient"]]}


def report(args, rows):
    good = [r for r in rows if math.isfinite(r["theta_c"]) and math.isfinite(r["error"])]
    lines = ["| family | L_t [cm] | A / T0 | T_max / T_min | 2 pi A / L_t | theta_c per k (" +
             ", ".join(str(int(k)) for k in args.cells) + ") | extrapolated | seed spread | "
             "(theta_c - 1) / (theta_c,hom - 1): extrapolated, finest | plate gamma_c / gamma_c,hom |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['family']} | {r['L_t']:g} | {r['A_over_T0']:.3f} | {r['ratio']:.2f} | {r['gradient']:.4f} | "
                     + ", ".join(f"{v:.4f}" for v in r["by_k"]) + f" | {r['theta_c']:.4f} +- {r['error']:.4f} | "
                     f"{r['spread']:.4f} | {r['relative']:.3f}, {r['relative_finest']:.3f} | {r['plate']:.3f} |")
    for value, what in (("theta_c", "extrapolated, bars: extrapolation error and seeds' spread"),
                        ("finest", f"finest mesh k = {int(args.cells[-1])}, bars: the seeds' spread")):
        lines += ["", f"Fits to theta_c ({what}):", "", "| model | coefficients (c0, c1, ...) | chi^2 / dof |",
                  "|---|---|---|"]
        for name, columns in MODELS.items():
            if len(good) > len(columns) + 1:
                coef, err, chi = fit(good, columns, value)
                lines.append(f"| theta_c = c0 + {name} | " + ", ".join(f"{c:.4f} +- {e:.4f}" for c, e in zip(coef, err))
                             + f" | {chi:.2f} |")
    text = "\n".join(lines) + "\n"
    with open(os.path.join(args.output, "thickness_gradient.md"), "w") as f:
        f.write(text)
    print(text)
    draw(args, good)


def draw(args, rows):
    plt = pyplot()
    fig, axes = plt.subplots(1, 3, figsize=(14, 4))
    for family, marker in (("homogeneous", "s"), ("fixed_ratio", "o"), ("fixed_gradient", "^")):
        sel = [r for r in rows if r["family"] == family]
        axes[2].plot([r["plate"] for r in sel], [r["relative_finest"] for r in sel], marker, label=family.replace("_", " "))
        for ax, x in zip(axes[:2], ("ratio", "gradient")):
            line = ax.errorbar([r[x] for r in sel], [r["theta_c"] for r in sel],
                               yerr=[bar(r, "theta_c") for r in sel], fmt=marker, capsize=3,
                               label=family.replace("_", " ") + ", extrapolated")
            ax.errorbar([r[x] for r in sel], [r["finest"] for r in sel], yerr=[bar(r, "finest") for r in sel],
                        fmt=marker, mfc="none", color=line[0].get_color(), capsize=2,
                        label=f"finest mesh, k = {int(args.cells[-1])}")
            for r in sel:
                ax.annotate(f"{r['L_t']:g}", (r[x], r["theta_c"]), textcoords="offset points", xytext=(4, 4), fontsize=7)
    axes[0].set(xscale="log", xlabel="T_max / T_min", ylabel="theta_c")
    axes[1].set(xlabel="largest thickness gradient 2 pi A / L_t")
    axes[2].plot([0, 1], [0, 1], "k:", lw=0.8)
    axes[2].set(xlabel="plate: gamma_c / gamma_c,hom",
                ylabel=f"simulation, k = {int(args.cells[-1])}: (theta_c - 1) / (theta_c,hom - 1)")
    axes[0].legend(fontsize=7)
    fig.suptitle(f"T0 = {args.T0:g} cm; labels: the period L_t [cm]", fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(args.output, "thickness_gradient.png"), dpi=120)


MAP_BEGIN, MAP_END = "<!-- conjecture:begin -->", "<!-- conjecture:end -->"
MAP_ERRORS = {"theta_bifurcation": "theta_bifurcation_error", "theta_c": "theta_c_error"}
HOMOGENEOUS_SPREAD = {"theta_bifurcation": "the fit of the admitted modes L_b / n to the slab",
                      "theta_c": "that fit and the curvature threshold, an absolute curvature"}
GROUPINGS = {"the ratio (one A / T0)": lambda p: p["A_over_T0"],
             "the gradient (one A)": lambda p: round(p["A_over_T0"] * p["T0"], 9),
             "the period against the fold wavelength (one T0)": lambda p: p["T0"]}
# The homogeneous cortex's fold wavelength at the onset over its thickness (docs/wavelength.md).
ONSET_WAVELENGTH_OVER_T = 6.26


def map_points(path, period):
    """The map's points with a finite value, each with its ratio, gradient and, per value, its rise
    over the homogeneous cortex of the same T0 (`<value>_rise`, bars added)."""
    with open(path) as f:
        points = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]
    homogeneous = {p["T0"]: p for p in points if p["A_over_T0"] == 0.0}
    for p in points:
        a = p["A_over_T0"]
        p.update(ratio=(1 + a) / (1 - a), gradient=2 * math.pi * a * p["T0"] / period,
                 periods=period / (ONSET_WAVELENGTH_OVER_T * p["T0"]))
        for value, error in MAP_ERRORS.items():
            h = homogeneous.get(p["T0"], {value: math.nan, error: math.nan})
            p[value + "_rise"], p[error + "_rise"] = p[value] - h[value], p[error] + h[error]
    return points


def grouped(points, value, error, key):
    """The uneven points grouped by key: chi^2 per degree of freedom about the groups' weighted means,
    the largest deviation and its point, the numbers of groups and points of two or more."""
    groups = {}
    for p in points:
        if p["A_over_T0"] > 0 and math.isfinite(p[value]) and math.isfinite(p[error]):
            groups.setdefault(key(p), []).append(p)
    chi2, dof, worst, used = 0.0, 0, (0.0, None), [g for g in groups.values() if len(g) > 1]
    for g in used:
        w = np.array([1.0 / max(p[error], 1e-6) ** 2 for p in g])
        y = np.array([p[value] for p in g])
        mean = float(np.sum(w * y) / np.sum(w))
        chi2 += float(np.sum(w * (y - mean) ** 2))
        dof += len(g) - 1
        worst = max([worst] + [(abs(v - mean), p) for v, p in zip(y, g)], key=lambda t: t[0])
    return {"chi2": chi2 / dof if dof else math.nan, "worst": worst, "groups": len(used),
            "points": sum(len(g) for g in used)}


def grouping_cell(r):
    d, p = r["worst"]
    where = f" (T0 = {p['T0']:.2f}, A/T0 = {p['A_over_T0']:g})" if p else ""
    return f"{r['chi2']:.3g} | {d:.4f}{where}"


def map_verdict(points):
    """The conjecture section's lines: the homogeneous cortex's spread, the three groupings of both values, the
    fixed-ratio shares."""
    lines = [MAP_BEGIN, "", f"Written by `tools/study/thickness_gradient.py --map` from the {len(points)} points of "
             "docs/data/phase_map.csv (L_t = L_b = 10 cm; the bars are the map's, bounds):", ""]
    homogeneous = [p for p in points if p["A_over_T0"] == 0.0]
    for value, error in MAP_ERRORS.items():
        v = [p[value] for p in homogeneous]
        lines.append(f"- the homogeneous cortex's {value} over T0 = {min(p['T0'] for p in homogeneous):.2f} to "
                     f"{max(p['T0'] for p in homogeneous):.2f}: {min(v):.4f} to {max(v):.4f} (largest bar "
                     f"{max(p[error] for p in homogeneous):.1e}): {HOMOGENEOUS_SPREAD[value]}, which neither the ratio "
                     "nor the gradient can explain")
    lines += ["", "| value | the points of one ... | groups (points) | chi^2 / dof | largest deviation from its group's "
              "mean | the rise over A = 0 at the same T0: chi^2 / dof | its largest deviation |", "|---|---|---|---|---|---|---|"]
    for value, error in MAP_ERRORS.items():
        for name, key in GROUPINGS.items():
            raw, rise = grouped(points, value, error, key), grouped(points, value + "_rise", error + "_rise", key)
            lines.append(f"| {value} | {name} | {raw['groups']} ({raw['points']}) | {grouping_cell(raw)} | "
                         f"{grouping_cell(rise)} |")
    return lines + [""] + fixed_ratio_lines(points) + ["", MAP_END]


def fixed_ratio_shares(points, value="theta_bifurcation"):
    """{A / T0: [(T0, L_t / lambda, the rise over A = 0 as a share of the thickest row's), ...] from the
    thickest row to the thinnest}: at one ratio, how the period against the fold wavelength moves the onset."""
    rise = {(p["T0"], p["A_over_T0"]): p for p in points if math.isfinite(p[value + "_rise"])}
    thickest = max(T0 for T0, _ in rise)
    shares = {}
    for (T0, a), p in sorted(rise.items(), key=lambda kv: (kv[0][1], -kv[0][0])):
        if a > 0 and (thickest, a) in rise:
            shares.setdefault(a, []).append((T0, p["periods"], p[value + "_rise"] / rise[(thickest, a)][value + "_rise"]))
    return shares


def fixed_ratio_lines(points):
    """The table of fixed_ratio_shares: one row per ratio, one column per T0, and whether the share
    falls monotonically as the period grows against the fold wavelength."""
    shares = fixed_ratio_shares(points)
    rows = sorted({T0 for cut in shares.values() for T0, _, _ in cut}, reverse=True)
    periods = {T0: n for cut in shares.values() for T0, n, _ in cut}
    lines = [f"At one ratio (one A / T0) the rise of theta_bifurcation over the homogeneous cortex of the same T0, as a share "
             f"of the thickest row's (T0 = {rows[0]:.2f}); L_t / lambda the period against the onset's fold wavelength "
             f"{ONSET_WAVELENGTH_OVER_T} T0:", "",
             "| A / T0 | T_max / T_min | " + " | ".join(f"T0 = {T0:.2f} (L_t / lambda = {periods[T0]:.1f})" for T0 in rows)
             + " | falls as L_t / lambda grows | q |", "|---" * (len(rows) + 4) + "|"]
    for a, cut in sorted(shares.items()):
        share = {T0: s for T0, _, s in cut}
        falls = all(share[u] > share[v] for u, v in zip(rows, rows[1:]) if u in share and v in share)
        lines.append(f"| {a:g} | {(1 + a) / (1 - a):.2f} | " + " | ".join(f"{share[T0]:.3f}" if T0 in share else "-"
                                                                          for T0 in rows)
                     + f" | {'yes' if falls else 'no'} | {share_exponent(cut):.2f} |")
    return lines + ["", "q: the least-squares exponent of share = (L_t / lambda)^-q over the row's T0 (scaled to the "
                    "thickest row): 0 if the ratio alone set the rise, 1 if the gradient alone did and the rise were "
                    "linear in it (the gradient at one ratio goes as 1 / (L_t / lambda))."]


def share_exponent(cut):
    """q of share = c (L_t / lambda)^-q, fitted in logarithms to one ratio's shares (NaN if one is not positive)."""
    if any(s <= 0 for _, _, s in cut) or len(cut) < 2:
        return math.nan
    x, y = np.log([n for _, n, _ in cut]), np.log([s for _, _, s in cut])
    return float(-np.polyfit(x, y, 1)[0])


def draw_map(points, figures):
    plt = pyplot()
    fig, axes = plt.subplots(1, 3, figsize=(17, 4.5))
    for T0 in sorted({p["T0"] for p in points}):
        cut = sorted((p for p in points if p["T0"] == T0 and p["A_over_T0"] > 0), key=lambda p: p["A_over_T0"])
        for ax, x in zip(axes, ("ratio", "gradient")):
            ax.errorbar([p[x] for p in cut], [p["theta_bifurcation"] for p in cut],
                        yerr=[p["theta_bifurcation_error"] for p in cut], marker="o", ms=3, capsize=2,
                        label=f"T0 = {T0:.2f}")
    for a, cut in sorted(fixed_ratio_shares(points).items()):
        axes[2].plot([n for _, n, _ in cut], [s for _, _, s in cut], marker="o", ms=3, label=f"A / T0 = {a:g}")
    axes[0].set(xscale="log", xlabel="T_max / T_min (one per A / T0)", ylabel="theta_bifurcation")
    axes[1].set(xlabel="largest thickness gradient 2 pi A / L_t", ylabel="theta_bifurcation")
    axes[2].set(xscale="log", xlabel=f"L_t / lambda (lambda = {ONSET_WAVELENGTH_OVER_T} T0)", ylim=(0, 1.6),
                ylabel="rise over A = 0, share of the thickest row's")
    axes[0].legend(fontsize=7, ncol=2)
    axes[2].legend(fontsize=7, ncol=2)
    fig.suptitle("the phase map's uneven points: one curve in the left panel if the ratio alone set the onset, "
                 "in the middle if the gradient did; right: at one ratio, against the period over the fold "
                 "wavelength", fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(figures, "study_conjecture_map.png"), dpi=120)
    plt.close(fig)


def decide_on_map(args):
    with open(SCENE) as f:
        period = float(yaml.safe_load(f)["geometry"]["thickness"]["period"])
    points = map_points(args.map, period)
    lines = map_verdict(points)
    print("\n".join(lines[1:-1]))
    replace_section(args.docs, MAP_BEGIN, MAP_END, lines)
    draw_map(points, args.figures)
    return 0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("-o", "--output", default="thickness_gradient")
    ap.add_argument("--T0", type=float, default=0.3)
    ap.add_argument("--width", type=float, default=20.0, help="L_b [cm], a whole number of every period")
    ap.add_argument("--periods", type=numbers, default=[2.5, 5, 10, 20], help="L_t [cm] of both families")
    ap.add_argument("--ratio-fraction", type=float, default=0.6, help="A / T0 of the fixed-ratio family")
    ap.add_argument("--gradient", type=float, default=0.0848, help="2 pi A / L_t of the fixed-gradient family")
    ap.add_argument("--cells", type=numbers, default=[2, 3, 4])
    ap.add_argument("--seeds", type=numbers, default=[1, 2])
    ap.add_argument("-j", "--jobs", default="1")
    ap.add_argument("--draw-only", action="store_true")
    ap.add_argument("--map", nargs="?", const=os.path.join(ROOT, "docs", "data", "phase_map.csv"),
                    help="decide on the phase map's points (default docs/data/phase_map.csv) instead of the families")
    ap.add_argument("--docs", default=os.path.join(ROOT, "docs", "study.md"),
                    help="with --map: the markdown file whose conjecture:begin / conjecture:end section is rewritten")
    ap.add_argument("--figures", default=os.path.join(ROOT, "docs", "img"))
    add_gyrify_option(ap)
    args = ap.parse_args()
    if args.map:
        return decide_on_map(args)
    args.output = os.path.abspath(args.output)
    if len(args.cells) < 2:
        ap.error("--cells: at least two meshes (an extrapolation needs two)")
    for family, L, A in cortices(args):
        if abs(args.width / L - round(args.width / L)) > 1e-9:
            ap.error(f"--periods: L_b = {args.width:g} cm is not a whole number of periods of {L:g} cm")
        if not A < args.T0:
            ap.error(f"{family}, L_t = {L:g}: A = {A:.3g} cm is not below T0 = {args.T0:g} cm")
    rows = []
    for family, L, A in cortices(args):
        path = sweep_file(args, family, L, A)
        if not args.draw_only:
            gyrify(args, "sweep", "run", path, "-j", args.jobs, "--quiet")
            gyrify(args, "sweep", "reduce", path)
        rows.append(dict(measure(args, family, L, A), plate=plate_onset(args, L, A)))
    for r in rows:
        r["finest"] = r["by_k"][-1]
        r["relative"] = (r["theta_c"] - 1.0) / (rows[0]["theta_c"] - 1.0)
        r["relative_finest"] = (r["finest"] - 1.0) / (rows[0]["by_k"][-1] - 1.0)
    report(args, rows)
    return 0


if __name__ == "__main__":
    sys.exit(main())
