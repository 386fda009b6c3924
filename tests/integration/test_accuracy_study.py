#!/usr/bin/env python3
"""A tiny refinement study through tools/accuracy.py (docs/accuracy.md), checked against itself:
  - theta_c's distance from the extrapolated value falls at every refinement;
  - the order gyrify sweep reduce reports is within 0.5 of the order fitted to all five meshes
    (least squares of log |theta_c - extrapolated| against log h);
  - --target theta_c=0.04 picks a setting, and a run with it meets the target (its theta_c is
    within 0.04 of the extrapolated value), and the stored model (--model, alone and adapted to
    the same scene) picks the same.
Usage: test_accuracy_study.py GYRIFY WORK_DIR
"""
import json
import math
import os
import re
import subprocess
import sys

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "tools"))
import gyrify_result as gr  # noqa: E402

# A 2 x 2 slab with a cortex of T0 = 0.2, A = 0.1: folds at theta ~ 1.25, 5 meshes of 640 to 6720 cells
# (2 to 8 square cells across the thinnest cortex).
SCENE = os.path.join(ROOT, "configs", "accuracy", "tiny_fit.yaml")
TARGET = 0.04


def main(gyrify, work):
    os.makedirs(work, exist_ok=True)
    scene = SCENE
    out = os.path.join(work, "study")
    tool = [sys.executable, os.path.join(ROOT, "tools", "accuracy.py"), "--gyrify", gyrify]
    run = subprocess.run(tool + [scene, "-o", out, "--cells", "2,3,4,6,8", "-j", "2", "--target", f"theta_c={TARGET}"],
                         capture_output=True, text=True)
    assert run.returncode == 0, run.stdout + run.stderr
    problems = []

    pm = gr.PhaseMap(os.path.join(out, "mesh", "phase_map.h5"))
    v_inf = float(pm.extrapolated["theta_c"][0, 0])
    order = float(pm.order["theta_c"][0, 0])
    values, h = pm.by_resolution["theta_c"][:, 0, 0], pm.h[:, 0, 0]
    errors = np.abs(values - v_inf)
    print("theta_c per mesh:", values, "extrapolated:", v_inf, "order:", order)
    if int(pm.method["theta_c"][0, 0]) != gr.extrapolation_method.richardson:
        problems.append("theta_c was not extrapolated by Richardson")
    if not all(errors[k + 1] < errors[k] for k in range(len(errors) - 1)):
        problems.append(f"the error does not fall at every refinement: {errors}")
    fitted = np.polyfit(np.log(h), np.log(errors), 1)[0]
    print("fitted order:", fitted)
    if not abs(fitted - order) <= 0.5:
        problems.append(f"reported order {order:.3f} is not within 0.5 of the fitted {fitted:.3f}")

    # the printed --set line: the study's perturbation, the mesh and the step
    chosen = re.search(r"^ *(--set .*--set mesh.cells_across=(\d+) --set growth.step=([0-9.e-]+))$", run.stdout, re.M)
    if not chosen:
        problems.append("--target printed no setting:\n" + run.stdout)
    else:
        k, step = chosen.group(2, 3)
        result = os.path.join(work, "chosen.h5")
        if os.path.exists(result):
            os.remove(result)
        check = subprocess.run([gyrify, "run", scene, "-o", result, "--quiet", "--set", "output.fields_every=0"] +
                               chosen.group(1).split(), capture_output=True, text=True)
        assert check.returncode == 0, check.stderr
        with gr.Result(result) as r:
            actual = abs(r.theta_c - v_inf)
        print(f"--target theta_c={TARGET}: cells_across {k}, step {step}: actual error {actual:.4f}")
        if not actual <= TARGET:
            problems.append(f"the chosen setting misses the target: error {actual:.4f} > {TARGET}")
        for scene_arg in ([], [scene]):  # the stored model alone, and adapted to the same scene
            again = subprocess.run(tool + scene_arg + ["--model", os.path.join(out, "model.json"), "--target",
                                                       f"theta_c={TARGET}"], capture_output=True, text=True)
            if chosen.group(1) not in again.stdout:
                problems.append("--model chose differently:\n" + again.stdout + again.stderr)
    with open(os.path.join(out, "model.json")) as f:
        json.load(f)
    for p in problems:
        print("FAIL:", p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
