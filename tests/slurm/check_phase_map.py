#!/usr/bin/env python3
"""Checks a reduced phase map (jobs/PhaseMap.hpp) of configs/sweeps/phase_map_small.yaml:
complete (every point done, no NaN in theta_c), consistent (the means are the means of the
per-seed values), and theta_c falls as A grows at fixed T0 (docs/physics.md, The runs of the study).

The trend is asserted with the seed noise in mind: for every T0 the mean theta_c at the largest
A/T0 lies below the mean at A = 0 by more than three standard errors of the difference, and
theta_c(A) may rise between neighbouring amplitudes by no more than three standard errors.
"""
import sys

import h5py
import numpy as np

path = sys.argv[1]
problems = []
with h5py.File(path, "r") as f:
    T0 = f["/T0"][()]
    a = f["/a_axis"][()]
    status = f["/status"][()]
    per_seed = f["/theta_c_per_seed"][()]
    mean = f["/theta_c"][()]
    std = f["/theta_c_std"][()]
    count = f["/theta_c_count"][()]
    a_axis = f.attrs["a_axis"]
    a_axis = a_axis.decode() if isinstance(a_axis, bytes) else a_axis
    if a_axis != "A_over_T0":
        problems.append("a_axis is %r, expected A_over_T0" % a_axis)
    if f.attrs["points_done"] != f.attrs["points"] or f.attrs["points_missing"] != 0:
        problems.append("incomplete: %d of %d done, %d missing, failures:\n%s" % (
            f.attrs["points_done"], f.attrs["points"], f.attrs["points_missing"], f.attrs["failures"]))

if np.any(status != 0):
    problems.append("status not all done: %s" % status.tolist())
if not np.all(np.isfinite(per_seed)):
    problems.append("theta_c missing for some seeds: %s" % per_seed.tolist())
if not np.allclose(mean, per_seed.mean(axis=2), rtol=0, atol=1e-14):
    problems.append("/theta_c is not the mean over the seeds")
if not np.allclose(std, per_seed.std(axis=2, ddof=1), rtol=0, atol=1e-14):
    problems.append("/theta_c_std is not the sample standard deviation over the seeds")
n = per_seed.shape[2]
print("theta_c (mean +- std over %d seeds); rows T0 = %s, columns A/T0 = %s" % (n, T0.tolist(), a.tolist()))
for t in range(len(T0)):
    print("  T0 = %.2f: %s" % (T0[t], "  ".join("%.4f +- %.4f" % (mean[t, k], std[t, k]) for k in range(len(a)))))
    error = lambda i, j: 3.0 * np.sqrt((std[t, i] ** 2 + std[t, j] ** 2) / n)
    if not mean[t, -1] < mean[t, 0] - error(0, -1):
        problems.append("T0 = %.2f: theta_c at A/T0 = %.2f (%.4f) is not clearly below A = 0 (%.4f)" % (
            T0[t], a[-1], mean[t, -1], mean[t, 0]))
    for k in range(1, len(a)):
        if mean[t, k] > mean[t, k - 1] + error(k - 1, k):
            problems.append("T0 = %.2f: theta_c rises from A/T0 = %.2f to %.2f beyond the seed noise" % (
                T0[t], a[k - 1], a[k]))
if problems:
    print("\n".join(problems), file=sys.stderr)
    sys.exit(1)
print("phase map complete; theta_c falls with A at every T0")
