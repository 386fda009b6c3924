#!/usr/bin/python3
"""The conjecture decided on the phase map (tools/study/thickness_gradient.py --map): maps whose
onset depends on the ratio alone, or on the gradient alone, are told apart by the two groupings.

  test_conjecture_map.py
"""
import csv
import math
import os
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__))))
sys.path.insert(0, ROOT)
from tools.study import thickness_gradient as tg  # noqa: E402

FAILURES = []
PERIOD = 10.0


def check(condition, what):
    if not condition:
        FAILURES.append(what)
        print(f"FAILED: {what}")


def synthetic_map(onset, folder):
    """A map CSV over the study's grid whose theta_bifurcation and theta_c are onset(T0, A / T0)."""
    path = os.path.join(folder, "map.csv")
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["T0", "A_over_T0", "theta_c", "theta_c_error", "theta_c_spread", "theta_bifurcation",
                    "theta_bifurcation_error", "cells", "core_seconds"])
        for i in range(2, 11):
            for j in range(10):
                T0, a = 0.05 * i, 0.1 * j
                v = onset(T0, a)
                w.writerow([f"{T0:g}", f"{a:g}", v, 1e-3, 0, v, 1e-4, 100, 1])
    return tg.map_points(path, PERIOD)


def chi2(points, grouping):
    return tg.grouped(points, "theta_bifurcation", "theta_bifurcation_error", tg.GROUPINGS[grouping])["chi2"]


def test_groupings_tell_the_variables_apart():
    ratio, gradient = "the ratio (one A / T0)", "the gradient (one A)"
    with tempfile.TemporaryDirectory() as folder:
        by_ratio = synthetic_map(lambda T0, a: 1.34 - 0.05 * math.log((1 + a) / (1 - a)), folder)
        check(chi2(by_ratio, ratio) < 1e-12, f"ratio alone: chi^2 of one A / T0 is 0 ({chi2(by_ratio, ratio)})")
        check(chi2(by_ratio, gradient) > 100, f"ratio alone: chi^2 of one A is large ({chi2(by_ratio, gradient)})")
        by_gradient = synthetic_map(lambda T0, a: 1.34 - 0.5 * 2 * math.pi * a * T0 / PERIOD, folder)
        check(chi2(by_gradient, gradient) < 1e-12, f"gradient alone: chi^2 of one A is 0 ({chi2(by_gradient, gradient)})")
        check(chi2(by_gradient, ratio) > 100, f"gradient alone: chi^2 of one A / T0 is large ({chi2(by_gradient, ratio)})")
        # One A groups (a = 0.4, T0 = 0.45), (0.6, 0.3), (0.9, 0.2): A = 0.18, three points.
        groups = {}
        for p in by_gradient:
            if p["A_over_T0"] > 0:
                groups.setdefault(tg.GROUPINGS[gradient](p), []).append(p)
        check(len(groups[0.18]) == 3, f"A = 0.18 groups three points ({len(groups[0.18])})")
        # The rise over the homogeneous cortex of the same T0 removes an onset that moves with T0 alone.
        shifted = synthetic_map(lambda T0, a: 1.34 + 0.01 * T0 - 0.05 * math.log((1 + a) / (1 - a)), folder)
        rise = tg.grouped(shifted, "theta_bifurcation_rise", "theta_bifurcation_error_rise", tg.GROUPINGS[ratio])
        check(chi2(shifted, ratio) > 1 and rise["chi2"] < 1e-12,
              f"a shift with T0 alone: raw chi^2 {chi2(shifted, ratio)}, the rise's {rise['chi2']}")
        # An onset set by the period against the fold wavelength alone (T0 alone on the map's slab).
        by_period = synthetic_map(lambda T0, a: 1.34 - 0.02 * PERIOD / (tg.ONSET_WAVELENGTH_OVER_T * T0), folder)
        period = "the period against the fold wavelength (one T0)"
        check(chi2(by_period, period) < 1e-12 and chi2(by_period, ratio) > 100,
              f"period alone: chi^2 of one T0 {chi2(by_period, period)}, of one A / T0 {chi2(by_period, ratio)}")
        # A separable rise F(A / T0) G(T0): at one ratio the share of the thickest row's rise is G(T0) / G(0.5),
        # here sqrt(T0 / 0.5), falling as the period grows against the fold wavelength (as T0 falls).
        separable = synthetic_map(lambda T0, a: 1.34 - 0.2 * a * math.sqrt(T0), folder)
        shares = tg.fixed_ratio_shares(separable)
        check(len(shares) == 9, f"nine ratios ({sorted(shares)})")
        for a, cut in shares.items():
            check([round(T0, 9) for T0, _, _ in cut] == [round(0.05 * i, 9) for i in range(10, 1, -1)],
                  f"A / T0 = {a:g}: the rows from the thickest ({[T0 for T0, _, _ in cut]})")
            worst = max(abs(s - math.sqrt(T0 / 0.5)) for T0, _, s in cut)
            check(worst < 1e-9, f"A / T0 = {a:g}: the share is G(T0) / G(0.5) (off by {worst})")
            check(all(abs(n - PERIOD / (tg.ONSET_WAVELENGTH_OVER_T * T0)) < 1e-12 for T0, n, _ in cut),
                  f"A / T0 = {a:g}: L_t / lambda")
        table = [line for line in tg.fixed_ratio_lines(separable) if line.startswith("| 0.")]
        check(len(table) == 9 and all("| yes | 0.50 |" in line for line in table),
              f"the separable rise falls at every ratio as (L_t / lambda)^-0.5 ({table})")
        # A rise linear in the gradient: q = 1 at every ratio.
        linear = synthetic_map(lambda T0, a: 1.34 - 0.5 * 2 * math.pi * a * T0 / PERIOD, folder)
        check(all(abs(tg.share_exponent(cut) - 1) < 1e-9 for cut in tg.fixed_ratio_shares(linear).values()),
              "a rise linear in the gradient: q = 1")
        # A deviation is reported at the point that makes it.
        worst = tg.grouped(by_ratio, "theta_bifurcation", "theta_bifurcation_error", tg.GROUPINGS[gradient])["worst"]
        check(worst[0] > 0 and worst[1] is not None, "the largest deviation names its point")


if __name__ == "__main__":
    test_groupings_tell_the_variables_apart()
    print(f"{len(FAILURES)} failures")
    sys.exit(1 if FAILURES else 0)
