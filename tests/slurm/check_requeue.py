#!/usr/bin/env python3
"""The requeue sweep (requeue_sweep.yaml) ended done, after at least one resumption."""
import os
import sys

import h5py

path = sys.argv[1]
with h5py.File(path, "r") as f:
    done = f.attrs["points_done"]
with h5py.File(os.path.join(os.path.dirname(path), "points", "0000.h5"), "r") as r:
    resumed = r.attrs.get("resumed_at")
    status = r["/status"][()]
print("points done: %d, status %s, resumed at: %s" % (done, status, resumed))
sys.exit(0 if done == 1 and resumed is not None else 1)
