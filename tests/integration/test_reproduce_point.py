#!/usr/bin/env python3
"""One point of the study's phase map recomputed from scratch (`tools/reproduce.py phase_map --only`),
as anyone checking the map would: it must make the runs the map made there (the map's rules,
tools/study/map_continue.py), each with the theta_c and theta_bifurcation brackets of the map's
ledger (docs/data/phase_map_runs.csv, to its 9 digits; the engine is deterministic on one rank), and print values
inside the bars of docs/data/phase_map.csv. T0 = 0.5, A = 0.2 T0: the first point of its row where
the body snaps at its limit point, so it has seeds 2 and 3, and its bars meet the targets on
k = 2 and 3 (no k = 4); about a minute of CPU.

  test_reproduce_point.py GYRIFY WORKDIR
"""
import os
import re
import shutil
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, ROOT)
from tools.study import phase_map  # noqa: E402

T0, A_OVER_T0 = 0.5, 0.2
failures = []


def check(ok, what):
    print(("ok    " if ok else "FAIL  ") + what)
    if not ok:
        failures.append(what)


def main(gyrify, work):
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    cmd = [sys.executable, os.path.join(ROOT, "tools", "reproduce.py"), "phase_map", "--only",
           f"T0={T0},A_over_T0={A_OVER_T0}", "--output", work, "--gyrify", gyrify]
    out = subprocess.run(cmd, capture_output=True, text=True, env=dict(os.environ, HDF5_USE_FILE_LOCKING="FALSE"))
    print(out.stdout + out.stderr)
    check(out.returncode == 0, f"reproduce exits 0 (got {out.returncode})")

    key = phase_map.point_key(T0, A_OVER_T0)
    ledger = [r for r in phase_map.read_ledger(os.path.join(ROOT, "docs", "data", "phase_map_runs.csv"))
              if phase_map.point_key(r["T0"], r["A_over_T0"]) == key]
    runs = [r for r in phase_map.collect(work)[0] if phase_map.point_key(r["T0"], r["A_over_T0"]) == key]
    made, mapped = sorted((r["seed"], r["k"]) for r in runs), sorted((r["seed"], r["k"]) for r in ledger)
    check(made == mapped, f"the runs made {made} are the map's {mapped}")
    by_run = {(r["seed"], r["k"]): r for r in ledger}
    for r in runs:
        ref = by_run.get((r["seed"], r["k"]))
        for name in ("theta_c", "theta_bifurcation") if r["seed"] == 1 else ("theta_c",):
            same = ref is not None and all(abs(r[name + end] - ref[name + end]) < 1e-8 for end in ("_low", "_high"))
            check(same, f"seed {r['seed']}, k = {r['k']}: {name}'s bracket [{r[name + '_low']:.6f}, "
                        f"{r[name + '_high']:.6f}] is the ledger's")

    for name in ("theta_c", "theta_bifurcation"):
        value = re.search(rf"^  {name} = ([\d.]+) \+- ([\d.]+)$", out.stdout, re.M)
        check(value is not None, f"prints '{name} = V +- E'")
        line = re.search(rf"^  {name} = .*\n    docs/data/phase_map.csv: .* \((inside|OUTSIDE) its bar\)$",
                         out.stdout, re.M)
        check(line is not None and line.group(1) == "inside", f"{name} lands inside the map's bar")
    if failures:
        print(f"{len(failures)} check(s) failed")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
