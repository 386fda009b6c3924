#!/usr/bin/python3
"""tools/study/map_continue.py: the map's points, those its ledger lacks, and the narrowed copy of a
sweep that runs exactly those (read back by `gyrify sweep expand --dry-run`).

  test_map_continue.py GYRIFY
"""
import os
import re
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__))))
sys.path.insert(0, ROOT)
from tools.study import map_continue as mc  # noqa: E402
from tools.study import phase_map as pm  # noqa: E402

FAILURES = []


def check(condition, what):
    if not condition:
        FAILURES.append(what)
        print("FAIL:", what)


def test_the_map_has_its_runs():
    counts = {name: len(mc.points(mc.sweep_file(name))) for name in pm.SWEEPS}
    # 9 T0 x 10 A/T0 x (seed 1: k = 2, 3 | seeds 2, 3: k = 2 | seed 1: k = 4, 5, 6) and 3 T0 x 4 A/T0 at k = 4
    check(counts == {"phase_map_paper": 180, "phase_map_paper_seeds": 180, "phase_map_paper_order": 12,
                     "phase_map_paper_refine": 270},
          f"runs per sweep {counts}")


def test_missing_points(gyrify):
    spec = mc.sweep_file("phase_map_paper")
    row = [p for p in mc.points(spec) if abs(p["geometry.thickness.base"] - 0.25) < 1e-9]
    check(len(row) == 20, f"row T0 = 0.25 has {len(row)} runs, 20 expected")
    done = {mc.ledger_key(p) for p in row[3:]}  # a ledger holding all of the row but its first three runs
    left = mc.missing(spec, 0.25, done)
    check(left == row[:3], f"missing {left}, expected {row[:3]}")
    with tempfile.TemporaryDirectory() as folder:
        path = mc.narrowed("phase_map_paper", spec, left, 0.25, folder)
        out = subprocess.run([gyrify, "sweep", "expand", path, "--dry-run"], cwd=folder, capture_output=True,
                             text=True)
        check(out.returncode == 0, f"gyrify sweep expand: {out.returncode} {out.stderr}")
        listed = re.findall(r"^\s+\d+\s+[0-9a-f]{16}\s+(.*)$", out.stdout, re.M)
        expected = [", ".join(f"{k}={v:g}" for k, v in p.items()) for p in left]
        got = [", ".join(f"{k}={float(v):g}" for k, v in (kv.split("=") for kv in line.split(", "))) for line in listed]
        check(sorted(got) == sorted(expected), f"the narrowed sweep runs {got}, expected {expected}")
        # The same runs asked for again resume in the same folder; other runs of the row get their own.
        check(mc.narrowed("phase_map_paper", spec, list(reversed(left)), 0.25, folder) == path,
              "the same runs are narrowed into the same file")
        other = mc.narrowed("phase_map_paper", spec, left[:2], 0.25, folder)
        with open(path) as f, open(other) as g:
            outputs = {mc.yaml.safe_load(f)["output"], mc.yaml.safe_load(g)["output"]}
        check(other != path and len(outputs) == 2, f"other runs of the row get their own folder: {outputs}")


def test_seeds_where_they_can_move_theta_c():
    # Row T0 = 0.25 of seed 1 on k = 2, 3: theta_c's bracket meets theta_bifurcation's from
    # A/T0 = 0.4 on (the body snaps at the end of its unfolded branch), not below.
    ledger = []
    for i in range(10):
        for k in (2, 3):
            c = 1.3 - 0.02 * i
            b = c - (0.0 if i >= 4 else 0.01)
            ledger.append(dict(T0=0.25, A_over_T0=i / 10, seed=1, k=k, theta_c=c, theta_c_low=c - 1e-4,
                               theta_c_high=c + 1e-4, theta_bifurcation=b, theta_bifurcation_low=b - 1e-5,
                               theta_bifurcation_high=b + 1e-5))
    needed = mc.wanted("phase_map_paper_seeds", mc.sweep_file("phase_map_paper_seeds"), 0.25, ledger)
    got = sorted((p["A_over_T0"], p["effects.noise.seed"]) for p in needed)
    expected = [(i / 10, s) for i in range(5) for s in (2, 3)]
    check(got == expected, f"seeds at {got}, expected {expected}")
    check(mc.wanted("phase_map_paper", mc.sweep_file("phase_map_paper"), 0.25, ledger) == [],
          "the row's seed-1 runs are done")


def test_refinement_where_a_bar_exceeds_its_target():
    # Row T0 = 0.25, every point snapping at its limit point (no seeds needed), seed 1 on k = 2, 3:
    # theta_bifurcation moves by 0.02 between the meshes at A/T0 = 0.1 (its bar, about 0.006 at
    # p_min 4, exceeds 0.002) and by 2e-4 elsewhere (bars near 1e-4).
    ledger = []
    for i in range(10):
        for k in (2, 3):
            c = 1.3 - 0.02 * i + (0.02 if i == 1 and k == 2 else 2e-4 * (k == 2))
            ledger.append(dict(T0=0.25, A_over_T0=i / 10, seed=1, k=k, theta_c=c, theta_c_low=c - 1e-5,
                               theta_c_high=c + 1e-5, theta_bifurcation=c, theta_bifurcation_low=c - 1e-5,
                               theta_bifurcation_high=c + 1e-5, cells=100 * k * k, core_seconds=1.0))
    spec = mc.sweep_file("phase_map_paper_refine")
    needed = mc.wanted("phase_map_paper_refine", spec, 0.25, ledger)
    got = [(p["A_over_T0"], p["mesh.cells_across"]) for p in needed]
    check(got == [(0.1, 4)], f"k = 4 at {got}, expected [(0.1, 4)]")
    # Once k = 4 is in and the bar from k = 3 and 4 meets the target, the point is not asked for again.
    k3 = ledger[3]["theta_c"]
    fine = dict(ledger[3], k=4, theta_c=k3 - 2e-4, theta_c_low=k3 - 2e-4 - 1e-5, theta_c_high=k3 - 2e-4 + 1e-5,
                theta_bifurcation=k3 - 2e-4, theta_bifurcation_low=k3 - 2e-4 - 1e-5,
                theta_bifurcation_high=k3 - 2e-4 + 1e-5)
    check(mc.wanted("phase_map_paper_refine", spec, 0.25, ledger + [fine]) == [],
          "a point whose bar from k = 3 and 4 meets the target is not refined again")
    # A k = 4 that leaves the bar above the target (0.02 from k = 3 again) asks for k = 5, then 6,
    # and no more than the sweep holds.
    far = dict(ledger[2], k=4)
    got = [(p["A_over_T0"], p["mesh.cells_across"]) for p in mc.wanted("phase_map_paper_refine", spec, 0.25,
                                                                          ledger + [far])]
    check(got == [(0.1, 5)], f"k = 5 where the bar from k = 3 and 4 exceeds the target: {got}, expected [(0.1, 5)]")
    finest = [far, dict(ledger[3], k=5), dict(ledger[2], k=6)]
    check(mc.wanted("phase_map_paper_refine", spec, 0.25, ledger + finest) == [],
          "no mesh beyond the sweep's finest, k = 6")
    # A point whose k = 2 snaps at its limit point and whose k = 3 does not (theta_bifurcation 0.001
    # below theta_c there, a bar of about 2e-4) takes k = 4 though its bar is within the target.
    for x in ledger:
        if x["A_over_T0"] == 0.5 and x["k"] == 3:
            x.update(theta_bifurcation=x["theta_c"] - 1e-3, theta_bifurcation_low=x["theta_c"] - 1e-3 - 1e-5,
                     theta_bifurcation_high=x["theta_c"] - 1e-3 + 1e-5)
            x.update(theta_c=x["theta_c"] - 1e-5)
    got = [p["A_over_T0"] for p in mc.wanted("phase_map_paper_refine", spec, 0.25, ledger)]
    check(0.5 in got, f"k = 4 where the meshes disagree on the snap: {got}")


if __name__ == "__main__":
    test_the_map_has_its_runs()
    test_missing_points(os.path.abspath(sys.argv[1]))
    test_seeds_where_they_can_move_theta_c()
    test_refinement_where_a_bar_exceeds_its_target()
    print(f"{len(FAILURES)} failures")
    sys.exit(1 if FAILURES else 0)
