#!/usr/bin/python3
"""Wavelength study of the homogeneous cortex (docs/physics.md, The runs of the study; docs/wavelength.md).

In a homogeneous slab whose box (L_b = 100 T, H = 40 T), cells (mesh.cells_across: k square
cells across the cortex) and perturbation (a force density ~ E_GM / T0 whose modes are fixed
fractions of L_b) all scale with T, the problem is the same in the coordinates x / T:
displacements scale with T, curvatures with 1 / T, and <lambda> = c T holds exactly. The slope c
is therefore <lambda> / T of one box, and the study measures it there:
  * configs/sweeps/wavelength_refinement.yaml: T = 0.25 in its 100 T box, k = 2, 3, 4, 6, 8
    (self-similar), 3 seeds, each read three steps past theta_c; gyrify sweep reduce
    extrapolates <lambda> and the fold count to the refined mesh with an error bar;
  * at k = 4, seed 1: the amplitude halved and doubled (the answer must not depend on it), and
    T = 0.1 and 0.5 in their own 100 T boxes (the scaling: the same <lambda> / T at equal theta);
  * the box's admitted modes and their linear onsets from gyrify stability --bilayer.
Results go to OUT/ (a rerun skips what is done); the report (tables and figure) replaces the text
between the sweep's markers of docs/wavelength.md.

  tools/study/wavelength_study.py run [-j 2]   # the runs that are missing
  tools/study/wavelength_study.py report       # tables and figure from the runs present
  tools/study/wavelength_study.py all [-j 2]   # both
  ... --sweep configs/sweeps/wavelength_at_stop.yaml   # the same measurement at theta = 2.5 (order 2,
                                                      # k = 2, 3, 4), its own section and figure
Each sweep's report goes between the markers study:<the sweep file's stem>:begin / :end of --report,
its figure to img/<stem>.png beside it, its runs to --out (default build/studies/<stem>).
"""
import argparse
import functools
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

h5py, np, yaml = require("h5py", "numpy", "yaml")
from .phase_map import replace_section  # noqa: E402

ROOT = checkout()
SWEEP = os.path.join(ROOT, "configs", "sweeps", "wavelength_refinement.yaml")
FILM_SUBSTRATE_SLOPE = math.pi * (2 * 3.0 / ((1 - 0.35 ** 2) * 1.0)) ** (1.0 / 3.0)  # 5.96, the study's estimate
STUDY_SLOPE = 6.04  # the study's fit <lambda> = 6.04 T (docs/physics.md)
CHECK_SEED = 1  # the seed of the amplitude and scaling checks


def markers(sweep):
    """The markers of the sweep's section in the report: study:<sweep file's stem>:begin / end."""
    stem = os.path.splitext(os.path.basename(sweep))[0]
    return f"<!-- study:{stem}:begin -->", f"<!-- study:{stem}:end -->"


def check_k(sweep):
    """The mesh of the checks: the coarsest of the three finest (the coarsest resolved one)."""
    ks = [v for a in sweep_spec(sweep)[0]["axes"] if a["key"] == "mesh.cells_across" for v in a["values"]]
    return ks[-3] if len(ks) >= 3 else ks[0]


def read_at(spec):
    """Where the sweep's runs are read: N steps past theta_c, or at the schedule's end."""
    n = int(spec["set"].get("growth.stop_after_onset", 0))
    return f"{n} steps past theta_c" if n else "at the schedule's end"


@functools.lru_cache(maxsize=None)
def sweep_spec(sweep=SWEEP):
    """(the sweep file, its scene's path, the perturbation's amplitude, T), read once."""
    with open(sweep) as f:
        spec = yaml.safe_load(f)
    scene = os.path.normpath(os.path.join(os.path.dirname(sweep), spec["scene"]))
    with open(scene) as f:
        base = yaml.safe_load(f)
    amplitude = float(spec["set"].get("effects.noise.amplitude", base["effects"]["noise"]["amplitude"]))
    T = float(spec["set"].get("geometry.thickness.base", base["geometry"]["thickness"]["base"]))
    return spec, scene, amplitude, T


def check_runs(sweep):
    """(name, --set overrides) of the runs beside the sweep, at check_k cells and CHECK_SEED."""
    spec, _, amplitude, T = sweep_spec(sweep)
    box, depth = spec["set"]["geometry.width"] / T, spec["set"]["geometry.height"] / T
    def sets(values):
        values = dict(spec["set"], **values, **{"mesh.cells_across": check_k(sweep), "effects.noise.seed": CHECK_SEED})
        return [f"{k}={'[' + ','.join(v) + ']' if isinstance(v, list) else v}" for k, v in values.items()]

    runs = [(f"a{factor:g}", sets({"effects.noise.amplitude": f"{factor * amplitude:g}"})) for factor in (0.5, 2.0)]
    for t in (0.1, 0.5):
        runs.append((f"T{t:g}", sets({"geometry.thickness.base": t, "geometry.width": f"{box * t:g}",
                                      "geometry.height": f"{depth * t:g}"})))
    return runs


def do_runs(args):
    os.makedirs(args.out, exist_ok=True)
    for cmd in ([args.gyrify, "sweep", "run", args.sweep, "-j", str(args.jobs), "--quiet"],
                [args.gyrify, "sweep", "reduce", args.sweep]):
        print(" ".join(cmd), flush=True)
        code = subprocess.call(cmd, cwd=args.out)
        if code not in (0, gr.exit_code.failed):
            sys.exit(f"tools/study/wavelength_study.py: {' '.join(cmd)} exited with {code}")
    _, scene, _, _ = sweep_spec(args.sweep)
    for name, sets in check_runs(args.sweep):
        out = os.path.join(args.out, name + ".h5")
        if os.path.exists(out):
            continue
        cmd = [args.gyrify, "run", scene, "--quiet", "-o", out]
        for s in sets:
            cmd += ["--set", s]
        print(" ".join(cmd), flush=True)
        subprocess.call(cmd)


def measure(path, T):
    """A run's numbers at its last step, lengths in units of T."""
    with gr.Result(path) as r:
        theta = r.steps(gr.step.theta)
        lam = r.steps(gr.step.mean_wavelength) / T
        width = float(re.search(r"width: ([0-9.eE+-]+)", r.scene).group(1))
        return dict(theta_c=r.theta_c, theta_end=float(theta[-1]), theta=theta, lam=lam,
                    lam_end=float(lam[-1]), folds_end=int(r.steps(gr.step.folds)[-1]),
                    box=width / T, seconds=r.timings().get("total", float("nan")),
                    newton=int(np.sum(r.steps(gr.step.newton_iterations))), cuts=int(np.sum(r.steps(gr.step.cuts))),
                    status=r.status)


def bilayer_modes(gyrify, sweep):
    """The box's admitted modes: [(n, wavelength / T, theta_b)], the continuous critical wavelength / T."""
    spec, scene, _, T = sweep_spec(sweep)
    cmd = [gyrify, "stability", "--bilayer", scene, "--modes", "5"]
    for k in ("geometry.width", "geometry.height", "mesh.cells_x"):
        cmd += ["--set", f"{k}={spec['set'][k]}"]
    text = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
    modes = [(int(n), float(w), float(t)) for t, n, w in
             re.findall(r"theta_b = ([0-9.]+) \(n = (\d+), wavelength = L_b/\d+ = [0-9.]+ cm = ([0-9.]+) T\)", text)]
    critical = float(re.search(r"wavelength = [0-9.]+ cm = ([0-9.]+) T \(continuous k\)", text).group(1))
    return modes, critical


def point_paths(out, sweep):
    """{(seed, k): result path} of the sweep's points in the folder `out` whose result is written."""
    spec, _, _, _ = sweep_spec(sweep)
    folder = os.path.join(out, spec["output"])
    with open(os.path.join(folder, "manifest.yaml")) as f:
        manifest = yaml.safe_load(f)
    out = {}
    for point in manifest["points"]:
        path = os.path.join(folder, point["result"])
        if os.path.exists(path):
            p = point["parameters"]
            out[(int(p["effects.noise.seed"]), int(p["mesh.cells_across"]))] = path
    return out


def fmt(v, digits=3):
    return "-" if v is None or not np.isfinite(v) else f"{v:.{digits}f}"


def per_run_table(runs, seeds, ks):
    lines = ["| k | seed | theta_c | read at theta | <lambda> / T | folds (L_b / folds) | Newton | cuts | wall [s] |",
             "|---|---|---|---|---|---|---|---|---|"]
    for k in ks:
        for seed in seeds:
            m = runs.get((seed, k))
            if m is None:
                lines.append(f"| {k} | {seed} | not run | | | | | | |")
                continue
            lines.append(f"| {k} | {seed} | {fmt(m['theta_c'], 4)} | {m['theta_end']:.2f} | {fmt(m['lam_end'])} | "
                         f"{m['folds_end']} ({m['box'] / max(m['folds_end'], 1):.3f} T) | {m['newton']} | {m['cuts']} | "
                         f"{m['seconds']:.0f} |")
    return lines


def extrapolation(out, T, sweep):
    """The sweep's reduced map: {quantity: (value, error, order, method name)}, lengths / T."""
    spec, _, _, _ = sweep_spec(sweep)
    path = os.path.join(out, spec["output"], "phase_map.h5")
    if not os.path.exists(path):
        return {}
    m = gr.PhaseMap(path)
    names = {gr.extrapolation_method.none: "none", gr.extrapolation_method.richardson: "Richardson",
             gr.extrapolation_method.linear: "linear"}
    out = {}
    for q, scale in (("wavelength", 1.0 / T), ("folds", 1.0), ("theta_c", 1.0)):
        out[q] = (float(m.extrapolated[q][0, 0]) * scale, float(m.error[q][0, 0]) * scale,
                  float(m.order[q][0, 0]), names.get(int(m.method[q][0, 0]), "?"))
    return out


def collect(out, gyrify, sweep=SWEEP):
    """Everything the report and the figure show, from the runs of `sweep` in the folder `out`."""
    spec, _, amplitude, T = sweep_spec(sweep)
    d = dict(spec=spec, amplitude=amplitude, T=T, sweep=sweep, check_k=check_k(sweep),
             seeds=[v for a in spec["axes"] if a["key"] == "effects.noise.seed" for v in a["values"]],
             ks=[v for a in spec["axes"] if a["key"] == "mesh.cells_across" for v in a["values"]],
             runs={key: measure(path, T) for key, path in point_paths(out, sweep).items()},
             checks={name: measure(os.path.join(out, name + ".h5"), T if name[0] != "T" else float(name[1:]))
                     for name, _ in check_runs(sweep) if os.path.exists(os.path.join(out, name + ".h5"))},
             ext=extrapolation(out, T, sweep))
    d["modes"], d["critical"] = bilayer_modes(gyrify, sweep)
    return d


def report(args):
    d = collect(args.out, args.gyrify, args.sweep)
    spec, T, runs, modes, critical = d["spec"], d["T"], d["runs"], d["modes"], d["critical"]
    begin, end = markers(args.sweep)
    stem = os.path.splitext(os.path.basename(args.sweep))[0]
    lines = [begin, "", f"Generated by `tools/study/wavelength_study.py report` on {time.strftime('%Y-%m-%d')} from the "
             f"runs in its `--out` folder (one rank per run; wall times on a shared 2-core machine, rough).", "",
             f"**The box** (`gyrify stability --bilayer`, L_b = {spec['set']['geometry.width'] / T:g} T, "
             f"H = {spec['set']['geometry.height'] / T:g} T): the continuous critical wavelength is {critical:.3f} T; "
             "the box admits L_b / n only, with the linear onsets",
             "", "| n | wavelength / T | theta_b |", "|---|---|---|"]
    lines += [f"| {n} | {w:.3f} | {t:.6f} |" for n, w, t in sorted(modes)]
    lines += ["", f"### Every run of the sweep (each read {read_at(spec)})", ""] + per_run_table(runs, d["seeds"], d["ks"])
    lines += slope_lines(d)
    if runs:
        plot(d, os.path.join(os.path.dirname(args.report), "img", stem + ".png"))
        lines += ["", f"![<lambda> / T against the cell size](img/{stem}.png)"]
    lines += ["", end]
    if not os.path.exists(args.report):
        with open(args.report, "w") as f:
            f.write("# Wavelength study\n")
    replace_section(args.report, begin, end, lines)
    print("\n".join(lines))


def slope(d):
    """(c, its bar, the bar's parts: extrapolation, half the seeds' range, amplitude) or None."""
    ext, runs, ks = d["ext"], d["runs"], d["ks"]
    finest = [runs[(s, ks[-1])]["lam_end"] for s in d["seeds"] if (s, ks[-1]) in runs]
    ref = runs.get((CHECK_SEED, d["check_k"]))
    if not ext or len(finest) < 2 or not np.isfinite(ext["wavelength"][1]):
        return None
    v, e, _, _ = ext["wavelength"]
    spread = (max(finest) - min(finest)) / 2
    amp = max((abs(m["lam_end"] - ref["lam_end"]) for n, m in d["checks"].items() if n[0] == "a"),
              default=0.0) if ref else 0.0
    return v, e + spread + amp, e, spread, amp


def fold_spacing(d):
    """The fold counts n of the runs on the three finest meshes (every seed) and of the checks; the
    slope c = L_b / (n T) they admit: (counts, the centre and half-width of the interval between
    the midpoints to the neighbouring admitted modes, L_b / (n_max + 1/2) to L_b / (n_min - 1/2)), and
    the number of runs they come from."""
    runs, fine = d["runs"], d["ks"][-3:]
    ms = [runs[(s, k)] for s in d["seeds"] for k in fine if (s, k) in runs] + list(d["checks"].values())
    if not ms:
        return None
    counts = sorted({m["folds_end"] for m in ms})
    box = ms[0]["box"]
    lo, hi = box / (counts[-1] + 0.5), box / (counts[0] - 0.5)
    return counts, (lo + hi) / 2, (hi - lo) / 2, len(ms)


def finest_pair(d):
    """The seeds' means of <lambda> / T on the two finest meshes, their difference and half the seeds'
    range on the finest: the bar with no order of convergence assumed (the fold count at the end is
    a discrete state the mesh and the seed pick, docs/wavelength.md)."""
    runs, ks = d["runs"], d["ks"]
    lam = [[runs[(s, k)]["lam_end"] for s in d["seeds"] if (s, k) in runs] for k in ks[-2:]]
    if len(lam) < 2 or min(len(v) for v in lam) < 2:
        return None
    coarse, fine = (float(np.mean(v)) for v in lam)
    return coarse, fine, abs(fine - coarse), (max(lam[1]) - min(lam[1])) / 2


def difference_at_equal_theta(m, ref):
    """max |<lambda> / T| difference over the growth steps two runs share (from theta = 1.1 on,
    where the surface has a relief to measure)."""
    common = [(i, j) for i, t in enumerate(m["theta"]) for j in np.nonzero(np.abs(ref["theta"] - t) < 1e-9)[0]
              if t >= 1.1 and np.isfinite(m["lam"][i])]
    return max((abs(m["lam"][i] - ref["lam"][j]) for i, j in common), default=float("nan"))


def slope_lines(d):
    ext, runs, checks, ks, amplitude = d["ext"], d["runs"], d["checks"], d["ks"], d["amplitude"]
    lines = []
    if ext:
        lines += ["", "### Extrapolated to the refined mesh (gyrify sweep reduce, seed means)", "",
                  "| quantity | extrapolated | error | observed order | method |", "|---|---|---|---|---|"]
        for q, label in (("wavelength", "<lambda> / T"), ("folds", "folds"), ("theta_c", "theta_c")):
            v, e, p, how = ext[q]
            lines.append(f"| {label} | {fmt(v)} | {fmt(e)} | {fmt(p, 2)} | {how} |")
    ref = runs.get((CHECK_SEED, d["check_k"]))
    if ref and checks:
        lines += ["", f"### Checks at k = {d['check_k']}, seed {CHECK_SEED}", "",
                  "| run | theta_c | read at theta | <lambda> / T | folds | largest difference of <lambda> / T from the "
                  "sweep's point at equal theta |", "|---|---|---|---|---|---|",
                  f"| the sweep's point (a = {amplitude:g}, T = {d['T']:g}) | {fmt(ref['theta_c'], 4)} | "
                  f"{ref['theta_end']:.2f} | {fmt(ref['lam_end'], 4)} | {ref['folds_end']} | - |"]
        for name, m in checks.items():
            label = f"a = {float(name[1:]) * amplitude:g}" if name[0] == "a" else f"T = {name[1:]} in its 100 T box"
            lines.append(f"| {label} | {fmt(m['theta_c'], 4)} | {m['theta_end']:.2f} | {fmt(m['lam_end'], 4)} | "
                         f"{m['folds_end']} | {difference_at_equal_theta(m, ref):.1e} |")
    c = slope(d)
    if c:
        v, bar, e, spread, amp = c
        lines += ["", f"The study's <lambda> / T extrapolated: {v:.2f} +- {bar:.2f} (the extrapolation's error {e:.3f}, half the "
                  f"seeds' range at k = {ks[-1]} {spread:.3f}, the amplitude's effect at k = {d['check_k']} {amp:.3f}); "
                  f"the study {STUDY_SLOPE}, its estimate {FILM_SUBSTRATE_SLOPE:.2f}; not a wavelength where the "
                  "pattern is modulated, docs/wavelength.md)."]
    pair = finest_pair(d)
    if pair:
        coarse, fine, diff, spread = pair
        lines += ["", f"On the two finest meshes the seeds' means of <lambda> / T are {coarse:.3f} (k = {ks[-2]}) and "
                  f"{fine:.3f} (k = {ks[-1]}): **{fine:.2f} +- {diff + spread:.2f}** (their difference {diff:.3f} plus "
                  f"half the seeds' range at k = {ks[-1]} {spread:.3f}, no order of convergence assumed)."]
    f = fold_spacing(d)
    if f:
        counts, centre, half, n = f
        every = len(d["seeds"]) * len(ks[-3:]) + len(check_runs(d["sweep"]))
        lines += ["", f"**Fold spacing: n = {', '.join(map(str, counts))} folds on the {n} of the {every} runs at k = "
                  f"{', '.join(map(str, ks[-3:]))} (every seed) and the checks that are done, so c = L_b / (n T) = "
                  f"{centre:.2f} +- {half:.2f}** (between the midpoints to the neighbouring admitted modes)."]
    return lines


def plot(d, png):
    """<lambda> / T against 1 / k per seed, the extrapolation, the box's admitted wavelengths."""
    runs, ext, modes, seeds, ks = d["runs"], d["ext"], d["modes"], d["seeds"], d["ks"]
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(7.0, 4.4))
    for i, seed in enumerate(seeds):
        pts = sorted((1.0 / k, runs[(seed, k)]["lam_end"]) for k in ks if (seed, k) in runs)
        if pts:
            x, y = zip(*pts)
            ax.plot(x, y, "o-", color=f"C{i}", ms=4, lw=0.8, label=f"seed {seed}: <lambda> (the study's)")
    for i, seed in enumerate(seeds):
        pts = sorted((1.0 / k, runs[(seed, k)]["box"] / runs[(seed, k)]["folds_end"]) for k in ks if (seed, k) in runs)
        if pts:
            x, y = zip(*pts)
            ax.plot(x, y, "x", color=f"C{i}", ms=7, label=f"seed {seed}: L_b / folds")
    if ext and np.all(np.isfinite(ext["wavelength"][:2])):
        v, e, _, how = ext["wavelength"]
        ax.errorbar([0.0], [v], yerr=[e], fmt="ks", capsize=3, label=f"<lambda> extrapolated ({how})")
    for n, w, _ in modes:
        ax.axhline(w, color="0.85", lw=0.6, zorder=0)
        ax.annotate(f"L_b/{n}", (0.52, w), fontsize=6, color="0.5", va="center")
    ax.axhline(STUDY_SLOPE, ls="--", lw=0.8, color="C3", label=f"study {STUDY_SLOPE} T")
    ax.axhline(FILM_SUBSTRATE_SLOPE, ls=":", lw=0.8, color="k", label=f"estimate {FILM_SUBSTRATE_SLOPE:.2f} T")
    ax.set(xlabel="cell size / T (1 / k)", ylabel="<lambda> / T", xlim=(-0.02, 0.56))
    ax.legend(fontsize=7)
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(png)), exist_ok=True)
    fig.savefig(png, dpi=110)
    plt.close(fig)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("what", choices=["run", "report", "all"])
    add_gyrify_option(p)
    p.add_argument("--sweep", default=SWEEP, help="the sweep of the measurement (default the refinement three steps "
                   "past theta_c; configs/sweeps/wavelength_at_stop.yaml: at theta = 2.5)")
    p.add_argument("--out", default=None, help="the runs' folder (default build/studies/<the sweep's stem>)")
    p.add_argument("--report", default=os.path.join(ROOT, "docs", "wavelength.md"))
    p.add_argument("-j", "--jobs", type=int, default=1, help="runs at a time")
    args = p.parse_args()
    args.sweep = os.path.abspath(args.sweep)
    stem = os.path.splitext(os.path.basename(args.sweep))[0]
    args.out = os.path.abspath(args.out or os.path.join(ROOT, "build", "studies", stem))
    if args.what in ("run", "all"):
        do_runs(args)
    if args.what in ("report", "all"):
        report(args)


if __name__ == "__main__":
    sys.exit(main())
