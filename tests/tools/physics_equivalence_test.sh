#!/usr/bin/env bash
# tools/physics-equivalence.sh as a user runs it.
# The candidate side runs Bullet's contact rows too (CANDIDATE_MODEL=solver): these test the check,
# not the compliant contact (sim/README.md, "Paw contact", has that table).
#   physics_equivalence_test.sh pass REPO BUILD WORK          the bundled scenarios, 5 seeds, the same
#                                                              physics on both sides: exit code 0,
#                                                              a table of five PASS rows per scenario
#   physics_equivalence_test.sh fail REPO BUILD WORK FIXTURE  the candidate side on a trot with
#                                                              ground friction 0.5: exit code 1 and
#                                                              the failing rows named
set -uo pipefail
mode=$1 repo=$2 build=$3 work=$4
script=$repo/tools/physics-equivalence.sh
failures=0
fail() {
  echo "FAIL: $*" >&2
  failures=$((failures + 1))
}
# Runs the script; sets rc and out (stdout and stderr).
run() {
  rc=0
  out=$("$@" 2>&1) || rc=$?
}
has() {  # has REGEX DESCRIPTION
  grep -qE -- "$1" <<<"$out" || fail "$2: output lacks /$1/; output:\n$out"
}
# Every run of a side's suite says in summary.json which paw contact it used.
contact_of_runs() {  # contact_of_runs DIR MODEL RUNS
  local n
  n=$(grep -l "\"contact_model\": \"$2\"" "$1"/*/seed-*/summary.json 2>/dev/null | wc -l)
  [ "$n" -eq "$3" ] || fail "$1: $n of $3 runs' summary.json say contact_model $2"
}

case $mode in
  pass)
    run env CANDIDATE_MODEL=solver bash "$script" "$build" "$work"
    echo "$out"
    [ "$rc" -eq 0 ] || fail "the bundled check: exit code $rc, expected 0"
    for s in trot_forward trot_backward walk_forward stand_hold; do
      has "^$s: PASS \(5 runs each, seeds 1\.\.5\)" "$s"
    done
    for m in "mean forward speed" "mean base height" "RMS roll" "RMS pitch" "mean stance slip"; do
      n=$(grep -cE "^  $m .* PASS$" <<<"$out")
      [ "$n" -eq 4 ] || fail "'$m': $n PASS rows, expected 4 (one per scenario)"
    done
    has "^equivalence: PASS, 4 scenarios, 0 failing rows$" "the verdict"
    contact_of_runs "$work/solver" solver 20
    contact_of_runs "$work/candidate" solver 20
    ;;
  fail)
    fixture=$5
    run env SEEDS=2 CANDIDATE_MODEL=solver bash "$script" "$build" "$work" "$fixture"
    echo "$out"
    [ "$rc" -eq 1 ] || fail "other physics: exit code $rc, expected 1"
    has "^trot_forward: FAIL \(2 runs each, seeds 1,2\)" "the scenario's verdict"
    # Friction 0.5 against 1.0: the trot is faster and slips more (measured: +14 %, x2.7).
    has "^  mean forward speed .* FAIL$" "the forward speed row"
    has "^  mean stance slip .* FAIL$" "the stance slip row"
    has "^  mean base height .* PASS$" "the height row (0.7 mm lower: within 1 mm)"
    has "^equivalence: FAIL, 1 scenario, [1-9][0-9]* failing rows?$" "the verdict"
    # Only the fixture's scenario ran, on both sides.
    [ "$(ls -d "$work"/solver/*/ | wc -l)" -eq 1 ] || fail "the solver side ran more than trot_forward"
    contact_of_runs "$work/solver" solver 2
    contact_of_runs "$work/candidate" solver 2
    # The command's bad input: a missing folder, labels that are not two names.
    run "$build/bin/hyperdog" equivalence "$work/no-such-suite" "$work/candidate"
    [ "$rc" -eq 2 ] || fail "a missing suite: exit code $rc, expected 2"
    has "no-such-suite" "a missing suite's message"
    run "$build/bin/hyperdog" equivalence "$work/solver" "$work/candidate" --labels solver
    [ "$rc" -eq 2 ] || fail "one label: exit code $rc, expected 2"
    has "--labels 'solver': must be two names" "one label's message"
    # A missing build is bad input.
    run bash "$script" "$work/no-such-build" "$work"
    [ "$rc" -eq 2 ] || fail "a missing build: exit code $rc, expected 2"
    has "no-such-build/bin/hyperdog: not found" "a missing build's message"
    ;;
  *)
    echo "usage: $0 pass|fail REPO BUILD WORK [FIXTURE]" >&2
    exit 2
    ;;
esac
if [ "$failures" -gt 0 ]; then
  echo "$failures check(s) failed" >&2
  exit 1
fi
echo "all checks passed"
