#!/usr/bin/env bash
# The long validation runs (label "validation": whole flume runs of 2-25 minutes each on 2 cores, too
# long for the test suite): builds the developer build, runs them one at a time, and writes their
# status, wall time and measured numbers, with the commit, the date and the machine they ran on, into
# the marked block "Latest long runs" of docs/validation.md (the rest of the file is left as it is; a
# filtered run keeps the rows of the tests it did not run, marked with their commit, and drops the rows
# of tests that no longer exist).
# The test suite (scripts/test.sh) does not run them.
# Usage: scripts/validate.sh [ctest -R regex]     e.g. scripts/validate.sh Obstacle
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
jobs=$(nproc)
shared=${FROUDE_SHARED_DIR:-$(cd .. && pwd)/shared}
cmake -S . -B build-dev -DCMAKE_BUILD_TYPE=Release -DFROUDE_WERROR=ON -DFROUDE_SHARED_DIR="$shared" > /dev/null
cmake --build build-dev -j"$jobs" --target froude_validation
log=$(mktemp)
trap 'rm -f "$log"' EXIT
filter=()
[ -n "${1:-}" ] && filter=(-R "$1")
set +e
ctest --test-dir build-dev -V -j1 -L validation "${filter[@]}" | tee "$log"
rc=${PIPESTATUS[0]}
set -e

# The commit the runs' code is; the block this script writes into docs/validation.md does not make it dirty.
commit=$(git describe --always 2>/dev/null || echo unknown)
git diff --quiet HEAD -- . ':!docs/validation.md' 2>/dev/null || commit="$commit-dirty"
cpu=$(grep -m1 "model name" /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//')
# The tests run here replace their rows of the block; a filtered run keeps the other tests' rows,
# each marked with the commit it ran on (scripts/validation_block.py).
names=$(mktemp)
trap 'rm -f "$log" "$names"' EXIT
ctest --test-dir build-dev -N -L validation | sed -n 's/^ *Test *#[0-9]*: *//p' > "$names"
/usr/bin/python3 scripts/validation_block.py "$log" docs/validation.md "$commit" "$cpu" "$jobs" "$names"
exit "$rc"
