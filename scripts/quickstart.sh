#!/usr/bin/env bash
# Quick start: install missing packages, build froude (Release) and run the default case.
# Usage: scripts/quickstart.sh [extra arguments for `froude run`]
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DFROUDE_BUILD_TESTS=OFF -DFROUDE_BUILD_BENCH=OFF > /dev/null
cmake --build build -j"$(nproc)" --target froude
# The default case: a jump held on a porous cylinder array; the run ends with the engineer's report
# (F1, y1, y2, y2/y1 beside Belanger's, E_L/E1, the jump length, the toe, steady or not, warnings).
# --overwrite: the script reruns into the same folder, replacing the previous run.
./build/froude run cases/porous_jump_quick.toml --out runs/porous_jump_quick --overwrite "$@"
