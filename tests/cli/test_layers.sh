#!/usr/bin/env bash
# The layers' dependency rule (ARCHITECTURE.md "Three layers"): every #include "froude/..." of a file
# under src/froude/ points to its own layer or one below it.
#   foundations  core/ io/ case/   include only foundations
#   engine       engine/           includes foundations and engine/ (never flume/ or study/)
#   flume        flume/            includes foundations, engine/ and flume/ (never study/)
#   study        study/            includes every layer
# Also: every layer folder opens with its LAYER.md, and no source file is over kMaxLines lines.
# The check is first run on a small tree with a wrong include, which it must refuse (so this test
# can fail), then on the source tree.
# Usage: test_layers.sh SOURCE_ROOT
set -u
root="${1:?usage: test_layers.sh SOURCE_ROOT}"
kMaxLines=500

# check_tree SRC: prints one line per broken rule; returns 1 when there is any.
check_tree() {
  local src="$1" bad=0 d out
  # One pass over every file: "path:layer-of-include" lines, judged by awk.
  out=$(cd "$src" && find . -type f \( -name '*.hpp' -o -name '*.cpp' \) | sed 's|^\./||' | sort |
    xargs awk -v max="$kMaxLines" '
      function layer(p) {
        if (p ~ /^(core|io|case)\//) return "foundations"
        if (p ~ /^engine\//) return "engine"
        if (p ~ /^flume\//) return "flume"
        if (p ~ /^study\//) return "study"
        return "unknown"
      }
      BEGIN { rank["foundations"] = 0; rank["engine"] = 1; rank["flume"] = 2; rank["study"] = 3 }
      FNR == 1 {
        if (prev != "" && lines > max) printf "%s: %d lines (more than %d: split it by concept)\n", prev, lines, max
        prev = FILENAME; lines = 0
        if (layer(FILENAME) == "unknown") printf "%s: not in a layer folder (core io case engine flume study)\n", FILENAME
      }
      { lines = FNR }
      /^[ \t]*#[ \t]*include[ \t]*"froude\// {
        inc = $0; sub(/^[^"]*"froude\//, "", inc); sub(/".*/, "", inc)
        from = layer(FILENAME); to = layer(inc)
        if (from != "unknown" && (to == "unknown" || rank[to] > rank[from]))
          printf "%s (%s) includes froude/%s (%s): a dependency pointing up\n", FILENAME, from, inc, to
      }
      END { if (prev != "" && lines > max) printf "%s: %d lines (more than %d: split it by concept)\n", prev, lines, max }')
  [ -n "$out" ] && { echo "$out"; bad=1; }
  for d in core io case engine flume study; do
    if [ -d "$src/$d" ] && [ ! -f "$src/$d/LAYER.md" ]; then
      echo "$d/: no LAYER.md (what the layer holds and what it may include)"
      bad=1
    fi
  done
  return $bad
}

# 1. The check refuses an engine file that includes the flume layer, and a flume file that includes
#    the study layer.
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/engine" "$tmp/flume" "$tmp/study"
touch "$tmp/engine/LAYER.md" "$tmp/flume/LAYER.md" "$tmp/study/LAYER.md"
printf '#include "froude/core/vec.hpp"\n' > "$tmp/flume/ok.hpp"
printf '#include "froude/flume/ok.hpp"\n' > "$tmp/engine/wrong.hpp"
if out=$(check_tree "$tmp"); then
  echo "FAIL: the check accepted engine/wrong.hpp including froude/flume/ok.hpp"
  exit 1
fi
case "$out" in
  *"engine/wrong.hpp (engine) includes froude/flume/ok.hpp (flume)"*) ;;
  *) echo "FAIL: the check's message for a wrong include: $out"; exit 1 ;;
esac
rm "$tmp/engine/wrong.hpp"
printf '#include "froude/study/study.hpp"\n' > "$tmp/flume/wrong.hpp"
if out=$(check_tree "$tmp"); then
  echo "FAIL: the check accepted flume/wrong.hpp including froude/study/study.hpp"
  exit 1
fi
case "$out" in
  *"flume/wrong.hpp (flume) includes froude/study/study.hpp (study)"*) ;;
  *) echo "FAIL: the check's message for a wrong include: $out"; exit 1 ;;
esac

# 2. The source tree.
if ! out=$(check_tree "$root/src/froude"); then
  echo "FAIL: the layers' rules are broken:"
  echo "$out"
  exit 1
fi
echo "layers: $(find "$root/src/froude" -type f \( -name '*.hpp' -o -name '*.cpp' \) | wc -l) files, every include points down"
