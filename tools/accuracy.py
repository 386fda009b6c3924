#!/usr/bin/python3
"""What accuracy costs in time, for one scene (docs/accuracy.md).

  tools/accuracy.py SCENE.yaml [-o DIR] [--cells 2,3,4,6,8] [--at-cells K] [--steps 0.02,0.01,0.005]
                    [--newton 1e-6,1e-10] [--krylov 1e-4,1e-8] [--contact 0.25] [-j N]
                    [--set KEY=VALUE]... [--target QUANTITY=ERROR]...
  tools/accuracy.py [SCENE.yaml] --model DIR/model.json [--model ...] --target QUANTITY=ERROR...

Runs the scene as three sweeps (gyrify sweep run; a rerun skips the points that are done), all
with the study's perturbation (effects.noise of configs/paper/inhomogeneous.yaml: band-limited,
the same field on every mesh, at an amplitude under which theta_c does not depend on it,
docs/perturbation.md) unless --set says otherwise:
  DIR/mesh.yaml      one point per mesh.cells_across (--cells: square cells, k of them across the
                     thinnest cortex, so that every mesh refines both directions; mesh.level
                     refines the columns alone until they are narrower than T0 / gray_cells);
  DIR/step.yaml      at one mesh (--at-cells, default the middle one), one per growth.step;
  DIR/settings.yaml  at that mesh, each point changing one setting from its default: the Newton
                     and Krylov tolerances and the contact distance.
`gyrify sweep reduce` extrapolates every quantity of the first two to the refined mesh and to the
vanishing step (jobs/Extrapolation.hpp: value, error estimate, observed order, method).

Writes DIR/accuracy.csv and DIR/accuracy.md (per quantity the extrapolated value, its error and
order; per run its settings, each quantity with its error against the extrapolated value, wall
and CPU time, peak memory, DOFs, Newton and Krylov totals), DIR/pareto_<quantity>.png (error
against wall time, the Pareto front drawn) and DIR/model.json (the fitted models).

Error model of a setting (k, step): C k^-p + D step^q + S + E, with C, p from the mesh
sweep (p its observed order, or 1 where it fell back to the linear rule), D, q likewise from the
step sweep, S the largest change any tolerance or contact setting made, E the errors of the two
extrapolations themselves; a quantity without a model (a run did not reach it) is promised
nothing. Quantities at the last step (wavelength, thickness_ratio, folds) compare like with like
only when every run ends at growth.stop (no growth.stop_after_onset). Cost model: wall =
W (cells / cells_W)^a (step_W / step)^b, W the run at the settings mesh, a and b fitted to the
runs. --target QUANTITY=ERROR prints the cheapest (k, step), k up to twice the study's finest and
the step one of those the step sweep measured, predicted to meet every target, with the
predicted error and time, and the --set line for gyrify run; --model reuses a stored study's
models and runs nothing: for SCENE, if given (a scene of the same class), with its own cell
counts (the mesh error depends on the cells across the thinnest cortex alone, by scale
invariance, so the mesh term carries over; docs/accuracy.md shows how far that holds). Several
--model of one element order make a class model: at every (k, step) it predicts the largest
error and the longest time of its members. A model knows the element order (mesh.order) its
study ran at (--set mesh.order=2 for the biquadratic elements): given models of both orders,
--target picks the cheapest (order, k, step) that meets every target.

Quantities: theta_c, theta_bifurcation, wavelength, thickness_ratio, folds (docs/phase_map.md).
Exit status: 0, or 1 when no setting is predicted to meet the targets.
"""
import argparse
import csv
import json
import math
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

np, yaml, _ = require("numpy", "yaml", "h5py")

QUANTITIES = gr.phase_map.quantities
# The settings the study varies besides the mesh and their scene keys (defaults: configs/README.md).
SETTING_KEYS = {"step": "growth.step", "newton": "solver.newton.abs_tolerance",
                "krylov": "solver.linear.tolerance", "contact": "effects.contact.distance"}
METHOD_NAMES = {gr.extrapolation_method.none: "none", gr.extrapolation_method.richardson: "richardson",
                gr.extrapolation_method.linear: "linear"}


def numbers(text):
    return [float(v) for v in text.split(",") if v]


def integers(text):
    return [int(v) for v in text.split(",") if v]


def parse_args(argv):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scene", nargs="?")
    ap.add_argument("-o", "--output", help="study folder (default accuracy/<scene name>)")
    ap.add_argument("--cells", type=integers, default=[2, 3, 4, 6, 8],
                    help="mesh.cells_across of the mesh sweep: square cells across the thinnest cortex (default 2,3,4,6,8)")
    ap.add_argument("--at-cells", type=int, help="mesh.cells_across of the step and settings sweeps (default: the middle one)")
    ap.add_argument("--steps", type=numbers, default=[0.02, 0.01, 0.005], help="growth increments (default 0.02,0.01,0.005)")
    ap.add_argument("--newton", type=numbers, default=[1e-6, 1e-10], help="Newton tolerances besides the default")
    ap.add_argument("--krylov", type=numbers, default=[1e-4, 1e-8], help="Krylov tolerances besides the default")
    ap.add_argument("--contact", type=numbers, default=[0.25], help="contact distances besides the default")
    ap.add_argument("-j", "--jobs", type=int, default=1, help="points at once (default 1)")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="for every point")
    ap.add_argument("--target", action="append", default=[], metavar="QUANTITY=ERROR")
    ap.add_argument("--model", action="append", default=[],
                    help="a stored study's model.json: predict from it, run nothing (several: the class envelope)")
    add_gyrify_option(ap)
    args = ap.parse_args(argv)
    args.cells = sorted(set(args.cells))
    if not args.model and (args.scene is None or len(args.cells) < 3 or len(args.steps) < 3):
        ap.error("a scene and at least three meshes and three steps are needed (an order needs three values)")
    if args.cells[0] < 2:
        ap.error("--cells: at least 2 cells across the cortex")
    args.at_cells = args.at_cells or args.cells[len(args.cells) // 2]
    args.targets = {}
    for t in args.target:
        q, _, e = t.partition("=")
        if q not in QUANTITIES or not e:
            ap.error(f"--target {t}: expected QUANTITY=ERROR with QUANTITY one of {', '.join(QUANTITIES)}")
        args.targets[q] = float(e)
    if args.model and not args.targets:
        ap.error("--model needs --target")
    if not args.model:
        args.output = os.path.abspath(args.output or os.path.join("accuracy", os.path.splitext(os.path.basename(args.scene))[0]))
    return args


# ---------------------------------------------------------------- the sweeps

def sweep_text(scene, overrides, axes, output, combine="product"):
    lines = [f"scene: {json.dumps(os.path.abspath(scene))}", "set:"]
    lines += [f"  {k}: {v}" for k, v in overrides.items()]  # YAML as --set takes it (a flow list too)
    lines.append("axes:")
    lines += [f"  - {{key: {k}, values: [{', '.join(repr(v) for v in values)}]}}" for k, values in axes]
    lines += [f"combine: {combine}", f"output: {json.dumps(output)}"]
    return "\n".join(lines) + "\n"


def study_perturbation():
    """The --set lines of the study's perturbation, as its scene gives it."""
    with open(os.path.join(checkout(), "configs", "paper", "inhomogeneous.yaml")) as f:
        noise = yaml.safe_load(f)["effects"]["noise"]
    return {f"effects.noise.{key}": noise[key] for key in ("kind", "amplitude")}


def write_sweeps(args, defaults):
    """The three sweep files; returns {name: path}."""
    os.makedirs(args.output, exist_ok=True)
    base = dict(study_perturbation(), **{"output.fields_every": 0, "mesh.cells_x": 0})
    base.update(s.partition("=")[::2] for s in args.set)
    at_mesh = dict(base, **{"mesh.cells_across": args.at_cells})
    # settings: one point per changed value, every other axis at the scene's value (zip)
    changes = [("newton", v) for v in args.newton] + [("krylov", v) for v in args.krylov] + \
              [("contact", v) for v in args.contact]
    settings_axes = [(SETTING_KEYS[name], [v if n == name else defaults[name] for n, v in changes])
                     for name in ("newton", "krylov", "contact")]
    sweeps = {"mesh": (base, [("mesh.cells_across", args.cells)], "product"),
              "step": (at_mesh, [("growth.step", args.steps)], "product"),
              "settings": (at_mesh, settings_axes, "zip")}
    paths = {}
    for name, (overrides, axes, combine) in sweeps.items():
        paths[name] = os.path.join(args.output, name + ".yaml")
        with open(paths[name], "w") as f:
            f.write(sweep_text(args.scene, overrides, axes, os.path.join(args.output, name), combine))
    return paths


def checked_scene(args, *extra):
    """(the resolved scene, its mesh's cell count) from gyrify check, with --set and `extra`."""
    cmd = [args.gyrify, "check", args.scene] + sum((["--set", s] for s in args.set + list(extra)), [])
    out = subprocess.run(cmd, capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit(f"tools/accuracy.py: {' '.join(cmd)}: {out.stderr.strip() or out.stdout.strip()}")
    text, mesh = out.stdout.split("# mesh")[:2]
    scene = yaml.safe_load("\n".join(line for line in text.splitlines() if not line.startswith("#")))
    return scene, int(re.search(r"cells: (\d+)", mesh).group(1))


def scene_values(args):
    """The scene's own values (with --set) of the varied settings."""
    scene = checked_scene(args)[0]
    return dict({name: lookup(scene, key) for name, key in SETTING_KEYS.items()}, order=lookup(scene, "mesh.order"))


def candidates(models):
    """The meshes --target chooses from: k from the studies' coarsest to twice their finest."""
    study_k = sum((m["study_k"] for m in models), [])
    return list(range(min(study_k), 2 * max(study_k) + 1))


def adapt(models, args):
    """Stored studies' models for another scene of their class: by scale invariance (lengths in
    units of the thinnest cortex) the mesh error depends on k alone, so only the scene's own cell
    counts enter, through the cost."""
    cells_of = {str(k): checked_scene(args, "mesh.cells_x=0", f"mesh.cells_across={k}")[1] for k in candidates(models)}
    return [dict(m, cells_of=cells_of) for m in models]


def lookup(tree, dotted):
    for k in dotted.split("."):
        tree = tree[k]
    return tree


def gyrify(args, *words):
    """Runs a gyrify command; a sweep whose points partly failed (exit 3) goes on, with NaN there."""
    cmd = [args.gyrify, *words]
    print("$", " ".join(cmd), flush=True)
    code = subprocess.run(cmd).returncode
    if code == gr.exit_code.failed and words[:2] == ("sweep", "run"):
        print(f"tools/accuracy.py: some points of {words[2]} failed; they count as NaN (gyrify sweep status)")
    elif code != 0:
        sys.exit(f"tools/accuracy.py: {' '.join(cmd)} exited with {code}")


# ---------------------------------------------------------------- reading

def sweep_results(folder):
    """(scene file, result file) of every point of a sweep."""
    with open(os.path.join(folder, "manifest.yaml")) as f:
        return [(os.path.join(folder, p["scene"]), os.path.join(folder, p["result"])) for p in yaml.safe_load(f)["points"]]


def run_row(scene_path, path, study):
    """One run: its settings, its quantities (as gyrify sweep reduce takes them: jobs/PhaseMap.cpp)
    and what it cost; NaN where the run did not finish."""
    if not os.path.exists(path):
        with open(scene_path) as f:
            scene = yaml.safe_load(f)
        row = {k: math.nan for k in ("cells", "dofs", "wall_s", "cpu_s", "peak_MB", "newton_iterations",
                                     "krylov_iterations") + tuple(QUANTITIES)}
        row.update({"study": study, "k": scene["mesh"]["cells_across"], "status": "missing"})
        row.update({name: lookup(scene, key) for name, key in SETTING_KEYS.items()})
        return row
    with gr.Result(path) as r:
        scene = yaml.safe_load(r.scene.split("\n", 1)[1])

        def last(name):  # at growth.stop only: a run that failed on the way has no final state
            s = r.steps(name)
            return float(s[-1]) if len(s) and gr.run_status(r.status) == gr.status.converged else math.nan

        row = {"study": study, "k": scene["mesh"]["cells_across"], "status": r.status,
               "cells": int(r.file[gr.dataset.mesh_cells].shape[0]),
               "dofs": 2 * int(np.count_nonzero(r.mesh()[0][:, 1] > 0.0)),  # the bottom row is clamped
               "theta_c": r.theta_c, "theta_bifurcation": r.theta_bifurcation,
               "wavelength": last(gr.step.mean_wavelength),
               "thickness_ratio": float(np.float64(last(gr.step.sulcal_thickness)) / last(gr.step.gyral_thickness)),
               "folds": last(gr.step.folds),
               "wall_s": r.timings().get("total", math.nan),
               "cpu_s": float(r.attr(gr.attribute.cpu_seconds, math.nan)),
               "peak_MB": float(r.attr(gr.attribute.peak_memory_bytes, math.nan)) / 1e6,
               "newton_iterations": int(np.sum(r.steps(gr.step.newton_iterations))),
               "krylov_iterations": int(np.sum(r.steps(gr.step.linear_iterations)))}
        row.update({name: lookup(scene, key) for name, key in SETTING_KEYS.items()})
    return row


def extrapolation(sweep_folder):
    """Per quantity: extrapolated value, error, order, method."""
    pm = gr.PhaseMap(os.path.join(sweep_folder, "phase_map.h5"))
    return {q: {"value": float(pm.extrapolated[q][0, 0]), "error": float(pm.error[q][0, 0]),
                "order": float(pm.order[q][0, 0]), "method": METHOD_NAMES.get(int(pm.method[q][0, 0]), "?")}
            for q in QUANTITIES}


# ---------------------------------------------------------------- models

def power_fit(x, y):
    """(K, a) of y = K x^a by least squares in log-log, or None with fewer than two positive points."""
    pts = [(a, b) for a, b in zip(x, y) if a > 0 and b > 0 and math.isfinite(a) and math.isfinite(b)]
    if len(pts) < 2:
        return None
    a, logk = np.polyfit(np.log([p[0] for p in pts]), np.log([p[1] for p in pts]), 1)
    return [float(math.exp(logk)), float(a)]


def error_term(ref, finest_h, finest_value):
    """[C, p] of C h^p through the finest value and the extrapolated one (p = 1 when linear); h is
    1 / k for the mesh (the cell size in units of the thinnest cortex), the increment for the step."""
    p = ref["order"] if ref["method"] == "richardson" else 1.0
    if not (math.isfinite(ref["value"]) and math.isfinite(finest_value)):
        return None
    return [abs(finest_value - ref["value"]) / finest_h ** p, p]


def fit_model(rows, mesh_ref, step_ref, at_cells, defaults):
    mesh = sorted((r for r in rows if r["study"] == "mesh"), key=lambda r: r["k"])
    steps = sorted((r for r in rows if r["study"] == "step"), key=lambda r: -r["step"])
    base = next(r for r in steps if r["step"] == defaults["step"]) if any(
        r["step"] == defaults["step"] for r in steps) else steps[-1]
    # --target chooses among the measured increments only: beyond them the step term does not hold
    # (at 0.04 a homogeneous cortex passes its snap within one step; theta_c moved by up to 0.02).
    model = {"order": int(defaults["order"]), "at_cells": at_cells, "base_step": base["step"], "steps": sorted(r["step"] for r in steps), "quantities": {},
             "study_k": [r["k"] for r in mesh], "cells_of": {str(r["k"]): r["cells"] for r in mesh},
             "cost": {"wall": base["wall_s"], "cells": base["cells"], "step": base["step"],
                      "cells_exponent": (power_fit([r["cells"] for r in mesh[-3:]], [r["wall_s"] for r in mesh[-3:]])
                                         or [0, 1])[1],
                      "step_exponent": (power_fit([1 / r["step"] for r in steps], [r["wall_s"] for r in steps])
                                        or [0, 1])[1]}}
    for q in QUANTITIES:
        settings_effect = max([abs(r[q] - base[q]) for r in rows if r["study"] == "settings" and math.isfinite(r[q])]
                              or [0.0])
        model["quantities"][q] = {
            "extrapolated": mesh_ref[q]["value"], "error": mesh_ref[q]["error"], "step_error": step_ref[q]["error"],
            "mesh": error_term(mesh_ref[q], 1.0 / mesh[-1]["k"], mesh[-1][q]),
            "step": error_term(step_ref[q], steps[-1]["step"], steps[-1][q]),
            "settings_effect": settings_effect if math.isfinite(settings_effect) else 0.0}
    return model


def cells_of(model, k):
    """The cells of mesh k: known (the study, or gyrify check), else scaled as k^2 from the
    nearest known one (square cells refine both directions)."""
    if str(k) in model["cells_of"]:
        return model["cells_of"][str(k)]
    known = min((int(j) for j in model["cells_of"]), key=lambda j: abs(j - k))
    return model["cells_of"][str(known)] * (k / known) ** 2


def predict(model, k, step):
    """(predicted error per quantity, predicted wall seconds on one rank) at (k, step)."""
    h, cells = 1.0 / k, cells_of(model, k)
    errors = {}
    for q, m in model["quantities"].items():
        # Without a model of a term (a quantity some run did not reach) nothing is promised.
        if not (m["mesh"] and m["step"] and math.isfinite(m["error"]) and math.isfinite(m["step_error"])):
            errors[q] = math.inf
            continue
        errors[q] = (m["error"] + m["step_error"] + m["settings_effect"] + m["mesh"][0] * h ** m["mesh"][1]
                     + m["step"][0] * step ** m["step"][1])
    c = model["cost"]
    wall = c["wall"] * (cells / c["cells"]) ** c["cells_exponent"] * (c["step"] / step) ** c["step_exponent"]
    return errors, wall


def predict_class(models, k, step):
    """The class envelope: per quantity the largest predicted error of the members, and the
    longest predicted time."""
    predictions = [predict(m, k, step) for m in models]
    return ({q: max(p[0][q] for p in predictions) for q in predictions[0][0]}, max(p[1] for p in predictions))


def element_order(model):
    return model.get("order", 1)  # models of studies before mesh.order ran at order 1


def choose(models, targets):
    """The cheapest (order, k, step, errors, wall) predicted to meet the targets, each order's
    models making one class."""
    best = None
    for order in sorted({element_order(m) for m in models}):
        group = [m for m in models if element_order(m) == order]
        steps = sorted(set.intersection(*(set(m["steps"]) for m in group)))
        for k in candidates(group):
            for step in steps:
                errors, wall = predict_class(group, k, step)
                if all(errors[q] <= t for q, t in targets.items()) and (best is None or wall < best[4]):
                    best = (order, k, step, errors, wall)
    return best


def print_choice(models, targets):
    best = choose(models, targets)
    wanted = ", ".join(f"{q} to {t:g}" for q, t in targets.items())
    if best is None:
        print(f"no setting up to twice the study's finest mesh is predicted to give {wanted}")
        return 1
    order, k, step, errors, wall = best
    print(f"cheapest settings predicted to give {wanted}: mesh.order {order}, mesh.cells_across {k}, "
          f"growth.step {step:g}")
    for q in targets:
        print(f"  {q}: predicted error {errors[q]:.3g} (target {targets[q]:g})")
    print(f"  predicted wall time: {wall:.3g} s on 1 rank")
    perturbation = " ".join(f"--set {key}={value}" for key, value in study_perturbation().items())
    print(f"  {perturbation} --set mesh.order={order} --set mesh.cells_x=0 --set mesh.cells_across={k} "
          f"--set growth.step={step:g}")
    return 0


# ---------------------------------------------------------------- output

def pareto(points):
    """The (time, error) points no other point beats in both, by time."""
    front, best = [], math.inf
    for t, e in sorted(p for p in points if math.isfinite(p[0]) and math.isfinite(p[1])):
        if e < best:
            front.append((t, e))
            best = e
    return front


COLUMNS = ["study", "k", "cells", "dofs", "step", "newton", "krylov", "contact"]
COSTS = ["wall_s", "cpu_s", "peak_MB", "newton_iterations", "krylov_iterations", "status"]


def write_tables(output, scene, rows, ref):
    with open(os.path.join(output, "accuracy.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(COLUMNS + sum(([q, q + "_error"] for q in QUANTITIES), []) + COSTS)
        for r in rows:
            w.writerow([r[c] for c in COLUMNS] + sum(([r[q], abs(r[q] - ref[q]["value"])] for q in QUANTITIES), [])
                       + [r[c] for c in COSTS])
    with open(os.path.join(output, "accuracy.md"), "w") as f:
        f.write(f"# Accuracy of {scene}\n\nExtrapolated to the refined mesh (gyrify sweep reduce):\n\n")
        f.write("| quantity | extrapolated | error | order | method |\n|---|---|---|---|---|\n")
        for q in QUANTITIES:
            f.write(f"| {q} | {ref[q]['value']:.6g} | {ref[q]['error']:.2g} | {ref[q]['order']:.3g} | {ref[q]['method']} |\n")
        f.write("\nEvery run, each quantity with its distance from the extrapolated value:\n\n| "
                + " | ".join(COLUMNS + list(QUANTITIES) + COSTS[:-1]) + " |\n|" + "---|" * (len(COLUMNS) + len(QUANTITIES) + len(COSTS) - 1) + "\n")
        for r in rows:
            cells = [str(r[c]) for c in COLUMNS] + [f"{r[q]:.5g} ({abs(r[q] - ref[q]['value']):.2g})" for q in QUANTITIES]
            cells += [f"{r['wall_s']:.1f}", f"{r['cpu_s']:.1f}", f"{r['peak_MB']:.0f}", str(r["newton_iterations"]),
                      str(r["krylov_iterations"])]
            f.write("| " + " | ".join(cells) + " |\n")


def plot_pareto(output, rows, ref):
    plt = pyplot()
    for q in QUANTITIES:
        pts = [(r["wall_s"], abs(r[q] - ref[q]["value"])) for r in rows]
        if not any(math.isfinite(e) and e > 0 for _, e in pts):
            continue
        fig, ax = plt.subplots(figsize=(5.5, 4))
        for study, marker in (("mesh", "o"), ("step", "^"), ("settings", "s")):
            sel = [(r["wall_s"], abs(r[q] - ref[q]["value"])) for r in rows if r["study"] == study]
            ax.scatter([p[0] for p in sel], [p[1] for p in sel], marker=marker, label=f"{study} runs")
        front = pareto(pts)
        ax.plot([p[0] for p in front], [p[1] for p in front], "k--", lw=1, label="Pareto front")
        if math.isfinite(ref[q]["error"]) and ref[q]["error"] > 0:
            ax.axhline(ref[q]["error"], color="gray", lw=0.8, label="error of the extrapolation")
        ax.set(xscale="log", yscale="log", xlabel="wall time [s], 1 rank", ylabel=f"|{q} - extrapolated|")
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(os.path.join(output, f"pareto_{q}.png"), dpi=120)
        plt.close(fig)


def main(argv=None):
    args = parse_args(argv)
    if not args.model:
        require("matplotlib")  # for the pictures at the end of the study, checked before it runs
    if args.model:
        models = []
        for path in args.model:
            with open(path) as f:
                models.append(json.load(f))
            if "study_k" not in models[-1]:
                sys.exit(f"tools/accuracy.py: {path} was written by an older tools/accuracy.py; rerun its study "
                         "(the points that are done are not run again)")
        return print_choice(adapt(models, args) if args.scene else models, args.targets)
    defaults = scene_values(args)
    sweeps = write_sweeps(args, defaults)
    for name in ("mesh", "step", "settings"):
        gyrify(args, "sweep", "run", sweeps[name], "-j", str(args.jobs), "--quiet")
    for name in ("mesh", "step"):
        gyrify(args, "sweep", "reduce", sweeps[name])
    mesh_ref = extrapolation(os.path.join(args.output, "mesh"))
    step_ref = extrapolation(os.path.join(args.output, "step"))
    rows = [run_row(scene, result, name) for name in ("mesh", "step", "settings")
            for scene, result in sweep_results(os.path.join(args.output, name))]
    model = fit_model(rows, mesh_ref, step_ref, args.at_cells, defaults)
    with open(os.path.join(args.output, "model.json"), "w") as f:
        json.dump(model, f, indent=1)
    write_tables(args.output, args.scene, rows, mesh_ref)
    plot_pareto(args.output, rows, mesh_ref)
    print(f"tools/accuracy.py: {args.output}/accuracy.md, accuracy.csv, pareto_*.png, model.json")
    return print_choice([model], args.targets) if args.targets else 0


if __name__ == "__main__":
    sys.exit(main())
