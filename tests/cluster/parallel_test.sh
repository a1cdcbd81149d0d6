#!/usr/bin/env bash
# The README's GNU parallel recipe (four shards, then the merge), taken from its code block and
# run as it stands.
#   parallel_test.sh SOURCE HYPERDOG SINGLE WORK
# SOURCE: the source tree (its README.md holds the recipe); HYPERDOG: the built binary; SINGLE:
# the output of single_run.sh (the unsharded suite); WORK: a folder this script owns (emptied
# first).
# Exit code 0: the merged JUnit equals the single run's but for times; 1: anything else.
set -uo pipefail
src=$1 hyperdog=$2 single=$3/out/suite/junit.xml work=$4
readme=$src/README.md
here=$(cd "$(dirname "$0")" && pwd)
# shellcheck source-path=SCRIPTDIR source=lib.sh
. "$here/lib.sh"

command -v parallel >/dev/null ||
  { echo "FAIL: GNU parallel not found (Debian parallel; tools/install-deps.sh installs it)" >&2; exit 1; }
kill_marked "$work" || { echo "FAIL: processes of an earlier run in $work cannot be killed" >&2; exit 1; }
rm -rf "$work"
recipe=$work/recipe
make_workdir "$recipe" "$hyperdog" "$src" || exit 1
readme_block "$readme" '^parallel ' >"$work/recipe.sh" || exit 1
note "running in $recipe:"
cat "$work/recipe.sh" >&2

# A HOME of its own, where GNU parallel finds that its citation notice was acknowledged (and
# keeps its files).
mkdir -p "$work/home/.parallel" && touch "$work/home/.parallel/will-cite"
mark=$(marker_of "$work")
trap 'kill_marked "$work"; exit 1' INT TERM HUP
start_watchdog "$work" "$work/watchdog.pid"
start=$SECONDS
(cd "$recipe" && env "$mark" HOME="$work/home" bash "$work/recipe.sh" </dev/null) >"$work/recipe.out" 2>&1
rc=$?
note "recipe done in $((SECONDS - start)) s, exit code $rc (the merge's)"
tail -5 "$work/recipe.out" >&2

single_rc=$(cat "$3/exit_code" 2>/dev/null)
[ "$rc" = "$single_rc" ] || fail "the recipe exits with $rc, the single run with ${single_rc:-?}"
for k in 1 2 3 4; do
  [ -s "$recipe/out/shard-$k/suite.json" ] || fail "shard $k: no out/shard-$k/suite.json"
done
[ -s "$recipe/out/merged/suite.json" ] || fail "no out/merged/suite.json"
if same_junit_but_times "$recipe/out/junit.xml" "$single"; then
  note "merged JUnit of 4 GNU parallel shards = the single run's JUnit but for times ($(grep -c '<testcase' "$single") test cases)"
else
  fail "the merged JUnit ($recipe/out/junit.xml) differs from the single run's ($single)"
fi
[ -s "$recipe/out/junit.xml" ] && check_comparison_catches "$recipe/out/junit.xml" "$single" "$work/altered"

left=$(marked_pids "$work")
# shellcheck disable=SC2086
[ -z "$left" ] || { fail "still running after the recipe (killed now): $(describe_pids $left)"; kill_marked "$work"; }
stop_watchdog "$work/watchdog.pid"
[ "$failures" -eq 0 ] || { echo "$failures failure(s)" >&2; exit 1; }
