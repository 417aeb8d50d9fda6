#!/usr/bin/env bash
# `froude keys`: docs/case-reference.md is what `froude keys --markdown` prints (the schema in
# src/froude/case/schema.hpp is the one source); one table's keys; an unknown table exits 2 naming
# the allowed tables.
set -uo pipefail
froude="$1"; root="$2"; work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
fail=0; pass=0
check() { if eval "$2"; then pass=$((pass+1)); else echo "FAIL: $1"; fail=$((fail+1)); fi; }

"$froude" keys --markdown > "$work/ref.md"; rc=$?
check "keys --markdown exits 0" '[ $rc -eq 0 ]'
if ! diff -u "$root/docs/case-reference.md" "$work/ref.md" > "$work/diff"; then
  head -n 40 "$work/diff"
  echo "FAIL: docs/case-reference.md is out of date with the schema: run"
  echo "      $froude keys --markdown > $root/docs/case-reference.md"
  fail=$((fail+1))
else
  pass=$((pass+1))
fi

"$froude" keys physics > "$work/physics"; rc=$?
check "keys physics exits 0" '[ $rc -eq 0 ]'
check "keys physics gives rho0 with its default, unit and range" 'grep -q "^  physics.rho0 = 1000.0  (float, kg/m³, allowed \[1, 100000\])" "$work/physics"'
check "keys physics includes its sub-table" 'grep -q "^\[physics.monaghan_kos\]" "$work/physics" && grep -q "physics.monaghan_kos.wall_viscosity" "$work/physics"'
check "keys physics gives no other table" '! grep -q "numerics\.dx" "$work/physics"'
"$froude" keys numerics > "$work/numerics"
check "named options list their names" 'grep -q "numerics.kernel = \"wendland_c2\"  (string, allowed \"wendland_c2\", \"quintic\", \"cubic_spline\")" "$work/numerics"'

"$froude" keys > "$work/all"; rc=$?
check "keys exits 0" '[ $rc -eq 0 ]'
check "keys lists every table" 'for t in "[case]" "[[fluid]]" "[flume.inlet]" "[jump]"; do grep -qF "$t" "$work/all" || exit 1; done'

"$froude" keys flume.nope > /dev/null 2> "$work/e1"; rc=$?
check "unknown table exits 2 (got $rc)" '[ $rc -eq 2 ]'
check "unknown table named with the allowed tables" 'grep -q "unknown table \"flume.nope\"; allowed tables: case, domain, physics" "$work/e1" && grep -q "flume.inlet" "$work/e1"'
"$froude" keys physics --markdown > /dev/null 2>&1; rc=$?
check "--markdown with a table is a usage error (got $rc)" '[ $rc -eq 2 ]'

echo "keys: $pass passed, $fail failed"
[ $fail -eq 0 ]
