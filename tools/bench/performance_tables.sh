#!/usr/bin/env bash
# Regenerates the tables of docs/performance.md (a benchmark, not a test): the quickstart scene end
# to end, the W = 12 benchmark slab through the onset (theta 1.0 -> 1.45, contact on) and
# pre-onset growth steps at about 27k, 59k and 205k DOFs, each on the direct and the Krylov
# route, on 1 and 2 ranks. Iteration counts are exact; times are rough (the machine may be shared).
# usage: tools/bench/performance_tables.sh [WORK_DIR]   (default /tmp/gyrify-performance)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
work=${1:-/tmp/gyrify-performance}
mkdir -p "$work"
bench="$root/tools/bench/growth_bench.py"

echo "## Quickstart scene, whole schedule (theta 1.0 -> 2.5)"
"$bench" --scene "$root/configs/scenes/quickstart.yaml" --levels 11 --ranks 1 2 --methods direct gmres \
  --set mesh.order=1 --set mesh.gray_cells=4 --stop 2.5 --work "$work/quickstart"  # the bilinear tables
echo
echo "## W = 12 slab through the onset (theta 1.0 -> 1.45, contact on)"
"$bench" --scene "$root/tools/bench/w12_slab.yaml" --cells-x 360 --ranks 1 2 --methods direct \
  --stop 1.45 --work "$work/w12"
"$bench" --scene "$root/tools/bench/w12_slab.yaml" --cells-x 360 --ranks 1 --methods gmres \
  --stop 1.45 --work "$work/w12"
echo
echo "## Pre-onset growth steps (theta 1.0 -> 1.05)"
"$bench" --scene "$root/tools/bench/w12_slab.yaml" --cells-x 360 560 1080 --ranks 1 2 --methods direct gmres \
  --stop 1.05 --work "$work/pre_onset"
