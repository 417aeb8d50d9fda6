#!/usr/bin/env bash
# Every shipped case passes `froude check` (its flume expanded and built: the same set-up as a run),
# and every shipped study passes `froude study --plan` (each of its cases parsed, validated and built;
# the seed's study builds 30 cases of 300,000-470,000 particles, about a minute).
set -uo pipefail
froude="$1"; root="$2"; work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
fail=0; pass=0
for f in "$root"/cases/*.toml; do
  if "$froude" check "$f" > /dev/null 2> "$work/err"; then pass=$((pass+1)); else echo "FAIL: check $f"; cat "$work/err"; fail=$((fail+1)); fi
done
for f in "$root"/studies/*.toml; do
  if "$froude" study "$f" --plan --jobs 1 --threads 1 --out "$work/plan" > "$work/out" 2> "$work/err" && grep -q "total:" "$work/out" && [ ! -e "$work/plan" ]; then
    pass=$((pass+1))
  else
    echo "FAIL: study --plan $f"; cat "$work/err"; fail=$((fail+1))
  fi
done
echo "$pass passed, $fail failed"
[ $fail -eq 0 ]
