#!/usr/bin/env bash
# The reference for the cluster tests: the README's unsharded `hyperdog suite` of the bundled
# scenarios, its first command in the section "Large sweeps", run as written.
#   single_run.sh SOURCE HYPERDOG WORK
# SOURCE: the source tree; HYPERDOG: the built binary; WORK: the folder to run in (emptied first,
# laid out like the repository's root). Leaves WORK/out/suite/ (junit.xml, suite.json, ...) and
# WORK/exit_code, the suite's. Exit code 0 when the suite ran (passed, or failed an expectation:
# exit code 0 or 1), else 1.
set -uo pipefail
src=$1 hyperdog=$2 work=$3
here=$(cd "$(dirname "$0")" && pwd)
# shellcheck source-path=SCRIPTDIR source=lib.sh
. "$here/lib.sh"
make_workdir "$work" "$hyperdog" "$src" || exit 1
command=$(readme_block "$src/README.md" '^build/bin/hyperdog suite scenarios/ --out out/suite --junit' |
  grep -E '^build/bin/hyperdog suite scenarios/ --out out/suite --junit') || exit 1
note "in $work: $command"
start=$SECONDS
(cd "$work" && bash -c "$command") >"$work/stdout.txt" 2>"$work/stderr.txt"
rc=$?
echo $rc >"$work/exit_code"
tail -1 "$work/stdout.txt"
note "unsharded suite: exit code $rc in $((SECONDS - start)) s"
[ $rc -le 1 ] || { cat "$work/stderr.txt" >&2; exit 1; }
[ -s "$work/out/suite/junit.xml" ] || { echo "FAIL: no $work/out/suite/junit.xml" >&2; exit 1; }
