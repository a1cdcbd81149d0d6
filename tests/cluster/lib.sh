# shellcheck shell=bash
# Shared by the cluster tests: the README's sweep recipes taken from its code blocks, the work
# folder they run in, the JUnit comparison and the process bookkeeping. Sourced, not run.

failures=0
fail() {
  echo "FAIL: $*" >&2
  failures=$((failures + 1))
}
note() { echo "-- [${SECONDS} s] $*" >&2; }

# readme_block README PATTERN: prints the one fenced code block of README's section "Large
# sweeps" holding a line that matches the extended regex PATTERN; exit code 2 (and a message)
# when none or more than one does, so the test fails when the README's recipe changes shape.
readme_block() {
  local readme=$1 pattern=$2
  local dir
  dir=$(mktemp -d) || return 2
  awk -v dir="$dir" '
    /^## / { in_section = ($0 ~ /^## Large sweeps/) }
    !in_section { next }
    /^```/ { if (in_block) { in_block = 0; close(file) } else { in_block = 1; n++; file = dir "/" n; printf "" > file }; next }
    in_block { print > file }
  ' "$readme"
  local matches=()
  for f in "$dir"/*; do
    [ -f "$f" ] && grep -qE -- "$pattern" "$f" && matches+=("$f")
  done
  if [ ${#matches[@]} -ne 1 ]; then
    echo "error: $readme: section 'Large sweeps' has ${#matches[@]} code blocks matching '$pattern', expected 1" >&2
    rm -rf "$dir"
    return 2
  fi
  cat "${matches[0]}"
  rm -rf "$dir"
}

# make_workdir DIR HYPERDOG SOURCE: a fresh folder laid out like the repository's root, where
# the recipes' relative paths resolve: build/bin/hyperdog links to the built binary, scenarios/
# and models/ (the scenarios' `model: ../models/...`) to the source tree's; out/ does not exist
# yet, as in a fresh checkout.
make_workdir() {
  local dir=$1 hyperdog source
  hyperdog=$(readlink -f "$2") && source=$(readlink -f "$3") || return 1
  rm -rf "$dir" && mkdir -p "$dir/build/bin" && ln -s "$hyperdog" "$dir/build/bin/hyperdog" &&
    ln -s "$source/scenarios" "$dir/scenarios" && ln -s "$source/models" "$dir/models"
}

# without_times FILE: the JUnit file with every time="..." attribute removed.
without_times() { sed -E 's/ time="[^"]*"//g' "$1"; }

# same_junit_but_times A B: exit code 0 when the two JUnit files are equal but for times, else
# 1 with their difference printed.
same_junit_but_times() {
  [ -s "$1" ] || { echo "$1: missing or empty" >&2; return 1; }
  [ -s "$2" ] || { echo "$2: missing or empty" >&2; return 1; }
  diff <(without_times "$1") <(without_times "$2") >&2
}

# check_comparison_catches MERGED SINGLE WORK: the comparison must tell a merged JUnit with
# one test case dropped, and one with a passed case turned into a failure, from the single
# run's; a comparison that cannot fail would let a lost shard through.
check_comparison_catches() {
  local merged=$1 single=$2 work=$3
  mkdir -p "$work"
  # Drop the first <testcase .../> or <testcase ...>...</testcase>.
  awk '!done && !skip && /<testcase/ { done = 1; if ($0 !~ /\/>[[:space:]]*$/) skip = 1; next }
       skip { if ($0 ~ /<\/testcase>/) skip = 0; next }
       { print }' "$merged" >"$work/dropped.xml"
  if same_junit_but_times "$work/dropped.xml" "$single" 2>/dev/null; then
    fail "the comparison did not notice a test case missing from the merged JUnit"
  fi
  # The first test case given a failure.
  sed '0,/<\/testcase>/s//<failure message="altered"\/><\/testcase>/' "$merged" >"$work/altered.xml"
  if cmp -s "$work/altered.xml" "$merged"; then
    fail "no test case in $merged to alter"
  elif same_junit_but_times "$work/altered.xml" "$single" 2>/dev/null; then
    fail "the comparison did not notice a verdict changed in the merged JUnit"
  fi
}

# Every process a cluster test starts carries HYPERDOG_CLUSTER_TEST=<its work folder> in its
# environment, and so do their children (daemons, job steps, the jobs' runs): that is how the
# test finds what it left running, even after a daemon detached from it.
marker_of() { echo "HYPERDOG_CLUSTER_TEST=$1"; }

# marked_pids WORK: the processes carrying WORK's marker, one per line.
marked_pids() {
  grep -lzxF -- "$(marker_of "$1")" /proc/[0-9]*/environ 2>/dev/null | sed -E 's|^/proc/([0-9]+)/environ$|\1|' |
    grep -vxF "$$"
}

# describe_pids PID...: "pid (command line)" for each.
describe_pids() {
  local p
  for p in "$@"; do
    printf '%s (%s)\n' "$p" "$(tr '\0' ' ' 2>/dev/null <"/proc/$p/cmdline")"
  done
}

# kill_marked WORK: SIGKILL every process carrying WORK's marker, until none is left (10 s).
kill_marked() {
  local pids
  for _ in $(seq 1 20); do
    pids=$(marked_pids "$1")
    [ -z "$pids" ] && return 0
    # shellcheck disable=SC2086
    kill -KILL $pids 2>/dev/null
    sleep 0.5
  done
  return 1
}

# start_watchdog WORK PIDFILE [DIR]: a detached process (its pid in PIDFILE) that kills WORK's
# marked processes (and removes DIR) once this shell is gone, however it ended (SIGKILL from a
# CTest timeout included); stop_watchdog PIDFILE ends it after a clean stop.
start_watchdog() {
  local work=$1 pidfile=$2 dir=${3:-} lib
  lib=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/lib.sh
  rm -f "$pidfile"
  # shellcheck disable=SC2016 # expanded by the watchdog's shell
  setsid --fork bash -c 'echo $$ >"$4"; . "$1"
    while kill -0 "$2" 2>/dev/null; do sleep 1; done; kill_marked "$3"; [ -z "$5" ] || rm -rf "$5"' \
    watchdog "$lib" "$$" "$work" "$pidfile" "$dir" </dev/null >/dev/null 2>&1
}
stop_watchdog() {
  for _ in $(seq 1 20); do [ -s "$1" ] && break; sleep 0.1; done
  [ -s "$1" ] && kill "$(cat "$1")" 2>/dev/null
  rm -f "$1"
}
