#!/usr/bin/env bash
# Installs the Debian 12 packages (tools/install-deps.sh), then configures and builds gyrify with
# CMake into ./build (Release, all cores). Idempotent: a second call only rebuilds what changed.
# Works from any directory. Stops at the first failing step with a message naming it.
# Environment (optional): BUILD_DIR (default build), BUILD_TYPE (default Release),
# JOBS (default $(nproc)).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

build_dir=${BUILD_DIR:-build}
build_type=${BUILD_TYPE:-Release}
jobs=${JOBS:-$(nproc)}

step() {
  echo "build.sh: $1"
  shift
  local start=$SECONDS
  "$@" || { rc=$?; echo "build.sh: FAILED (exit $rc): $*" >&2; exit "$rc"; }
  echo "build.sh: ... $(( SECONDS - start )) s"
}

step "installing dependencies" tools/install-deps.sh
step "configuring $build_dir ($build_type)" cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE="$build_type"
step "building with $jobs jobs" cmake --build "$build_dir" -j "$jobs"
echo "build.sh: done: $(pwd)/$build_dir/gyrify"
