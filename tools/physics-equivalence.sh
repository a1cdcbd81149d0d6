#!/usr/bin/env bash
# The physics equivalence check (sim/README.md, "Physics equivalence"): the trot, walk and stand
# scenarios over 5 seeds with Bullet's contact rows (`--contact-model solver`) and with the
# compliant paw contact (`--contact-model compliant`), then `hyperdog equivalence` of the two
# suites: one table per scenario, each run metric's means, their difference and its bound.
#   tools/physics-equivalence.sh [BUILD_DIR [OUT_DIR [CANDIDATE_SCENARIO...]]]
# BUILD_DIR: build (default); OUT_DIR: out/physics-equivalence, holding solver/ and candidate/;
# CANDIDATE_SCENARIO: files the candidate side runs in place of the bundled ones of the same
# file names, which the solver side then runs alone (to see the check fail on other physics:
# tests/tools/physics_equivalence_test.sh). From the environment: SEEDS (5), JOBS (2) and
# CANDIDATE_MODEL, the candidate side's --contact-model (compliant; solver checks the check:
# the same physics on both sides passes).
# Exit code 0 every row within its bound, 1 a row outside it (or a scenario not comparable),
# 2 bad input.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
out=${2:-out/physics-equivalence}
shift $(($# < 2 ? $# : 2))
seeds=${SEEDS:-5}
jobs=${JOBS:-2}
candidate_model=${CANDIDATE_MODEL:-compliant}
scenarios=(scenarios/trot_forward.yaml scenarios/trot_backward.yaml scenarios/walk_forward.yaml
  scenarios/stand_hold.yaml)
candidate=("${scenarios[@]}")
if (($# > 0)); then
  candidate=("$@")
  scenarios=()
  for f in "$@"; do scenarios+=("scenarios/$(basename "$f")"); done
fi
hyperdog="$build/bin/hyperdog"
if [[ ! -x $hyperdog ]]; then
  echo "error: $hyperdog: not found (build first, or give the build folder)" >&2
  exit 2
fi

# Both suites; a failing expectation (exit code 1) still gives metrics, anything else stops.
run_suite() {
  local model=$1 dir=$2
  shift 2
  local code=0
  echo "physics-equivalence: --contact-model $model, seeds 1..$seeds: $*" >&2
  "$hyperdog" suite "$@" --seeds "$seeds" --jobs "$jobs" --contact-model "$model" --out "$dir" --force \
    >"$dir.log" 2>&1 || code=$?
  if ((code != 0 && code != 1)); then
    echo "error: the $model suite exited with code $code ($dir.log):" >&2
    tail -n 5 "$dir.log" >&2
    exit 2
  fi
}
mkdir -p "$out"
run_suite solver "$out/solver" "${scenarios[@]}"
run_suite "$candidate_model" "$out/candidate" "${candidate[@]}"
"$hyperdog" equivalence "$out/solver" "$out/candidate" --labels "solver,$candidate_model"
