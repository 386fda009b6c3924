#!/usr/bin/python3
"""Compares two gyrify result files entry by entry: every dataset and attribute must be identical,
apart from what differs between two runs of the same scene on the same machine by nature (wall
and CPU times, the date, the host, the version and the scene's path).

    tools/compare_results.py BEFORE.h5 AFTER.h5 [--ignore NAME ...]

Exit 0 when identical, 1 with one line per difference otherwise. Used to check that a
restructuring of the code leaves results bit for bit unchanged.
"""
import argparse
import os
import sys

if not __package__:  # run as a file: import its folder as the package it is (tools/README.md)
    _folder = os.path.dirname(os.path.realpath(__file__))
    sys.path.insert(0, os.path.dirname(_folder))
    __package__ = os.path.basename(_folder)
from ._require import require  # noqa: E402

h5py, np = require("h5py", "numpy")

# Entries that record the machine and the moment, not the physics.
VOLATILE = {
    "/timings", "/steps/wall_seconds", "date", "host", "git_hash", "program", "scene_path",
    "effect_contact_time_share", "effect_noise_time_share", "build_type",
    "scene_hash",  # the scene hashed with the version
}


def entries(f):
    """Every dataset and attribute of the file as {name: value}."""
    out = {}

    def attrs(path, obj):
        for k, v in obj.attrs.items():
            out[f"{path}@{k}"] = v

    attrs("/", f)

    def visit(name, obj):
        path = "/" + name
        attrs(path, obj)
        if isinstance(obj, h5py.Dataset):
            out[path] = obj[()]

    f.visititems(visit)
    return out


def volatile(name, ignored):
    path, _, attr = name.partition("@")
    for v in ignored:
        if v.startswith("/"):
            if path == v or path.startswith(v + "/"):
                return True
        elif attr == v:
            return True
    return False


def same(a, b):
    """Equal in shape, type and every value; NaN equals NaN (theta_c of a run that never folds)."""
    a, b = np.asarray(a), np.asarray(b)
    return a.shape == b.shape and a.dtype == b.dtype and np.array_equal(a, b, equal_nan=a.dtype.kind == "f")


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("before")
    p.add_argument("after")
    p.add_argument("--ignore", nargs="*", default=[], help="further entries to leave out")
    args = p.parse_args()
    ignored = VOLATILE | set(args.ignore)
    with h5py.File(args.before, "r") as fa, h5py.File(args.after, "r") as fb:
        a, b = entries(fa), entries(fb)
    differences = []
    for name in sorted(set(a) | set(b)):
        if volatile(name, ignored):
            continue
        if name not in a or name not in b:
            differences.append(f"{name}: only in {'after' if name not in a else 'before'}")
        elif not same(a[name], b[name]):
            differences.append(f"{name}: differs")
    for d in differences:
        print(d)
    compared = sum(1 for n in set(a) | set(b) if not volatile(n, ignored))
    print(f"{compared} entries compared, {len(differences)} differ")
    return 1 if differences else 0


if __name__ == "__main__":
    sys.exit(main())
