#!/usr/bin/env bash
# Command-line behaviour (issue: case files and command line; output).
#  - a bad key or value exits 2 with a message naming the key path and the allowed range, and
#    writes nothing;
#  - --set overrides reach the resolved case;
#  - Ctrl-C (SIGINT) stops the run after writing the current state: exit code 130, summary.json
#    says "interrupted", every file complete;
#  - analyse refuses a folder that holds no run;
#  - usage errors (unknown flag, missing argument) and a missing case file exit 2;
#  - --version and summary.json carry the version with the commit; summary.json says "running"
#    while the run is in progress;
#  - a run into a folder that holds a run is refused (exit 2) unless --overwrite; the temporaries of
#    a killed run are removed at the start;
#  - Ctrl-C or SIGTERM during a large set-up (run and check) stops within 2 s: exit 130, nothing written;
#  - `froude plot` of a run stopped before its averaging window still draws its snapshot;
#  - help texts exist.
set -uo pipefail
froude="$1"; cases="$2"; work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
fail=0; pass=0
check() { if eval "$2"; then pass=$((pass+1)); else echo "FAIL: $1"; fail=$((fail+1)); fi; }

# Bad value: out of range.
"$froude" run "$cases/still_tank_2d.toml" --out "$work/bad" --set numerics.cfl=1.5 > "$work/o1" 2> "$work/e1"; rc=$?
check "out-of-range exit code 2 (got $rc)" '[ $rc -eq 2 ]'
check "out-of-range message names key, value and range" 'grep -q "numerics.cfl" "$work/e1" && grep -q "1.5" "$work/e1" && grep -q "(0, 1\]" "$work/e1"'
check "nothing written for a bad case" '[ ! -e "$work/bad" ]'
# Unknown key.
"$froude" run "$cases/still_tank_2d.toml" --out "$work/bad2" --set numerics.cfll=0.1 > /dev/null 2> "$work/e2"; rc=$?
check "unknown key exit code 2" '[ $rc -eq 2 ]'
check "unknown key named" 'grep -q "numerics.cfll" "$work/e2"'
# Unknown option string.
"$froude" run "$cases/still_tank_2d.toml" --out "$work/bad3" --set numerics.kernel=quartic > /dev/null 2> "$work/e3"; rc=$?
check "unknown kernel lists the allowed names" '[ $rc -eq 2 ] && grep -q "wendland_c2" "$work/e3"'

# check prints the resolved case with derived values and the override.
"$froude" check "$cases/dam_break_2d.toml" --set numerics.integrator=beeman > "$work/resolved" 2>&1; rc=$?
check "check exits 0" '[ $rc -eq 0 ]'
check "resolved case shows the override" 'grep -q "integrator = \"beeman\"" "$work/resolved"'
check "resolved case shows c0" 'grep -q "^c0 = " "$work/resolved"'

# Interrupt a run.
"$froude" run "$cases/dam_break_2d.toml" --out "$work/int" --threads 1 --set time.end=100 > "$work/o4" 2>&1 &
pid=$!
for _ in $(seq 1 100); do [ -s "$work/int/series.csv" ] && break; sleep 0.1; done
sleep 1
check "summary says running while the run is in progress" 'grep -q "\"status\": \"running\"" "$work/int/summary.json"'
kill -INT $pid; wait $pid; rc=$?
check "interrupt exit code 130 (got $rc)" '[ $rc -eq 130 ]'
check "summary says interrupted" 'grep -q "\"status\": \"interrupted\"" "$work/int/summary.json"'
check "pvd complete" 'tail -n 1 "$work/int/frames.pvd" | grep -q "</VTKFile>"'
check "no temporary files left" '[ -z "$(find "$work/int" -name "*.tmp.*")" ]'
check "every frame listed in the pvd exists" 'for f in $(grep -o "frames/frame_[0-9]*.vtp" "$work/int/frames.pvd"); do [ -s "$work/int/$f" ] || exit 1; done'

# An unstable run (here: a time step below numerics.dt_min) stops with a diagnosis and keeps its output.
"$froude" run "$cases/still_tank_2d.toml" --out "$work/unst" --set numerics.dt_min=0.001 --set numerics.dt_max=0.01 > "$work/o5" 2> "$work/e5"; rc=$?
check "unstable exit code 3 (got $rc)" '[ $rc -eq 3 ]'
check "diagnosis names time, step and quantity" 'grep -q "unstable at t = " "$work/e5" && grep -q "step" "$work/e5" && grep -q "numerics.dt_min" "$work/e5"'
check "unstable summary kept" 'grep -q "\"status\": \"unstable\"" "$work/unst/summary.json" && [ -s "$work/unst/series.csv" ]'

# plot of a run stopped before its averaging window (no jump_profile.csv): the snapshot of where it
# stood is still drawn, and the message names the missing file, not a missing matplotlib.
if /usr/bin/python3 -c "import matplotlib" 2>/dev/null; then
  "$froude" plot "$work/unst" > "$work/o6" 2> "$work/e6"
  check "plot of a stopped run draws its snapshot" '[ -s "$work/unst/figures/snapshot.png" ]'
  check "plot of a stopped run names the missing profile" 'grep -q "jump_profile.csv" "$work/e6" && ! grep -q "matplotlib" "$work/e6"'
fi

# analyse: a folder that is not a run's output is refused, naming the missing file; nothing is written.
mkdir -p "$work/empty"
"$froude" analyse "$work/empty" > /dev/null 2> "$work/e6"; rc=$?
check "analyse of a non-run folder exits 2 naming resolved.toml (got $rc)" '[ $rc -eq 2 ] && grep -q "resolved.toml" "$work/e6" && [ -z "$(ls -A "$work/empty")" ]'

# Ctrl-C during a large set-up (about 2e6 particles: seconds of building) stops within 2 s, exit 130,
# nothing written; the same for check.
big=(--set numerics.dx=0.001 --set numerics.max_memory_gb=4)
now() { date +%s.%N; }
"$froude" run "$cases/dam_break_2d.toml" --out "$work/setup" --quiet "${big[@]}" > "$work/o10" 2> "$work/e10" &
pid=$!
for _ in $(seq 1 50); do [ -s "$work/o10" ] && break; sleep 0.1; done
sleep 0.5; t0=$(now); kill -INT $pid; wait $pid; rc=$?; t1=$(now)
lat=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.2f", b - a }')
check "Ctrl-C in set-up: exit 130 (got $rc)" '[ $rc -eq 130 ] && grep -q "interrupted during set-up" "$work/e10"'
check "Ctrl-C in set-up: stopped within 2 s (took $lat s)" 'awk -v l="$lat" "BEGIN { exit !(l < 2) }"'
check "Ctrl-C in set-up: nothing written" '[ ! -e "$work/setup" ]'
"$froude" check "$cases/dam_break_2d.toml" "${big[@]}" > "$work/o11" 2> "$work/e11" &
pid=$!
sleep 1; t0=$(now); kill -TERM $pid; wait $pid; rc=$?; t1=$(now)
lat=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.2f", b - a }')
check "SIGTERM in check's set-up: exit 130 within 2 s (got $rc, $lat s)" '[ $rc -eq 130 ] && awk -v l="$lat" "BEGIN { exit !(l < 2) }" && grep -q "interrupted during set-up" "$work/e11"'

# Usage errors exit 2, like case errors; so does a missing case file (a case error).
"$froude" run --no-such-flag "$cases/still_tank_2d.toml" > /dev/null 2> "$work/e7"; rc=$?
check "unknown flag exits 2 (got $rc)" '[ $rc -eq 2 ] && grep -q -- "--no-such-flag" "$work/e7"'
"$froude" run > /dev/null 2>&1; rc=$?
check "missing argument exits 2 (got $rc)" '[ $rc -eq 2 ]'
"$froude" frobnicate > /dev/null 2>&1; rc=$?
check "unknown subcommand exits 2 (got $rc)" '[ $rc -eq 2 ]'
"$froude" run "$work/no-such-case.toml" --out "$work/nocase" > /dev/null 2> "$work/e8"; rc=$?
check "missing case file exits 2 naming it (got $rc)" '[ $rc -eq 2 ] && grep -q "no-such-case.toml" "$work/e8" && [ ! -e "$work/nocase" ]'

# Version: --version and summary.json name the version and the commit.
"$froude" --version > "$work/v" 2>&1; rc=$?
check "--version exits 0 and names the commit" '[ $rc -eq 0 ] && grep -q "^froude [0-9][0-9.]* (commit [^)]*)" "$work/v"'
# The commit is the source tree's at build time, not at configure time (cmake/write_commit.cmake): in a
# git checkout it is the HEAD's abbreviated hash (the tests run after the build of the same tree).
root="$(cd "$cases/.." && pwd)"
if [ -e "$root/.git" ] && command -v git > /dev/null; then
  head_hash=$(git -C "$root" rev-parse --short=7 HEAD 2> /dev/null)
  check "--version names the checkout's HEAD ($head_hash)" 'grep -q "(commit [^)]*$head_hash" "$work/v"'
fi
check "summary carries the version" 'grep -q "\"version\": \"[0-9][0-9.]* (commit " "$work/int/summary.json"'
check "summary names units" 'grep -q "\"units\": {" "$work/int/summary.json" && grep -q "\"mass_final\": \"kg/m\"" "$work/int/summary.json"'

# A rerun into a folder that holds a run is refused and touches nothing; --overwrite replaces it.
cp "$work/int/summary.json" "$work/summary.before"
"$froude" run "$cases/still_tank_2d.toml" --out "$work/int" --set time.end=0.02 --set time.output_interval=0.01 --quiet > /dev/null 2> "$work/e9"; rc=$?
check "rerun into a run's folder exits 2 (got $rc)" '[ $rc -eq 2 ] && grep -q "holds a previous run" "$work/e9" && grep -q -- "--overwrite" "$work/e9"'
check "refused rerun leaves the folder untouched" 'cmp -s "$work/summary.before" "$work/int/summary.json"'
"$froude" run "$cases/still_tank_2d.toml" --out "$work/int" --set time.end=0.02 --set time.output_interval=0.01 --quiet --overwrite > /dev/null 2>&1; rc=$?
check "--overwrite replaces the run (got $rc)" '[ $rc -eq 0 ] && grep -q "\"case\": \"still_tank_2d\"" "$work/int/summary.json" && grep -q "\"status\": \"completed\"" "$work/int/summary.json"'
check "--overwrite leaves no frame of the old run" '[ "$(ls "$work/int/frames" | grep -c "^frame_.*\.vtp$")" -eq "$(grep -c "frames/frame_" "$work/int/frames.pvd")" ]'

# Temporaries of a killed run are removed at the next start.
mkdir -p "$work/stale/frames"; touch "$work/stale/summary.json.tmp.4242" "$work/stale/frames/frame_00002.vtp.tmp.4242"
"$froude" run "$cases/still_tank_2d.toml" --out "$work/stale" --set time.end=0.02 --set time.output_interval=0.01 --quiet > /dev/null 2>&1; rc=$?
check "stale temporaries removed (got $rc)" '[ $rc -eq 0 ] && [ ! -e "$work/stale/summary.json.tmp.4242" ] && [ ! -e "$work/stale/frames/frame_00002.vtp.tmp.4242" ]'

# Help.
"$froude" --help > "$work/h1" 2>&1; "$froude" run --help > "$work/h2" 2>&1
check "help mentions run, check and analyse" 'grep -q "run" "$work/h1" && grep -q "check" "$work/h1" && grep -q "analyse" "$work/h1"'
check "run help mentions --set" 'grep -q -- "--set" "$work/h2"'

echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
