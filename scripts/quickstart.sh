#!/usr/bin/env bash
# Quick start: install missing packages, build froude (Release) and run the default case.
# Usage: scripts/quickstart.sh [extra arguments for `froude run`]
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DFROUDE_BUILD_TESTS=OFF -DFROUDE_BUILD_BENCH=OFF > /dev/null
cmake --build build -j"$(nproc)" --target froude
./build/froude run cases/dam_break_2d.toml --out runs/dam_break_2d "$@"
if command -v python3 > /dev/null && [ -d ../shared/validation-data ]; then
  echo
  echo "Surge front against Martin & Moyce (1952):"
  python3 scripts/compare_front.py runs/dam_break_2d/series.csv front_x 1.0 | sed 's/^/  /'
fi
