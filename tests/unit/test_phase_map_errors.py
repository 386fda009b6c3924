#!/usr/bin/python3
"""The phase map's error model (tools/study/phase_map.py, docs/phase_map.md, The error bars)
against values whose converged limit is known, and the committed map against its runs.

  test_phase_map_errors.py
"""
import csv
import math
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__))))
sys.path.insert(0, ROOT)
from tools.study import phase_map as pm  # noqa: E402

FAILURES = []


def check(condition, what):
    if not condition:
        FAILURES.append(what)
        print(f"FAILED: {what}")


def run(k, theta_c, theta_b, seed=1, w_c=0.0, w_b=0.0, T0=0.3, a=0.6):
    return dict(T0=T0, A_over_T0=a, seed=seed, k=k, theta_c=theta_c, theta_c_low=theta_c - w_c,
                theta_c_high=theta_c + w_c, theta_bifurcation=theta_b, theta_bifurcation_low=theta_b - w_b,
                theta_bifurcation_high=theta_b + w_b, cells=100 * k * k, core_seconds=1.0)


def family(limit, C, p, ks):
    return {k: limit + C * k ** -p for k in ks}


def test_interval_holds_the_limit():
    # v(k) = v + C k^-p with p at or above p_min: the limit lies in the interval, for either sign of C.
    for p in (2.0, 2.5, 4.0, 8.0):
        for C in (0.05, -0.05):
            v = family(1.25, C, p, (2, 3))
            lo, hi = pm.converged_interval(run(2, v[2], 0), run(3, v[3], 0), "theta_c", 2.0)
            check(lo <= 1.25 <= hi, f"p = {p}, C = {C}: 1.25 in [{lo}, {hi}]")
    # At p = p_min exactly the limit is the interval's far end.
    v = family(1.25, 0.05, 2.0, (2, 3))
    lo, hi = pm.converged_interval(run(2, v[2], 0), run(3, v[3], 0), "theta_c", 2.0)
    check(abs(lo - 1.25) < 1e-12 and abs(hi - v[3]) < 1e-12, f"p = p_min: [{lo}, {hi}] = [1.25, {v[3]}]")
    # Brackets widen it: each value known only to +- w.
    lo_w, hi_w = pm.converged_interval(run(2, v[2], 0, w_c=1e-3), run(3, v[3], 0, w_c=1e-3), "theta_c", 2.0)
    g = 1.5 ** 2 - 1.0
    # v_f within +- w_f, c within +- (w_c + w_f) / g; c < 0 here, so c's uncertainty widens one side only.
    check(abs((hi_w - lo_w) - (hi - lo) - (2e-3 + 2e-3 / g)) < 1e-12, "brackets widen by 2 w_f and (w_c + w_f) / g")


def test_observed_order():
    for p in (1.0, 2.3, 4.0):
        v = family(1.3, 0.1, p, (2, 3, 4))
        runs = [run(k, v[k], v[k]) for k in (2, 3, 4)]
        check(abs(pm.observed_order(runs, "theta_c") - p) < 1e-6, f"order {p} recovered")
    runs = [run(2, 1.30, 0), run(3, 1.31, 0), run(4, 1.305, 0)]
    check(math.isnan(pm.observed_order(runs, "theta_c")), "not monotone: NaN")
    # Differences within the brackets say nothing of the mesh.
    v = family(1.3, 0.001, 2.0, (2, 3, 4))
    runs = [run(k, v[k], 0, w_c=1e-4) for k in (2, 3, 4)]
    check(math.isnan(pm.observed_order(runs, "theta_c")), "differences of the brackets' size: NaN")


def test_estimate_bounds_every_seed():
    # Seed s converges to 1.25 + s * 1e-4; every mesh adds 0.04 k^-3; brackets 1e-4.
    ks = (2, 3)
    runs = [run(k, 1.25 + 1e-4 + 0.04 * k ** -3, 1.24 + 0.01 * k ** -4, w_c=1e-4, w_b=1e-5) for k in ks]
    runs += [run(2, 1.25 + s * 1e-4 + 0.04 / 8, math.nan, seed=s, w_c=1e-4) for s in (2, 3)]
    row = pm.estimate(runs, {"theta_c": 2.0, "theta_bifurcation": 4.0})
    for s in (1, 2, 3):
        limit = 1.25 + s * 1e-4
        check(abs(row["theta_c"] - limit) <= row["theta_c_error"], f"seed {s}'s limit {limit} inside {row}")
    check(abs(row["theta_c_spread"] - 2e-4) < 1e-12, f"spread {row['theta_c_spread']} = 2e-4")
    check(abs(row["theta_bifurcation"] - 1.24) <= row["theta_bifurcation_error"], f"theta_bifurcation 1.24 in {row}")
    check(row["theta_bifurcation_error"] < 2e-4, "theta_bifurcation's bar is its own, not the seeds'")


def test_unseeded_points():
    # A point where seed 1 snaps at its limit point (theta_c = theta_bifurcation within the brackets)
    # and one where the folds grow past a pitchfork first (theta_c well above theta_bifurcation).
    p_min = {"theta_c": 2.0, "theta_bifurcation": 4.0}
    snap = [run(k, 1.2 + 0.01 * k ** -3, 1.2 + 0.01 * k ** -3 + 5e-5, w_c=1e-4, w_b=1e-4, a=0.6) for k in (2, 3)]
    fork = [run(k, 1.37 + 0.04 * k ** -3, 1.33 + 0.01 * k ** -4, w_c=1e-4, w_b=1e-5, a=0.0) for k in (2, 3)]
    seeded = [run(2, snap[0]["theta_c"] + d, math.nan, seed=s, w_c=1e-4, a=0.3) for s, d in ((2, 3e-6), (3, -4e-6))]
    points = {"snap": snap, "fork": fork, "seeded": [dict(r, A_over_T0=0.3) for r in snap] + seeded,
              "fork seeded": fork + [run(2, fork[0]["theta_c"] + 6e-4, math.nan, seed=2, w_c=1e-4, a=0.0)]}
    bound = pm.limit_point_spread(points)
    check(abs(bound - 7e-6) < 1e-12, f"the limit-point spread {bound} is the seeded snap's 7e-6, not the fork's")
    row = pm.estimate(snap, p_min, bound)
    check(row["theta_c_spread"] == bound, f"an unseeded snap takes the measured bound: {row}")
    alone = pm.estimate(snap, p_min, 0.0)
    check(abs(row["theta_c_error"] - alone["theta_c_error"] - 0.5 * bound) < 1e-12, "its bar holds half the bound")
    row = pm.estimate(fork, p_min, bound)
    check(math.isnan(row["theta_c_spread"]) and math.isnan(row["theta_c_error"]),
          f"an unseeded fork has no bar until its seeds are run: {row}")


def synthetic_result(path, resumed_at):
    """A result file with what read_run reads: six steps of 4 wall seconds at theta = 1.01 to 1.06,
    the last process 30 wall seconds (of which 5 bifurcation) at 1.5 CPU seconds each, two ranks."""
    import h5py
    from tools import gyrify_result as gr
    with h5py.File(path, "w") as f:
        f[gr.step_path(gr.step.theta)] = [1.01, 1.02, 1.03, 1.04, 1.05, 1.06]
        f[gr.step_path(gr.step.wall_seconds)] = [4.0] * 6
        f[gr.step_path(gr.step.newton_iterations)] = [3] * 6
        f[gr.dataset.timings + "/" + gr.timing.total] = 30.0
        f[gr.dataset.timings + "/" + gr.timing.bifurcation] = 5.0
        f[gr.dataset.mesh_cells] = [[0, 1, 2, 3]] * 4
        f[gr.dataset.mesh_nodes] = [[0.0, 0.0]] * 9
        f[gr.dataset.status] = "converged"
        for name, value in ((gr.attribute.cpu_seconds, 22.5), (gr.attribute.ranks, "2"),
                            (gr.attribute.theta_c_low, 1.035), (gr.attribute.theta_c_high, 1.036)):
            f.attrs[name] = value
        if resumed_at:
            f.attrs[gr.attribute.resumed_at] = resumed_at


def test_resumed_run_cost():
    # One never interrupted: 30 wall seconds at 1.5 core-seconds each, the stable branch (theta <= theta_c_low)
    # three steps; one resumed last at theta = 1.04 (its first four steps, 16 s, by earlier processes):
    # 30 + 16 wall seconds.
    import tempfile
    with tempfile.TemporaryDirectory() as folder:
        path = os.path.join(folder, "run.h5")
        for resumed_at, core, stable, onset in (
                ("", 45.0, 18.0, 19.5),
                ("theta = 1.02 (2026-01-01T00:00:00Z, 2 ranks); theta = 1.04 (2026-01-02T00:00:00Z, 2 ranks)",
                 69.0, 18.0, 43.5)):
            synthetic_result(path, resumed_at)
            r = pm.read_run(path)
            check(abs(r["core_seconds"] - core) < 1e-9, f"resumed '{resumed_at}': {r['core_seconds']} core-seconds, not {core}")
            check(abs(r["stable_branch_seconds"] - stable) < 1e-9 and abs(r["onset_seconds"] - onset) < 1e-9
                  and abs(r["bifurcation_seconds"] - 7.5) < 1e-9,
                  f"resumed '{resumed_at}': phases {r['stable_branch_seconds']}, {r['onset_seconds']}, "
                  f"{r['bifurcation_seconds']}")


def test_committed_map_is_its_runs():
    data = os.path.join(ROOT, "docs", "data")
    path = os.path.join(data, "phase_map_runs.csv")
    if not os.path.exists(path):
        check(False, f"{path} missing")
        return
    runs = pm.read_ledger(path)
    p_min = pm.map_orders(os.path.join(data, "phase_map_orders.csv"))
    points = pm.group_points(runs)
    stored = pm.stored_map(os.path.join(data, "phase_map.csv"))
    check(len(stored) > 0, "docs/data/phase_map.csv has rows")
    rows = {pm.point_key(r["T0"], r["A_over_T0"]): r for r in pm.estimates(points, p_min)}
    for key, ref in stored.items():
        row = rows.get(key)
        check(row is not None, f"{key}: its runs are in phase_map_runs.csv")
        if row is None:
            continue
        for name in pm.MAP_COLUMNS:
            tol = 1e-5 * max(1.0, abs(ref[name]))
            ok = (math.isnan(ref[name]) and math.isnan(row[name])) or abs(ref[name] - row[name]) <= tol
            check(ok, f"{key} {name}: phase_map.csv {ref[name]} against its runs {row[name]}")


if __name__ == "__main__":
    test_interval_holds_the_limit()
    test_observed_order()
    test_estimate_bounds_every_seed()
    test_unseeded_points()
    test_resumed_run_cost()
    test_committed_map_is_its_runs()
    print(f"{len(FAILURES)} failures")
    sys.exit(1 if FAILURES else 0)
