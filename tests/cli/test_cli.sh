#!/usr/bin/env bash
# Command-line behaviour (issue: case files and command line; output).
#  - a bad key or value exits 2 with a message naming the key path and the allowed range, and
#    writes nothing;
#  - --set overrides reach the resolved case;
#  - Ctrl-C (SIGINT) stops the run after writing the current state: exit code 130, summary.json
#    says "interrupted", every file complete;
#  - analyse refuses a folder that holds no run;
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

# analyse: a folder that is not a run's output is refused, naming the missing file; nothing is written.
mkdir -p "$work/empty"
"$froude" analyse "$work/empty" > /dev/null 2> "$work/e6"; rc=$?
check "analyse of a non-run folder exits 1 naming resolved.toml (got $rc)" '[ $rc -eq 1 ] && grep -q "resolved.toml" "$work/e6" && [ -z "$(ls -A "$work/empty")" ]'

# Help.
"$froude" --help > "$work/h1" 2>&1; "$froude" run --help > "$work/h2" 2>&1
check "help mentions run, check and analyse" 'grep -q "run" "$work/h1" && grep -q "check" "$work/h1" && grep -q "analyse" "$work/h1"'
check "run help mentions --set" 'grep -q -- "--set" "$work/h2"'

echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
