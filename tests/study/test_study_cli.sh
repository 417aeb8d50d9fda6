#!/usr/bin/env bash
# `froude study` end to end on tests/study/tiny_study.toml (four 0.3 s cases):
#  - --plan lists every case with its particle counts and estimate, runs nothing;
#  - bad study files exit 2 naming the key (a study key, or the case key with the case);
#  - a run writes study.csv (a row per case), study_columns.csv (units), study.json, each case's
#    folder, figures and report.html (every case named in it);
#  - porosity 0 builds a solid block (porosity_built 0, no fluid in the region) and porosity 1 no
#    obstacle (the fluid fills every lattice site of the region at t = 0: fraction 1);
#  - Ctrl-C stops the running cases (exit 130, their status "interrupted", each with a checkpoint);
#    the rerun runs only the cases that are not complete, the stopped ones from their checkpoints
#    (`froude run --resume`), and a third run none.
set -uo pipefail
froude="$1"; here="$(cd "$(dirname "$0")" && pwd)"; work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
fail=0; pass=0
check() { if eval "$2"; then pass=$((pass+1)); else echo "FAIL: $1"; fail=$((fail+1)); fi; }
study="$here/tiny_study.toml"

"$froude" study "$study" --plan --out "$work/plan" > "$work/p" 2>&1; rc=$?
check "plan exits 0 (got $rc)" '[ $rc -eq 0 ]'
check "plan lists the four cases" '[ $(grep -c "porosity" "$work/p") -ge 4 ] && grep -q "total:" "$work/p"'
check "plan runs nothing" '[ ! -e "$work/plan" ]'

sed 's/^combine_typo.*//; s/^departures = .*/departures = "x"\nfactorz = 1/' "$study" > "$work/bad1.toml"
sed -i "s#base_case = \"../../cases#base_case = \"$here/../../cases#" "$work/bad1.toml"
"$froude" study "$work/bad1.toml" --plan > /dev/null 2> "$work/e1"; rc=$?
check "unknown study key exits 2 naming it (got $rc)" '[ $rc -eq 2 ] && grep -q "study.factorz" "$work/e1"'
sed 's/\[0, 1.0\]/[0, 1.5]/' "$study" > "$work/bad2.toml"
sed -i "s#base_case = \"../../cases#base_case = \"$here/../../cases#" "$work/bad2.toml"
"$froude" study "$work/bad2.toml" --plan > /dev/null 2> "$work/e2"; rc=$?
check "bad factor value exits 2 naming the case key and the case (got $rc)" \
  '[ $rc -eq 2 ] && grep -q "flume.porous.porosity" "$work/e2" && grep -q "study case" "$work/e2"'

# Interrupt the first run once a case is under way.
out="$work/out"
"$froude" study "$study" --out "$out" --jobs 2 --threads 1 > "$work/r1" 2>&1 &
pid=$!
for _ in $(seq 1 200); do [ -s "$out/cases/porosity0_froude3.0/series.csv" ] && break; sleep 0.1; done
kill -INT $pid; wait $pid; rc=$?
check "interrupted study exits 130 (got $rc)" '[ $rc -eq 130 ]'
check "study.csv marks the stopped cases" 'grep -q "interrupted\|pending" "$out/study.csv"'
check "the stopped cases left checkpoints" 'ls "$out"/cases/*/checkpoint.bin > /dev/null 2>&1'

"$froude" study "$study" --out "$out" --jobs 2 --threads 1 > "$work/r2" 2>&1; rc=$?
check "resumed study exits 0 (got $rc)" '[ $rc -eq 0 ]'
check "the rerun continues the stopped cases from their checkpoints" 'grep -q "continues from its checkpoint" "$work/r2"'
check "study.csv has a completed row per case" '[ $(grep -c ",completed," "$out/study.csv") -eq 4 ]'
check "every column has a unit" '[ $(wc -l < "$out/study_columns.csv") -eq $(( $(head -1 "$out/study.csv" | tr "," "\n" | wc -l) + 1 )) ]'
check "study.json lists the cases" 'grep -q "\"cases\"" "$out/study.json" && grep -q "porosity1.0_froude3.5" "$out/study.json"'
for c in porosity0_froude3.0 porosity1.0_froude3.0 porosity0_froude3.5 porosity1.0_froude3.5; do
  check "case $c completed" 'grep -q "\"status\": \"completed\"" "$out/cases/$c/summary.json"'
done
col() { head -1 "$out/study.csv" | tr ',' '\n' | grep -n -x "$1" | cut -d: -f1; }
val() { grep "^$1," "$out/study.csv" | cut -d, -f"$(col "$2")"; }
check "porosity 0 is a solid block" '[ "$(val porosity0_froude3.5 porosity_built)" = "0" ] && [ "$(val porosity0_froude3.5 porosity_fluid)" = "0" ]'
check "porosity 1 leaves the region to the fluid (fraction 1)" '[ "$(val porosity1.0_froude3.5 porosity_fluid)" = "1" ]'
if /usr/bin/python3 -c "import matplotlib" 2>/dev/null; then
  check "report names every case and embeds fig7" \
    'for c in porosity0_froude3.0 porosity1.0_froude3.0 porosity0_froude3.5 porosity1.0_froude3.5; do grep -q "$c" "$out/report.html" || exit 1; done; grep -q "fig7_depth_ratio" "$out/report.html"'
fi
stamp=$(stat -c %Y "$out/cases/porosity0_froude3.5/summary.json")
"$froude" study "$study" --out "$out" --no-plots > "$work/r3" 2>&1; rc=$?
check "a complete study runs nothing again (got $rc)" \
  '[ $rc -eq 0 ] && grep -q "4 case(s) already complete" "$work/r3" && [ "$(stat -c %Y "$out/cases/porosity0_froude3.5/summary.json")" = "$stamp" ]'

echo "$pass passed, $fail failed"
[ $fail -eq 0 ] || { echo "--- first run"; cat "$work/r1"; echo "--- second run"; cat "$work/r2"; }
[ $fail -eq 0 ]
