#!/usr/bin/env bash
# tools/compare-commits.sh as a user runs it.
#   compare_commits_test.sh usage REPO              usage errors, unknown commits, bad SEEDS (fast)
#   compare_commits_test.sh two-commits REPO WORK   HEAD~1 against HEAD on two scenarios, 2 seeds,
#                                                   builds cached in WORK; then again, reusing them
set -uo pipefail
mode=$1 repo=$2
script=$repo/tools/compare-commits.sh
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
expect() {  # expect CODE TEXT DESCRIPTION
  [ "$rc" -eq "$1" ] || fail "$3: exit code $rc, expected $1; output:\n$out"
  grep -qF -- "$2" <<<"$out" || fail "$3: output lacks '$2'; output:\n$out"
}

case $mode in
  usage)
    run bash "$script"
    expect 2 "tools/compare-commits.sh BASE [CANDIDATE]" "no arguments"
    run bash "$script" --help
    expect 0 "SEEDS" "--help"
    run bash "$script" HEAD HEAD HEAD
    expect 2 "tools/compare-commits.sh BASE [CANDIDATE]" "three arguments"
    run bash "$script" no-such-commit-d41d8cd9
    expect 2 "unknown commit: 'no-such-commit-d41d8cd9'" "unknown base"
    run bash "$script" HEAD no-such-commit-d41d8cd9
    expect 2 "unknown commit: 'no-such-commit-d41d8cd9'" "unknown candidate"
    run env SEEDS=0 bash "$script" HEAD HEAD
    expect 2 "SEEDS='0'" "SEEDS=0"
    run env SEEDS=two bash "$script" HEAD HEAD
    expect 2 "SEEDS='two'" "SEEDS=two"
    run env JOBS=-1 bash "$script" HEAD HEAD
    expect 2 "JOBS='-1'" "JOBS=-1"
    run env SCENARIOS=" " bash "$script" HEAD HEAD
    expect 2 "SCENARIOS is empty" "empty SCENARIOS"
    ;;
  two-commits)
    work=$3
    git -C "$repo" rev-parse --verify --quiet HEAD~1 >/dev/null || { echo "SKIP: HEAD~1 not in this clone"; exit 77; }
    base=$(git -C "$repo" rev-parse HEAD~1)
    cand=$(git -C "$repo" rev-parse HEAD)
    base_tree=$(git -C "$repo" rev-parse "HEAD~1^{tree}")
    cand_tree=$(git -C "$repo" rev-parse "HEAD^{tree}")
    export HYPERDOG_COMPARE_CACHE=$work OUT=$work/out SEEDS=2 JOBS=2
    export SCENARIOS="scenarios/stand_hold.yaml scenarios/trot_forward.yaml"
    for pass in 1 2; do
      start=$SECONDS
      run bash "$script" HEAD~1 HEAD
      echo "--- pass $pass: exit code $rc in $((SECONDS - start)) s" >&2
      echo "$out" >&2
      for side in base candidate; do
        json=$OUT/$side/suite.json
        [ -f "$json" ] || { fail "pass $pass: no $json"; continue; }
        runs=$(grep -c '"name": "\(stand_hold\|trot_forward\)",' "$json" || true)
        grep -q '"count": 2' "$json" || fail "pass $pass: $json is not a 2-seed sweep"
        grep -q '"name": "stand_hold"' "$json" && grep -q '"name": "trot_forward"' "$json" ||
          fail "pass $pass: $json lacks a scenario ($runs rows)"
      done
      [ -x "$work/$base_tree/src/build/bin/hyperdog" ] || fail "pass $pass: no build of the base in $work/$base_tree"
      [ -x "$work/$cand_tree/src/build/bin/hyperdog" ] || fail "pass $pass: no build of the candidate in $work/$cand_tree"
      [ "$(git -C "$work/$base_tree/src" rev-parse HEAD)" = "$base" ] || fail "pass $pass: the base worktree is not at $base"
      [ "$(git -C "$work/$cand_tree/src" rev-parse HEAD)" = "$cand" ] || fail "pass $pass: the candidate worktree is not at $cand"
      if [ "$pass" -eq 2 ]; then
        [ "$(grep -c 'reusing the build' <<<"$out")" -eq 2 ] || fail "pass 2 did not reuse both builds"
      fi
      if "$work/$cand_tree/src/build/bin/hyperdog" --help | grep -qE '^ +compare( |$)'; then
        [ "$rc" -eq 0 ] || [ "$rc" -eq 1 ] || fail "pass $pass: exit code $rc from a comparison (0 or 1 expected)"
        [ -d "$OUT/compare" ] || fail "pass $pass: no $OUT/compare"
      else
        expect 2 "the candidate's hyperdog has no compare command" "pass $pass without compare"
      fi
    done
    ;;
  *)
    echo "usage: compare_commits_test.sh usage|two-commits REPO [WORK]" >&2
    exit 2
    ;;
esac
[ "$failures" -eq 0 ] || { echo "$failures check(s) failed" >&2; exit 1; }
echo "all checks passed"
