#!/usr/bin/env bash
# The long validation runs (label "validation": whole flume runs of 4-20 minutes each on 2 cores, too
# long for the test suite): builds the developer build, runs them one at a time, and writes their
# status, wall time and measured numbers, with the commit, the date and the machine they ran on, into
# the marked block "Latest long runs" of docs/validation.md (the rest of the file is left as it is).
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

commit=$(git describe --always --dirty 2>/dev/null || echo unknown)
cpu=$(grep -m1 "model name" /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//')
out=docs/validation.md
begin='<!-- scripts/validate.sh writes this block; do not edit it by hand -->'
end='<!-- end of the block scripts/validate.sh writes -->'
if ! grep -qxF "$begin" "$out" || ! grep -qxF "$end" "$out"; then
  echo "validate: $out has no block marked by '$begin' ... '$end'; not written" >&2
  exit 1
fi
block=$(mktemp)
trap 'rm -f "$log" "$block"' EXIT
{
  echo "$begin"
  echo "Commit \`$commit\`, $(date -u +%Y-%m-%d), $cpu, $jobs cores. What each run checks, with its references"
  echo "and tolerances, is in the comment above its test in \`tests/validation/test_long_flumes.cpp\`."
  echo
  echo "| test | result | wall time |"
  echo "| --- | --- | --- |"
  grep -E "^ *[0-9]+/[0-9]+ Test +#[0-9]+: " "$log" | sed -E 's/^ *[0-9]+\/[0-9]+ Test +#[0-9]+: ([^ ]+) [ .*]*(Passed|\*\*\*Failed|Failed|\*\*\*Timeout)[^0-9]*([0-9.]+) sec.*/| \1 | \2 | \3 s |/'
  echo
  echo "Measured (value, then the test's tolerance):"
  echo
  grep -E "^[0-9]+: measured: " "$log" | sed -E 's/^[0-9]+: measured: /- /'
  echo "$end"
} > "$block"
# The block replaces the one between the markers; every other line of the file stays.
awk -v blockfile="$block" -v b="$begin" -v e="$end" '
  $0 == b { while ((getline line < blockfile) > 0) print line; skip = 1; next }
  $0 == e { skip = 0; next }
  !skip { print }' "$out" > "$out.tmp"
mv "$out.tmp" "$out"
echo "validate: wrote $out (commit $commit)"
exit "$rc"
