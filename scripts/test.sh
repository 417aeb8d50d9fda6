#!/usr/bin/env bash
# The test command: install missing packages, then build and run the whole test suite twice:
#  1. developer build (Release, warnings as errors): unit, CLI and verification tests;
#  2. sanitizer build (address + undefined behaviour, warnings as errors): the same suite, less the
#     whole-flume runs (label "flume"; their code paths are in the unit tests), the study tests and the
#     two longest verification runs.
# The long validation runs (label "validation") are not part of it: scripts/validate.sh.
# Usage: scripts/test.sh [--fast]   (--fast: skip the sanitizer build)
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
jobs=$(nproc)
shared=${FROUDE_SHARED_DIR:-$(cd .. && pwd)/shared}

echo "== developer build (Release, -Werror)"
cmake -S . -B build-dev -DCMAKE_BUILD_TYPE=Release -DFROUDE_WERROR=ON -DFROUDE_SHARED_DIR="$shared" > /dev/null
cmake --build build-dev -j"$jobs"
# Unit and CLI tests in parallel; verification runs one at a time (each uses every core through
# OpenMP, and oversubscribed OpenMP barriers are slow).
ctest --test-dir build-dev --output-on-failure -j"$jobs" -LE "verification|flume|validation"
ctest --test-dir build-dev --output-on-failure -j1 -L "verification|flume"

if [ "${1:-}" != "--fast" ]; then
  echo "== sanitizer build (address + undefined, -Werror)"
  cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFROUDE_SANITIZE=ON -DFROUDE_WERROR=ON \
    -DFROUDE_BUILD_BENCH=OFF -DFROUDE_SHARED_DIR="$shared" > /dev/null
  cmake --build build-asan -j"$jobs"
  export ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1
  ctest --test-dir build-asan --output-on-failure -j"$jobs" -LE "verification|flume|validation|study"
  # The whole-flume runs (label "flume") take minutes in the developer build; here they are left out,
  # and so are the longest verification runs (the Buchner dam break at H/dx = 60, the still tank at
  # h = 1.3 dx and the variable-resolution still tank, about a minute each in the developer build) and
  # the verlet scheme's and the mDBC walls' repeats of the verification runs, whose code paths the
  # others and the unit tests (MdbcWalls.*) cover.
  ctest --test-dir build-asan --output-on-failure -j1 -L verification -E "Buchner|SeedSmoothingLength|Verlet|Mdbc|Refinement.StillTank"
fi
