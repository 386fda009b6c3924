#!/usr/bin/python3
"""Cost of the growth continuation against mesh level, MPI ranks and linear route.

Runs `gyrify run` on a scene for part of the schedule (default theta 1.0 to 1.1, before the
onset; --stop 2.5 for the whole run) at each level, rank count and linear route
(solver.linear.method), and prints a Markdown table: Newton iterations per step, Krylov
iterations per Newton step, descent (pseudo-transient) iterations, wall time per step, total
wall time of the steps and of the process, CPU time and peak memory (resident set of the
largest process, from GNU time). Results go to stdout; the result files to --work.

The resolution is a list of mesh levels (--levels) or of column counts (--cells-x, for scenes
given by mesh.cells_x such as tools/bench/w12_slab.yaml).

usage: tools/bench/growth_bench.py [--scene configs/scenes/quickstart.yaml] [--levels 12 14 16 |
                                   --cells-x 360 560 1000]
                                   [--ranks 1 2] [--methods direct gmres] [--stop 1.1]
                                   [--set key=value ...] [--work /tmp/gyrify-bench] [--gyrify PATH]
"""
import argparse
import os
import re
import subprocess
import sys

if not __package__:  # run as a file: import tools/ as the package it is (tools/README.md)
    _folder = os.path.dirname(os.path.dirname(os.path.realpath(__file__)))
    sys.path.insert(0, os.path.dirname(_folder))
    __package__ = os.path.basename(_folder) + ".bench"
from .._require import add_gyrify_option, checkout, require  # noqa: E402

h5py, np = require("h5py", "numpy")

ROOT = checkout()


def run_one(args, level, ranks, method):
    """`level`: ("level" | "cells_x", value)."""
    key, value = level
    out = os.path.join(args.work, f"{key}{value}_np{ranks}_{method}.h5")
    cmd = ["/usr/bin/time", "-v"]
    if ranks > 1:
        cmd += ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(ranks)]
    cmd += [args.gyrify, "run", args.scene, "-o", out, "--quiet",
            "--set", f"mesh.{key}={value}", "--set", f"growth.stop={args.stop}",
            "--set", f"solver.linear.method={method}"]
    for s in args.set:
        cmd += ["--set", s]
    p = subprocess.run(cmd, capture_output=True, text=True)
    rss = re.search(r"Maximum resident set size \(kbytes\): (\d+)", p.stderr)
    elapsed = re.search(r"Elapsed \(wall clock\) time.*: (?:(\d+):)?(\d+):([\d.]+)", p.stderr)
    user = re.search(r"User time \(seconds\): ([\d.]+)", p.stderr)
    sys_time = re.search(r"System time \(seconds\): ([\d.]+)", p.stderr)
    process_wall = (float(elapsed.group(1) or 0) * 3600 + float(elapsed.group(2)) * 60 +
                    float(elapsed.group(3))) if elapsed else float("nan")
    cpu = float(user.group(1)) + float(sys_time.group(1)) if user and sys_time else float("nan")
    with h5py.File(out, "r") as f:
        s = f["steps"]
        newton = s["newton_iterations"][1:]  # step 0 is the equilibrium at theta = start
        krylov = s["linear_iterations"][1:]
        descent = s["descent_iterations"][1:]
        wall = s["wall_seconds"][1:]
        dofs = 2 * (f["mesh/nodes"].shape[0] - int(np.sum(f["mesh/nodes"][:, 1] == 0.0)))
        status = f["status"][()].decode()
        theta = s["theta"][1:]
        theta_c = float(f.attrs.get("theta_c", float("nan")))
        timings = {k: float(f["timings"][k][()]) for k in f["timings"]} if "timings" in f else {}
    return {
        "level": value, "ranks": ranks, "method": method, "dofs": dofs, "status": status,
        "steps": len(newton), "descent": int(descent.sum()), "process_wall": process_wall, "cpu": cpu,
        "s_per_step": wall.sum() / max(len(wall), 1),
        "pre": wall[theta < theta_c].mean() if np.any(theta < theta_c) else wall.mean(),
        "post": wall[theta >= theta_c].mean() if np.any(theta >= theta_c) else float("nan"),
        "newton_post": newton[theta >= theta_c].mean() if np.any(theta >= theta_c) else float("nan"),
        "total": timings.get("total", float("nan")),
        "assembly": sum(timings.get(k, 0.0) for k in ("assemble_jacobian", "assemble_residual", "energy")),
        "direct": sum(timings.get(k, 0.0) for k in ("direct_analysis", "direct_factorization", "direct_solve")),
        "newton_per_step": newton.mean(), "krylov_per_newton": krylov.sum() / max(newton.sum(), 1),
        "krylov_max_per_newton": (krylov / np.maximum(newton, 1)).max(),
        "s_per_newton": wall.sum() / max(newton.sum(), 1), "wall": wall.sum(),
        "rss_mb": int(rss.group(1)) / 1024 if rss else float("nan"),
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--scene", default=os.path.join(ROOT, "configs", "scenes", "quickstart.yaml"))
    ap.add_argument("--levels", type=int, nargs="+", default=[12, 14, 16])
    ap.add_argument("--cells-x", type=int, nargs="+", help="column counts instead of levels")
    ap.add_argument("--ranks", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--methods", nargs="+", default=["direct", "gmres"], help="solver.linear.method values")
    ap.add_argument("--stop", type=float, default=1.1)
    ap.add_argument("--set", action="append", default=[], help="extra scene override")
    ap.add_argument("--work", default="/tmp/gyrify-bench")
    add_gyrify_option(ap)
    args = ap.parse_args()
    os.makedirs(args.work, exist_ok=True)
    resolutions = [("cells_x", c) for c in args.cells_x] if args.cells_x else [("level", l) for l in args.levels]
    print(f"| {resolutions[0][0]} | ranks | route | DOFs | steps | Newton/step (past onset) | Krylov/Newton (max) | "
          "descent its | s/step before / past onset | steps wall s | process wall s | CPU s | assembly / factorisation % of the run | "
          "peak RSS MB (KiB/DOF) | status |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for level in resolutions:
        for ranks in args.ranks:
            for method in args.methods:
                r = run_one(args, level, ranks, method)
                share = 100.0 / max(r["total"], 1e-9)
                print(f"| {r['level']} | {r['ranks']} | {r['method']} | {r['dofs']} | {r['steps']} | "
                      f"{r['newton_per_step']:.2f} ({r['newton_post']:.2f}) | "
                      f"{r['krylov_per_newton']:.1f} ({r['krylov_max_per_newton']:.0f}) | {r['descent']} | "
                      f"{r['pre']:.3f} / {r['post']:.3f} | {r['wall']:.1f} | {r['process_wall']:.1f} | {r['cpu']:.1f} | "
                      f"{r['assembly'] * share:.0f} / {r['direct'] * share:.0f} | "
                      f"{r['rss_mb']:.0f} ({r['rss_mb'] * 1024 / r['dofs']:.1f}) | {r['status']} |")
                sys.stdout.flush()


if __name__ == "__main__":
    main()
