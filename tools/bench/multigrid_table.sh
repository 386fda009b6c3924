#!/bin/bash
# Regenerates the Krylov-iteration table of docs/multigrid.md: bench_linear on quickstart.yaml at
# mesh levels 10, 12, 14, 16, on 1 and 2 ranks, with the MueLu settings from before the tuning
# ("before": plain (x, y) coordinates and the Chebyshev smoother) and the engine's own ("after").
#
#   cmake -S . -B build-amg -DCMAKE_BUILD_TYPE=Release
#   cmake --build build-amg --target bench_linear -j1
#   tools/bench/multigrid_table.sh build-amg [LEVELS] [RANKS]   > table.txt
#
# The table is for the study's growth-history case T0 = 0.45, A = 0.315 (the quickstart scene of
# commit 60f379d, where the issue was reported); CASE=quickstart uses configs/scenes/quickstart.yaml
# as it is now (T0 = 0.25, A = 0.08).
#
# The grown states are computed on first use and cached in BUILD/bench-states (the level-12
# continuation to theta = 1.3 takes about a minute, each finer level a Newton polish of the one two
# levels below: several minutes at level 16). Times are wall clock on whatever else the machine
# is doing; the iteration counts do not depend on it.
set -euo pipefail
build=${1:-build-amg}
levels=${2:-"10 12 14 16"}
ranks=${3:-"1 2"}
root=$(cd "$(dirname "$0")/../.." && pwd)
bench="$root/$build/bench_linear"
scene="$root/configs/scenes/quickstart.yaml"
states="$root/$build/bench-states"
case_args=(--set geometry.thickness.base=0.45 --set geometry.thickness.amplitude=0.315)
[ "${CASE:-}" = quickstart ] && case_args=()
mpi=(mpirun --oversubscribe)
[ "$(id -u)" = 0 ] && mpi+=(--allow-run-as-root)

header=--header
for n in $ranks; do
  for level in $levels; do
    for config in before after; do
      extra=()
      [ "$config" = before ] && extra=(--coords plain --set solver.multigrid.smoother=chebyshev)
      "${mpi[@]}" -np "$n" "$bench" "$scene" "${case_args[@]}" --set mesh.level="$level" --set mesh.order=1 --set mesh.gray_cells=4 \
        --state-dir "$states" \
        "${extra[@]}" --label "$config" $header | grep -v '^NOX'
      header=--no-header
    done
  done
done
