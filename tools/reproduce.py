#!/usr/bin/python3
"""Run one of the study's figures (docs/physics.md, The runs of the study; docs/study.md) and draw it.

  tools/reproduce.py --list [--set key.path=value ...]
  tools/reproduce.py FIGURE [--out DIR] [--ranks N] [--set key.path=value ...] [--draw-only]
  tools/reproduce.py phase_map --only T0=V,A_over_T0=V --output DIR

Each figure is one of four kinds, and prints its expected run time before it starts:
  runs   a scene of configs/paper/ per run, plus --set overrides; a run whose result file is
         already in DIR (default build/reproduce/FIGURE) is not run again, so an interrupted
         figure resumes; extra --set options apply to every run (e.g. --set mesh.level=16 on a
         cluster);
  sweep  a sweep file of configs/sweeps/, run in DIR (gyrify sweep run -j RANKS, which skips
         the points that are done) and reduced; the figure is drawn from its phase map;
  plate  the plate model (gyrify stability through tools/plot_stability.py), seconds;
  map    the study's phase map: its four sweeps (configs/sweeps/phase_map_paper*.yaml) run in DIR,
         each point's theta_c and theta_bifurcation printed with its error bar beside
         docs/data/phase_map.csv's (tools/study/phase_map.py, docs/phase_map.md); with --only, one
         point of the map recomputed from scratch: the runs the map's rules ask for there
         (tools/study/map_continue.py: seed 1 on k = 2 and 3, seeds 2 and 3, k = 4 where the map
         has its order run or the bar asks for it, and 5, 6 while it does), each sweep's
         core-hours predicted first.
A finished figure is redrawn from the stored results without recomputing (and --draw-only
never computes). Exit status: 0; 3 when a run of the figure did not converge (the figure is
still drawn, as far as the run went); 1 when there is nothing to draw.

--list prints every figure's runs with their size (DOFs, from gyrify check) and time: the
measured wall time of a result already in DIR, otherwise an estimate on one rank,
  t = 150 s x (DOFs / 32 538)^1.35 x (growth range / 1.5) x (3 for an uneven cortex),
from measured runs (the homogeneous 20 x 20 slab: 23 s at 8 192 DOFs, 150 s at 32 538, both to
theta = 2.5, and 140 s of CPU at 32 640 DOFs on square cells, docs/accuracy.md; the uneven
T0 = 0.45, A = 0.315 one: 40 to 95 s at 7 980 DOFs, contact and snap-throughs making it about 3
times dearer). It is good to a factor of about 2:
folds, contact and the theta_bifurcation search vary from scene to scene.
"""
import argparse
import os
import re
import subprocess
import sys

if not __package__:  # run as a file: import its folder as the package it is (tools/README.md)
    _folder = os.path.dirname(os.path.realpath(__file__))
    sys.path.insert(0, os.path.dirname(_folder))
    __package__ = os.path.basename(_folder)
from . import gyrify_result as gr  # noqa: E402
from ._require import add_gyrify_option, checkout, pyplot, require  # noqa: E402

h5py, np, yaml = require("h5py", "numpy", "yaml")
plt = pyplot()
from . import plot_run  # noqa: E402
from .study import map_continue, phase_map  # noqa: E402

ROOT = checkout()
PAPER = os.path.join(ROOT, "configs", "paper")


def homogeneous_box(T):
    """The homogeneous scene at thickness T in a box of 40 T (about 7 wavelengths): biquadratic cells
    T wide, two across the cortex (nodes T / 2 apart along x, the lattice of bilinear cells T / 2 wide)."""
    return [f"geometry.thickness.base={T}", f"geometry.width={40 * T:g}", f"geometry.height={40 * T:g}",
            "mesh.cells_x=40"]


# The whole map's measured cost on this 2-core machine (docs/phase_map.md, The cost), one point's
# from 10 s (T0 = 0.5, A = 0) to an hour (T0 = 0.1, A = 0.9 T0).
EXPECTED_MAP_SECONDS = 10 * 3600
MAP_AXES = {"T0": "geometry.thickness.base", "A_over_T0": "A_over_T0"}

FIGURES = {
    "homogeneous_observables": dict(
        text="observables against theta for the homogeneous cortex T = 0.25, L_b = 100 (cluster size: "
             "38 400 DOFs to theta = 2.5)",
        runs=[("T0.25", "homogeneous.yaml", [])], draw="observables"),
    "homogeneous_shapes": dict(
        text="folded shapes at theta = 2.5 of homogeneous cortices T = 0.1 ... 0.5 (boxes of 40 T, dx = T/2)",
        runs=[(f"T{T:.2f}", "homogeneous.yaml", homogeneous_box(T)) for T in (0.1, 0.2, 0.3, 0.4, 0.5)],
        draw="last_shapes"),
    "amplitude_shapes": dict(
        text="shapes at theta = 2.5 for T0 = 0.3 and A = 0, 0.3, 0.6, 0.9 T0 (L_t = L_b = 10)",
        runs=[(f"A{f:.1f}T0", "inhomogeneous.yaml", [f"geometry.thickness.amplitude={0.3 * f:g}"])
              for f in (0.0, 0.3, 0.6, 0.9)],
        draw="last_shapes"),
    "growth_history": dict(
        text="growth history of T0 = 0.45, A = 0.315: shapes at several theta and the observables",
        runs=[("history", "growth_history.yaml", [])], draw="history"),
    "brain_sections": dict(
        text="the three shapes the study compares with brain sections: (T0, A) = (0.189, 0.102), "
             "(0.500, 0.180), (0.367, 0.198)",
        runs=[(f"section{k}", f"brain_section_{k}.yaml", []) for k in (1, 2, 3)], draw="last_shapes"),
    "wavelength": dict(
        text="the homogeneous <lambda> / T three steps past theta_c in a box of 100 T (the slope of <lambda> "
             "against T), refined and extrapolated with its error bar, beside the study's 6.04 T0 and its estimate 5.96 T0",
        sweep="wavelength_refinement.yaml", expected_s=30 * 60, draw="wavelength"),
    "phase_map": dict(
        text="the study's map: theta_c and theta_bifurcation over T0 = 0.1 ... 0.5 and A/T0 = 0 ... 0.9 on "
             "biquadratic meshes of 2, 3 (and 4) cells across, extrapolated with error bars (configs/sweeps/"
             "phase_map_paper*.yaml, docs/phase_map.md); --only T0=V,A_over_T0=V recomputes one point",
        map=True, expected_s=EXPECTED_MAP_SECONDS, draw="phase_map"),
    "plate_modes": dict(
        text="the plate model's critical modes and the modes below the threshold", plate=True, expected_s=30,
        draw="plate"),
}
SWEEPS = os.path.join(ROOT, "configs", "sweeps")


def run_size(scene, sets, args):
    """(DOFs, growth range, uneven) of a run, from gyrify check."""
    cmd = [args.gyrify, "check", os.path.join(PAPER, scene)]
    for s in sets + (args.set or []):
        cmd += ["--set", s]
    text = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
    resolved = yaml.safe_load(text.split("\n# mesh")[0])
    dofs = int(re.search(r"^dofs: (\d+)", text, re.M).group(1))
    growth = resolved["growth"]
    return dofs, growth["stop"] - growth["start"], resolved["geometry"]["thickness"]["amplitude"] > 0


def estimated_seconds(dofs, growth_range, uneven):
    return 150.0 * (dofs / 32538.0) ** 1.35 * (growth_range / 1.5) * (3.0 if uneven else 1.0)


def duration(seconds):
    return f"{seconds:.0f} s" if seconds < 120 else f"{seconds / 60:.0f} min"


def expected_time(name, fig, args):
    """(seconds, 'measured' | 'about', lines per run) of a figure: its stored runs' times, an
    estimate for the others (runs), or the time measured for the figure (sweep, plate)."""
    if "runs" not in fig:
        done = os.path.exists(figure_png(name, args))
        return fig["expected_s"], ("stored, redrawn in seconds" if done else "about"), []
    out = figure_dir(name, args)
    lines, total, measured_all = [], 0.0, True
    for tag, scene, sets in fig["runs"]:
        dofs, growth_range, uneven = run_size(scene, sets, args)
        result = os.path.join(out, f"{tag}.h5")
        if os.path.exists(result):
            with gr.Result(result) as r:
                seconds, how = r.timings().get("total", float("nan")), "measured"
        else:
            seconds, how, measured_all = estimated_seconds(dofs, growth_range, uneven), "estimated", False
        total += seconds
        lines.append(f"    {tag}: configs/paper/{scene} {' '.join('--set ' + s for s in sets)}"
                     f"  [{dofs} DOFs, {how} {duration(seconds)}]")
    return total, ("measured" if measured_all else "about"), lines


def list_figures(args):
    for name, fig in FIGURES.items():
        seconds, how, lines = expected_time(name, fig, args)
        source = f"  [configs/sweeps/{fig['sweep']}]" if "sweep" in fig else ""
        print(f"{name}: {fig['text']}  ({how} {duration(seconds)} on 1 rank){source}")
        if lines:
            print("\n".join(lines))


def figure_dir(name, args):
    """Where a figure's results and picture go: --out, else build/reproduce/FIGURE."""
    return args.out or os.path.join(ROOT, "build", "reproduce", name)


def figure_png(name, args):
    return os.path.join(figure_dir(name, args), f"{name}.png")


def run_sweep(fig, args):
    """Runs (unless --draw-only) and reduces the figure's sweep in args.out; its phase map."""
    sweep = os.path.join(SWEEPS, fig["sweep"])
    if not args.draw_only:
        for cmd in ([args.gyrify, "sweep", "run", sweep, "-j", str(args.ranks), "--quiet"],
                    [args.gyrify, "sweep", "reduce", sweep]):
            print(" ".join(cmd), flush=True)
            code = subprocess.call(cmd, cwd=args.out)
            if code not in (0, gr.exit_code.failed):  # failed points stay NaN in the map
                sys.exit(f"tools/reproduce.py: {' '.join(cmd)} exited with {code}")
    with open(sweep) as f:
        output = yaml.safe_load(f)["output"]
    path = os.path.join(args.out, output, "phase_map.h5")
    return path if os.path.exists(path) else None


def only_point(text):
    """--only T0=V,A_over_T0=V as {axis key: value}."""
    point = {}
    for part in text.split(","):
        name, _, value = part.partition("=")
        if name.strip() not in MAP_AXES or not value:
            raise argparse.ArgumentTypeError(f"--only: expected T0=V,A_over_T0=V, got '{text}'")
        point[MAP_AXES[name.strip()]] = float(value)
    if len(point) != len(MAP_AXES):
        raise argparse.ArgumentTypeError(f"--only: expected T0=V,A_over_T0=V, got '{text}'")
    return point


def run_map_point(args, p_min):
    """--only: the point's runs from scratch in args.out, by the map's own rules (tools/study/
    map_continue.py, with the point's runs in args.out as its ledger and the map's p_min): seed 1
    on k = 2 and 3; seeds 2 and 3 (one point is always the first of its row where the body snaps,
    or does not snap); k = 4 where the map has its order run or the bar asks for it, and 5, 6
    while it does (each sweep again until its rule asks for nothing more)."""
    T0, a = args.only["geometry.thickness.base"], args.only["A_over_T0"]
    specs = {name: map_continue.sweep_file(name) for name in phase_map.SWEEPS}
    if not any(abs(p["geometry.thickness.base"] - T0) < 1e-9 and abs(p["A_over_T0"] - a) < 1e-9
               for p in map_continue.points(specs[phase_map.SWEEPS[0]])):
        sys.exit(f"tools/reproduce.py: the map has no point T0 = {T0:g}, A_over_T0 = {a:g}")
    model = map_continue.cost_model(phase_map.read_ledger(map_continue.LEDGER))

    def run_once(name, spec):
        needed = map_continue.wanted(name, spec, T0, phase_map.collect(args.out, p_min)[0], p_min, a)
        if needed:
            map_continue.announce(name, T0, map_continue.predicted(spec, needed, model, args), False)
            map_continue.run_narrowed(name, spec, needed, T0, args.out, args.ranks, args.gyrify)
        return {map_continue.ledger_key(p) for p in needed}

    for name, spec in specs.items() if not args.draw_only else ():
        map_continue.repeat(lambda: run_once(name, spec))


def run_phase_map(args):
    """Runs (unless --draw-only) the map's sweeps in args.out (with --only, one point's runs); prints
    each point's values with their error bars, beside the map's (docs/data/phase_map.csv); [rows]."""
    p_min = phase_map.map_orders(os.path.join(ROOT, "docs", "data", "phase_map_orders.csv"))
    if args.only:
        run_map_point(args, p_min)
    elif not args.draw_only:
        for name in phase_map.SWEEPS:
            cmd = [args.gyrify, "sweep", "run", os.path.join(SWEEPS, name + ".yaml"), "-j", str(args.ranks), "--quiet"]
            print(" ".join(cmd), flush=True)
            code = subprocess.call(cmd, cwd=args.out)
            if code not in (0, gr.exit_code.failed):
                sys.exit(f"tools/reproduce.py: {' '.join(cmd)} exited with {code}")
    _, _, _, rows = phase_map.collect(args.out, p_min)
    stored = phase_map.stored_map(os.path.join(ROOT, "docs", "data", "phase_map.csv"))
    for row in rows:
        print(f"T0 = {row['T0']:g}, A_over_T0 = {row['A_over_T0']:g} ({row['meshes']} meshes, {row['seeds']} seeds):")
        for name in ("theta_c", "theta_bifurcation"):
            print(f"  {name} = {row[name]:.5f} +- {row[name + '_error']:.5f}")
            ref = stored.get(phase_map.point_key(row["T0"], row["A_over_T0"]))
            if ref:
                inside = abs(row[name] - ref[name]) <= ref[name + "_error"]
                print(f"    docs/data/phase_map.csv: {ref[name]:.5f} +- {ref[name + '_error']:.5f} "
                      f"({'inside' if inside else 'OUTSIDE'} its bar)")
    return rows


def run_all(name, fig, args):
    results = []
    for tag, scene, sets in fig["runs"]:
        out = os.path.join(args.out, f"{tag}.h5")
        results.append((tag, out))
        if os.path.exists(out) or args.draw_only:
            continue
        cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(args.ranks), args.gyrify, "run",
               os.path.join(PAPER, scene), "-o", out]
        for s in sets + (args.set or []):
            cmd += ["--set", s]
        print(" ".join(cmd), flush=True)
        rc = subprocess.call(cmd)
        print(f"{tag}: exit {rc}", flush=True)
    return [(t, p) for t, p in results if os.path.exists(p)]


def draw(name, fig, results, args):
    png = os.path.join(args.out, f"{name}.png")
    if fig["draw"] == "observables":
        with h5py.File(results[0][1], "r") as f:
            plot_run.plot_observables(f, argparse.Namespace(result=results[0][1]), png)
    elif fig["draw"] == "last_shapes":
        figure, axes = plt.subplots(len(results), 1, figsize=(10, 2.4 * len(results)), squeeze=False)
        for ax, (tag, path) in zip(axes[:, 0], results):
            with h5py.File(path, "r") as f:
                plot_run.draw_slab(ax, f, -1)
                ax.set_title(f"{tag}: theta = {f['fields/theta'][-1]:.3f} ({gr.text(f['status'][()])})",
                             fontsize=9)
        figure.tight_layout()
        figure.savefig(png, dpi=120)
    elif fig["draw"] == "history":
        path = results[0][1]
        with h5py.File(path, "r") as f:
            stored = f["fields/theta"][:]
            picks = sorted({int(np.argmin(np.abs(stored - t))) for t in (1.3, 1.5, 1.7, 2.0, 2.5)})
            figure, axes = plt.subplots(len(picks), 1, figsize=(10, 2.4 * len(picks)), squeeze=False)
            for ax, k in zip(axes[:, 0], picks):
                plot_run.draw_slab(ax, f, k)
            figure.suptitle(f"{path} ({gr.text(f['status'][()])})", fontsize=10)
            figure.tight_layout()
            figure.savefig(png, dpi=120)
            plot_run.plot_observables(f, argparse.Namespace(result=path), png.replace(".png", "_observables.png"))
    elif fig["draw"] == "wavelength":
        draw_wavelength(args, png, os.path.join(SWEEPS, fig["sweep"]))
    print(png)


def draw_wavelength(args, png, sweep):
    """<lambda> / T against the cell size per seed, extrapolated with its error bar, beside the
    box's admitted wavelengths, the study's 6.04 T and its estimate 5.96 T (tools/study/wavelength_study.py)."""
    from .study import wavelength_study
    d = wavelength_study.collect(args.out, args.gyrify, sweep)
    wavelength_study.plot(d, png)
    f = wavelength_study.fold_spacing(d)
    if f:
        print(f"fold spacing L_b / folds = ({f[1]:.2f} +- {f[2]:.2f}) T ({', '.join(map(str, f[0]))} folds, {f[3]} runs)")
    c = wavelength_study.slope(d)
    if c:
        print(f"the study's <lambda> extrapolated: ({c[0]:.2f} +- {c[1]:.2f}) T (docs/wavelength.md: not a wavelength "
              "once the fold depths modulate)")


def draw_plate(args, png):
    """tools/plot_stability.py into args.out (its report section in args.out/plate_stability.md)."""
    report = os.path.join(args.out, "plate_stability.md")
    with open(report, "w") as f:
        f.write("<!-- plate:begin -->\n<!-- plate:end -->\n")
    subprocess.run([sys.executable, os.path.join(ROOT, "tools", "plot_stability.py"), "--gyrify", args.gyrify,
                    "--out", args.out, "--report", report], check=True, stdout=subprocess.DEVNULL)
    os.replace(os.path.join(args.out, "img", "plate_critical_modes.png"), png)
    print(png)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("figure", nargs="?", choices=sorted(FIGURES))
    ap.add_argument("--list", action="store_true", help="the figures and their runs")
    ap.add_argument("--out", "--output", dest="out", default=None)
    ap.add_argument("--only", type=only_point, default=None,
                    help="phase_map: the one point T0=V,A_over_T0=V, recomputed from scratch")
    ap.add_argument("--ranks", type=int, default=1)
    ap.add_argument("--set", action="append", help="override for every run (repeatable)")
    add_gyrify_option(ap)
    ap.add_argument("--draw-only", action="store_true", help="draw from the results present")
    args = ap.parse_args()
    if args.list or not args.figure:
        list_figures(args)
        return 0
    fig = FIGURES[args.figure]
    seconds, how, _ = expected_time(args.figure, fig, args)
    expected = (f"{how} {duration(seconds)} on 1 rank" if not args.only else
                "one point of the map, each of its sweeps' runs predicted below from the map's ledger")
    print(f"{args.figure}: {fig['text']}\nexpected run time: {expected}", flush=True)
    args.out = figure_dir(args.figure, args)
    os.makedirs(args.out, exist_ok=True)
    if "plate" in fig:
        draw_plate(args, figure_png(args.figure, args))
        return 0
    if args.only and "map" not in fig:
        ap.error("--only is for the phase_map figure")
    if "map" in fig:
        rows = run_phase_map(args)
        if not args.only and rows:
            phase_map.draw(rows, args.out)
        return 0 if rows else 1
    results = run_sweep(fig, args) if "sweep" in fig else run_all(args.figure, fig, args)
    if not results:
        print("no results to draw", file=sys.stderr)
        return 1
    draw(args.figure, fig, results, args)
    unfinished = [f"{tag} ({status})" for tag, status in run_states(fig, results) if status != gr.status.converged]
    if unfinished:
        print(f"tools/reproduce.py: drawn as far as the runs went; not converged: {', '.join(unfinished)}",
              file=sys.stderr)
        return gr.exit_code.failed
    return 0


def run_states(fig, results):
    """[(tag, /status text)] of a figure's runs ([] for a sweep or the plate model)."""
    if "runs" not in fig:
        return []
    states = []
    for tag, path in results:
        with gr.Result(path) as r:
            states.append((tag, r.status))
    return states


if __name__ == "__main__":
    sys.exit(main())
