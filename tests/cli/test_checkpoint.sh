#!/usr/bin/env bash
# Checkpoint and restart (engine/checkpoint.hpp, `froude run --resume`). The reference is the
# uninterrupted run of the same case (checkpoints written, as in the interrupted one): a run killed
# with SIGKILL after a checkpoint, resumed, stopped again with SIGINT (the checkpoint at the stop),
# and resumed again must give the same files, byte for byte: series.csv, frames.pvd and every frame,
# the flume's CSV files (jump_profile.csv, surface_profiles.csv, ...), and summary.json but for its
# wall-clock timings. Cases: the dam break (coarse) and a small flume with the tailgate holding the
# toe and time averaging. Also: a completed run removes its checkpoint; --resume refuses (exit 2) a
# folder without a checkpoint, a changed resolved.toml, and a corrupt checkpoint.
set -uo pipefail
froude="$1"; cases="$2"; work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
fail=0; pass=0
check() { if eval "$2"; then pass=$((pass+1)); else echo "FAIL: $1"; fail=$((fail+1)); fi; }
rows() { if [ -f "$1" ]; then wc -l < "$1"; else echo 0; fi; }

# Waits (up to 120 s) until the run with pid $1 in folder $2 has a checkpoint and then at least $3
# more rows in series.csv; prints "ok" then, "ended" if the run ended first.
wait_past_checkpoint() {
  local pid=$1 dir=$2 more=$3 n0 i
  for ((i = 0; i < 6000; i++)); do
    kill -0 "$pid" 2> /dev/null || { echo ended; return; }
    [ -f "$dir/checkpoint.bin" ] && break
    sleep 0.02
  done
  n0=$(rows "$dir/series.csv")
  for ((i = 0; i < 6000; i++)); do
    kill -0 "$pid" 2> /dev/null || { echo ended; return; }
    [ "$(rows "$dir/series.csv")" -ge $((n0 + more)) ] && { echo ok; return; }
    sleep 0.02
  done
  echo ended
}

# Compares the run folders $2 (uninterrupted) and $3 (interrupted and resumed), for case label $1.
compare_runs() {
  local label=$1 a=$2 b=$3 f same=1
  for f in $(cd "$a" && ls *.csv frames.pvd frames/*.vtp 2> /dev/null); do
    cmp -s "$a/$f" "$b/$f" || { echo "  $label: $f differs"; same=0; }
  done
  check "$label: the same files" '[ "$(cd "$a" && ls -R)" = "$(cd "$b" && ls -R)" ]'
  check "$label: every CSV file, frames.pvd and frame identical" '[ $same -eq 1 ]'
  local timing='wall_seconds|per_second|_seconds"'
  check "$label: summary.json identical but for its wall-clock timings" \
    'diff <(grep -Ev "$timing" "$a/summary.json") <(grep -Ev "$timing" "$b/summary.json") > "$work/$label.diff"'
  check "$label: summary says completed" 'grep -q "\"status\": \"completed\"" "$b/summary.json"'
  check "$label: a completed run keeps no checkpoint" '[ ! -e "$a/checkpoint.bin" ] && [ ! -e "$b/checkpoint.bin" ]'
}

# Runs case $2 with the overrides in array $3 twice (uninterrupted; killed, resumed, stopped, resumed).
exercise() {
  local label=$1 case_file=$2; shift 2
  local a="$work/$label.a" b="$work/$label.b" pid rc state
  "$froude" run "$case_file" "$@" --out "$a" --threads 1 --quiet > "$work/$label.a.log" 2>&1
  check "$label: uninterrupted run completes" '[ $? -eq 0 ]'
  "$froude" run "$case_file" "$@" --out "$b" --threads 1 --quiet > "$work/$label.b.log" 2>&1 &
  pid=$!
  state=$(wait_past_checkpoint $pid "$b" 3)
  kill -KILL $pid 2> /dev/null; wait $pid 2> /dev/null
  check "$label: killed (SIGKILL) after a checkpoint, mid-run (got: $state)" '[ "$state" = ok ]'
  check "$label: summary.json of the killed run says running, with the checkpoint" \
    'grep -q "\"status\": \"running\"" "$b/summary.json" && grep -q "\"checkpoint\"" "$b/summary.json"'
  # Resume; stop it with SIGINT once it has written rows past its start (a checkpoint at the stop).
  n0=$(rows "$b/series.csv")  # as the killed run left it: the resumed run cuts it back to its checkpoint first
  "$froude" run --resume "$b" --threads 1 --quiet > "$work/$label.b2.log" 2>&1 &
  pid=$!
  for ((i = 0; i < 6000; i++)); do
    kill -0 $pid 2> /dev/null || break
    [ "$(rows "$b/series.csv")" -ge $((n0 + 3)) ] && break
    sleep 0.02
  done
  kill -INT $pid 2> /dev/null; wait $pid; rc=$?
  check "$label: the resumed run stopped by SIGINT exits 130 (got $rc)" '[ $rc -eq 130 ]'
  check "$label: a stopped run leaves a checkpoint" '[ -f "$b/checkpoint.bin" ]'
  "$froude" run --resume "$b" --threads 1 --quiet > "$work/$label.b3.log" 2>&1
  check "$label: the second resume completes" '[ $? -eq 0 ]'
  check "$label: the resumed run's first line names its own folder (not runs/<case>)" \
    'head -1 "$work/$label.b3.log" | grep -qF "resuming the run in $b"'
  compare_runs "$label" "$a" "$b"
}

exercise dam_break "$cases/dam_break_2d.toml" --set numerics.dx=0.05 --set time.end=0.3 \
  --set time.output_interval=0.05 --set time.checkpoint_interval=0.05

exercise flume "$cases/tailgate_toe.toml" --set numerics.dx=0.025 --set flume.length=2.0 \
  --set flume.jump_start=0.6 --set flume.initial_depth=0.25 --set flume.tailgate.x=1.6 \
  --set flume.tailgate.hold_toe_at=0.6 --set "jump.x_range=[0.0,1.5]" --set "jump.gauges=[0.3,1.0,1.4]" \
  --set "jump.velocity_stations=[0.3,1.2]" --set "jump.discharge_sections=[0.3,1.4]" --set time.end=0.2 \
  --set time.average_from=0.04 --set time.output_interval=0.04 --set time.series_interval=0.01 \
  --set time.checkpoint_interval=0.04

# Refusals (exit 2, nothing run): no checkpoint (a completed run), a changed case, a corrupt file.
"$froude" run --resume "$work/dam_break.a" > /dev/null 2> "$work/e1"; rc=$?
check "resume without a checkpoint exits 2 (got $rc)" '[ $rc -eq 2 ] && grep -q "no checkpoint" "$work/e1"'
"$froude" run --resume "$work/nowhere" > /dev/null 2> "$work/e2"; rc=$?
check "resume of a folder without a run exits 2 (got $rc)" '[ $rc -eq 2 ]'
"$froude" run "$cases/dam_break_2d.toml" --resume "$work/dam_break.a" > /dev/null 2> "$work/e3"; rc=$?
check "a case file and --resume together exit 2" '[ $rc -eq 2 ]'
d="$work/stopped"
"$froude" run "$cases/dam_break_2d.toml" --set numerics.dx=0.05 --out "$d" --threads 1 --quiet > /dev/null 2>&1 &
pid=$!
for ((i = 0; i < 6000; i++)); do [ "$(rows "$d/series.csv")" -ge 3 ] && break; sleep 0.02; done
kill -INT $pid; wait $pid
check "a stopped run without checkpoint keys writes a checkpoint" '[ -f "$d/checkpoint.bin" ]'
cp "$d/checkpoint.bin" "$work/good.bin"
sed -i 's/^artificial_viscosity = .*/artificial_viscosity = 0.07/' "$d/resolved.toml"
"$froude" run --resume "$d" > /dev/null 2> "$work/e4"; rc=$?
check "resume after resolved.toml changed exits 2 (got $rc)" '[ $rc -eq 2 ] && grep -q "resolved.toml" "$work/e4"'
"$froude" run "$cases/dam_break_2d.toml" --set numerics.dx=0.05 --set time.end=0.01 --set time.output_interval=0.01 \
  --out "$work/c2" --quiet > /dev/null 2>&1
cp "$work/good.bin" "$work/c2/checkpoint.bin"
"$froude" run --resume "$work/c2" > /dev/null 2> "$work/e5"; rc=$?
check "resume with another case's checkpoint exits 2 (got $rc)" '[ $rc -eq 2 ] && grep -q "case differs" "$work/e5"'
printf 'FROUDECKgarbage' > "$work/c2/checkpoint.bin"
"$froude" run --resume "$work/c2" > /dev/null 2> "$work/e6"; rc=$?
check "resume with a corrupt checkpoint exits 2 (got $rc)" '[ $rc -eq 2 ] && grep -q "checkpoint" "$work/e6"'
# Validation of the keys.
"$froude" check "$cases/dam_break_2d.toml" --set time.checkpoint_interval=5 > /dev/null 2> "$work/e7"; rc=$?
check "time.checkpoint_interval above time.end exits 2 naming the key" '[ $rc -eq 2 ] && grep -q "time.checkpoint_interval" "$work/e7"'
"$froude" check "$cases/dam_break_2d.toml" --set time.checkpoint_wall_interval=-1 > /dev/null 2> "$work/e8"; rc=$?
check "negative time.checkpoint_wall_interval exits 2 naming the key" '[ $rc -eq 2 ] && grep -q "time.checkpoint_wall_interval" "$work/e8"'

echo "checkpoint: $pass passed, $fail failed"
[ $fail -eq 0 ]
