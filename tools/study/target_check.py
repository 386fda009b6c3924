#!/usr/bin/python3
"""Checks tools/accuracy.py --target on scenes not used to fit it (docs/accuracy.md).

  tools/study/target_check.py TARGET SCENE.yaml... --model MODEL.json [--model ...] [-o DIR]
                               [--cells 2,3,4,6,8] [--at-cells K] [-j N] [--set KEY=VALUE]...

For each scene: its own refinement study DIR/<scene name> (tools/accuracy.py, which gives its
extrapolated theta_c), the setting the models choose for it (tools/accuracy.py SCENE --model ...,
the class envelope of several) for theta_c to TARGET, a run with that setting, and the cheapest
run of the scene's own study whose theta_c is within TARGET of the extrapolated value. A model
that is the scene's own study's (DIR/<scene name>/model.json) is left out for that scene, so
the models of all check scenes' studies may be given: each scene is then checked against the
others (leave one out).
Prints per scene: target, predicted error, actual error, the chosen run's wall time and that of
the cheapest run of the study meeting the target. --set applies to every run (the studies and
the chosen one), e.g. growth.stop_after_onset=3 when only theta_c is checked.
"""
import argparse
import csv
import math
import os
import re
import subprocess
import sys

if not __package__:  # run as a file: import tools/ as the package it is (tools/README.md)
    _folder = os.path.dirname(os.path.dirname(os.path.realpath(__file__)))
    sys.path.insert(0, os.path.dirname(_folder))
    __package__ = os.path.basename(_folder) + ".study"
from .. import gyrify_result as gr  # noqa: E402
from .._require import add_gyrify_option, require  # noqa: E402
from ..accuracy import study_perturbation  # noqa: E402

require("h5py", "numpy", "yaml")  # for gyrify_result's readers and for tools/accuracy.py, which this runs

ACCURACY = os.path.join(os.path.dirname(os.path.dirname(os.path.realpath(__file__))), "accuracy.py")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("target", type=float)
    ap.add_argument("scenes", nargs="+")
    ap.add_argument("--model", action="append", required=True, help="a stored study's model.json")
    ap.add_argument("-o", "--output", default="target_check")
    ap.add_argument("--cells", default="2,3,4,6,8", help="mesh.cells_across of each scene's own study")
    ap.add_argument("--at-cells", help="mesh of each scene's step and settings sweeps (tools/accuracy.py's default)")
    ap.add_argument("-j", "--jobs", default="1")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    add_gyrify_option(ap)
    args = ap.parse_args()
    print("| scene | chosen cells_across, step | target | predicted | actual | chosen run [s] | "
          "cheapest study run meeting it [s] | cost ratio |")
    print("|---|---|---|---|---|---|---|---|")
    worst = 0
    for scene in args.scenes:
        name = os.path.splitext(os.path.basename(scene))[0]
        study = os.path.join(os.path.abspath(args.output), name)
        own = os.path.join(study, "model.json")
        models = sum((["--model", m] for m in args.model if os.path.abspath(m) != own), [])
        chosen = subprocess.run([sys.executable, ACCURACY, scene, *models, "--target", f"theta_c={args.target}",
                                 "--gyrify", args.gyrify], capture_output=True, text=True).stdout
        m = re.search(r"--set mesh.order=(\d) --set mesh.cells_x=0 --set mesh.cells_across=(\d+) "
                      r"--set growth.step=([0-9.e-]+)", chosen)
        predicted = re.search(r"theta_c: predicted error ([0-9.e-]+)", chosen)
        if not m:  # no setting is predicted to meet the target: nothing to check, a failed check
            print(f"| {name} | none predicted to meet it | {args.target} | | | | | |")
            worst = 1
            continue
        order, k, step = m.groups()
        at_cells = ["--at-cells", args.at_cells] if args.at_cells else []
        sets = sum((["--set", kv] for kv in args.set), [])
        subprocess.run([sys.executable, ACCURACY, scene, "-o", study, "--cells", args.cells, "-j", args.jobs,
                        "--gyrify", args.gyrify] + at_cells + sets, check=True, capture_output=True)
        v_inf = gr.PhaseMap(os.path.join(study, "mesh", "phase_map.h5")).extrapolated["theta_c"][0, 0]
        result = os.path.join(study, "chosen.h5")
        if os.path.exists(result):
            os.remove(result)
        perturbation = [a for key, value in study_perturbation().items() for a in ("--set", f"{key}={value}")]
        subprocess.run([args.gyrify, "run", scene, "-o", result, "--quiet"] + perturbation + [
                        "--set", f"mesh.order={order}", "--set", "mesh.cells_x=0", "--set", f"mesh.cells_across={k}",
                        "--set", f"growth.step={step}",
                        "--set", "output.fields_every=0"] + sets,
                       check=True)
        with gr.Result(result) as r:
            actual, wall = abs(r.theta_c - v_inf), r.timings()["total"]
        with open(os.path.join(study, "accuracy.csv")) as f:
            meeting = [float(row["wall_s"]) for row in csv.DictReader(f)
                       if math.isfinite(float(row["theta_c"])) and abs(float(row["theta_c"]) - v_inf) <= args.target]
        cheapest = min(meeting) if meeting else math.nan
        print(f"| {name} | {k}, {step} | {args.target} | {predicted.group(1)} | {actual:.4f} | {wall:.2f} | "
              f"{cheapest:.2f} | {wall / cheapest:.2f} |")
        worst = max(worst, 0 if actual <= args.target else 1)
    return worst


if __name__ == "__main__":
    sys.exit(main())
