#!/usr/bin/python3
"""Writes the key tables of configs/README.md from the scene's key table (the program's
`gyrify check --explain --markdown`, from engine/scene/SceneKeyTable.cpp): each table stands
under a title "## `BLOCK`: ..." and holds the keys whose longest titled block is BLOCK, with their
paths relative to it, in the order of the key table. Prose between the tables is left as it is.

    tools/key_tables.py [--check] [--gyrify PATH]

--check changes nothing: it prints one line per table that differs and exits 1 if one does
(ctest repository_key_tables). A key of no titled block is an error (exit 1) either way.
"""
import argparse
import os
import re
import subprocess
import sys

if not __package__:  # run as a file: import its folder as the package it is (tools/README.md)
    _folder = os.path.dirname(os.path.realpath(__file__))
    sys.path.insert(0, os.path.dirname(_folder))
    __package__ = os.path.basename(_folder)
from ._require import add_gyrify_option, checkout, stop  # noqa: E402

HEADER = ["| key | type | default | range | meaning |", "|---|---|---|---|---|"]
TITLE = re.compile(r"^## `([a-z_.]+)`")


def key_rows(gyrify):
    """[(path, row cells after the path)] as the program prints them."""
    try:
        out = subprocess.run([gyrify, "check", "--explain", "--markdown"], capture_output=True, text=True, check=True)
    except (OSError, subprocess.CalledProcessError) as e:
        stop(f"cannot run {gyrify} check --explain --markdown: {e}")
    rows = []
    for line in out.stdout.splitlines():
        m = re.match(r"^\| `([^`]+)` (\|.*)$", line)
        if m:
            rows.append((m.group(1), m.group(2)))
    return rows


def tables(lines, rows):
    """{block: [table lines]} for every titled block; raises ValueError for a key of no block."""
    blocks = [m.group(1) for m in map(TITLE.match, lines) if m]
    out = {b: list(HEADER) for b in blocks}
    for path, rest in rows:
        owners = [b for b in blocks if path.startswith(b + ".")]
        if not owners:
            raise ValueError(f"configs/README.md: no title '## `BLOCK`' for the key {path}")
        block = max(owners, key=len)
        out[block].append(f"| `{path[len(block) + 1:]}` {rest}")
    return out


def rewritten(lines, new):
    """The README's lines with the table under each title replaced by new[block]."""
    out, block, i = [], None, 0
    while i < len(lines):
        m = TITLE.match(lines[i])
        if lines[i].startswith("## "):
            block = m.group(1) if m else None
        if block and lines[i] == HEADER[0]:
            out += new[block]
            i += 1
            while i < len(lines) and lines[i].startswith("|"):
                i += 1
            block = None
            continue
        out.append(lines[i])
        i += 1
    return out


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--check", action="store_true", help="change nothing; exit 1 if a table differs")
    add_gyrify_option(parser)
    args = parser.parse_args(argv)
    readme = os.path.join(checkout(), "configs", "README.md")
    with open(readme) as f:
        lines = f.read().splitlines()
    try:
        new = tables(lines, key_rows(args.gyrify))
    except ValueError as e:
        print(e)
        return 1
    after = rewritten(lines, new)
    lost = [b for b in new if len(new[b]) > len(HEADER) and "\n".join(new[b]) not in "\n".join(after)]
    for b in lost:
        print(f"configs/README.md: the title of `{b}` has no key table under it (a line '{HEADER[0]}')")
    if lost:
        return 1
    if args.check:
        differ = [b for b in new if "\n".join(new[b]) not in "\n".join(lines)]
        for b in differ:
            print(f"configs/README.md: the key table of `{b}` differs from `gyrify check --explain --markdown` "
                  f"(tools/key_tables.py writes it)")
        return 1 if differ or after != lines else 0
    if after != lines:
        tmp = readme + ".tmp"
        with open(tmp, "w") as f:
            f.write("\n".join(after) + "\n")
        os.replace(tmp, readme)
        print(f"wrote {readme}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
