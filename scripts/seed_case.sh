#!/usr/bin/env bash
# The seed's own case to its 30 s (cases/porous_jump.toml: q = 10.96 m^2/s, F1 = 3.5 under the seed's
# sluice gate, the staggered array 13.88 m from the gate; its verlet scheme, spray removal and 5 s
# inflow ramp) in the configuration docs/performance.md costs: variable resolution, fine to 25 m at
# coarse_ratio 4, and the tailwater from the fraction of Belanger's depth that
# studies/seed_porosity.toml starts each porosity at (0.85: 0.8, 0.68: 0.75; the array takes part of
# the momentum that depth would hold back; from the full depth the start's surge ran up to the inlet).
# The toe control then moves the tailwater. About 3 h of both cores a porosity; not part of any test.
# One run per porosity given (default 0.85 and 0.68), each in RUNS/seed_<porosity>. A run
# interrupted (Ctrl-C, a lost machine) continues from its last checkpoint (every 10 minutes of wall
# time) when the script is run again; a finished or unstable run is not run again (delete its
# folder to). A checkpoint resumes only with the build that wrote it, so a run's binary is kept
# beside its folder (RUNS/seed_<porosity>.froude) and the run resumes with it, whatever the checkout
# is now. Each run ends with froude's engineer's report; the script then prints its status,
# simulated time, wall time and particle-steps per second (summary.json).
# Usage: scripts/seed_case.sh [RUNS_DIR] [porosity ...]   e.g. scripts/seed_case.sh runs 0.85
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-runs}
shift || true
porosities=("$@")
[ ${#porosities[@]} -eq 0 ] && porosities=(0.85 0.68)
threads=$(nproc)
shared=${FROUDE_SHARED_DIR:-$(cd .. && pwd)/shared}
scripts/install-deps.sh
cmake -S . -B build-dev -DCMAKE_BUILD_TYPE=Release -DFROUDE_WERROR=ON -DFROUDE_SHARED_DIR="$shared" > /dev/null
cmake --build build-dev -j"$threads" --target froude
mkdir -p "$runs"
status_of() { /usr/bin/python3 -c 'import json,sys; print(json.load(open(sys.argv[1])).get("status", ""))' "$1"; }
for p in "${porosities[@]}"; do
  p=$(printf '%g' "$p")  # 0.850 and .85 are 0.85
  case "$p" in  # the starting tailwater: studies/seed_porosity.toml's overrides
    0) frac=0.6 ;; 0.68) frac=0.75 ;; 0.78 | 0.85) frac=0.8 ;; 1) frac=1.0 ;;
    *) echo "seed case: porosity $p is not one of the seed's (0, 0.68, 0.78, 0.85, 1)" >&2; exit 2 ;;
  esac
  dir="$runs/seed_$p"
  bin="$runs/seed_$p.froude"  # the build this run started with, which its checkpoints resume with
  status=""
  [ -f "$dir/summary.json" ] && status=$(status_of "$dir/summary.json")
  rc=0
  if [ "$status" = completed ] || [ "$status" = unstable ]; then
    echo "seed case, porosity $p: $status before ($dir; delete it to run again)"
  elif [ -f "$dir/checkpoint.bin" ] && [ -x "$bin" ]; then
    "$bin" run --resume "$dir" --threads "$threads" || rc=$?
  elif [ -f "$dir/checkpoint.bin" ]; then
    echo "seed case, porosity $p: $dir holds a checkpoint but not the build that wrote it ($bin);" \
      "resume it with that build (summary.json's version), or delete the folder to start again" >&2
    exit 2
  else
    cp build-dev/froude "$bin"
    "$bin" run cases/porous_jump.toml --set flume.porous.porosity="$p" --set flume.outlet.belanger_fraction=$frac \
      --set numerics.refinement.coarse_ratio=4 --set numerics.refinement.x_max=25 \
      --threads "$threads" --out "$dir" --overwrite || rc=$?
  fi
  # 0 completed, 3 unstable (its diagnosis above), 130 interrupted (run the script again to continue)
  if [ $rc -ne 0 ] && [ $rc -ne 3 ] && [ $rc -ne 130 ]; then
    echo "seed case, porosity $p: froude exited with $rc (see above)" >&2
    exit $rc
  fi
  [ -f "$dir/summary.json" ] || continue
  /usr/bin/python3 - "$dir/summary.json" "$p" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
print(f"seed case, porosity {sys.argv[2]}: {s['status']} at t = {s['time']:.2f} of {s['t_end']:g} s, "
      f"{s['wall_seconds'] / 3600:.2f} h of wall time on {s['threads']} threads, "
      f"{s['particle_steps_per_second']:.3g} particle-steps/s ({s['version']})")
PY
  [ $rc -eq 130 ] && exit 130  # Ctrl-C stops the script, not only this run
done
