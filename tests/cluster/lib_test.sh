#!/usr/bin/env bash
# The cluster tests' own checks, shown to fail when they should: the README's recipe blocks
# found (and a missing or doubled block refused), the JUnit comparison telling a lost test case
# and a changed verdict apart from a difference in times only (and its guard catching a
# comparison that cannot fail), and the process bookkeeping finding and killing what a test
# left running, also once the test itself was killed.
#   lib_test.sh SOURCE WORK
set -uo pipefail
src=$1 work=$2
here=$(cd "$(dirname "$0")" && pwd)
# shellcheck source-path=SCRIPTDIR source=lib.sh
. "$here/lib.sh"
rm -rf "$work" && mkdir -p "$work" || exit 1
errors=0
bad() {
  echo "FAIL: $*" >&2
  errors=$((errors + 1))
}

# --- The README's blocks: each of the three recipes is there once.
for pattern in '^#SBATCH --array' 'sbatch --parsable' '^parallel '; do
  readme_block "$src/README.md" "$pattern" >"$work/block" || bad "README.md: no single block for '$pattern'"
done
readme_block "$src/README.md" '^#SBATCH --array' | head -1 | grep -qxF '#!/bin/bash' ||
  bad "the batch script block does not start with #!/bin/bash"

# A block given twice, a block missing, a block outside the section: refused (exit code 2).
cat >"$work/README.md" <<'EOF'
# fixture

## Large sweeps: shards

```sh
parallel -j 4 echo {} ::: 1 2
```

```sh
parallel -j 2 echo {} ::: 3 4
```

## Other

```sh
sbatch --parsable elsewhere.sbatch
```
EOF
refused() {  # refused PATTERN TEXT: readme_block must exit 2 and say TEXT.
  local rc=0 err
  err=$(readme_block "$work/README.md" "$1" 2>&1 >/dev/null) || rc=$?
  [ $rc -eq 2 ] || bad "readme_block '$1' on the fixture: exit code $rc, expected 2"
  grep -qF -- "$2" <<<"$err" || bad "readme_block '$1': message lacks '$2': $err"
}
refused '^parallel ' "has 2 code blocks matching '^parallel ', expected 1"
refused 'sbatch --parsable' "has 0 code blocks matching 'sbatch --parsable', expected 1"
refused 'no such command' "has 0 code blocks"

# --- The comparison.
cat >"$work/a.xml" <<'EOF'
<testsuites name="hyperdog" tests="2" failures="0" errors="0" time="3.5">
  <testsuite name="hyperdog" tests="2" failures="0" errors="0" skipped="0" time="3.5">
    <testcase classname="hyperdog.scenarios" name="one" time="1.25">
      <properties>
        <property name="seed" value="1"/>
      </properties>
    </testcase>
    <testcase classname="hyperdog.scenarios" name="two" time="2.25"/>
  </testsuite>
</testsuites>
EOF
sed 's/time="[^"]*"/time="9.75"/g' "$work/a.xml" >"$work/b.xml"
same_junit_but_times "$work/a.xml" "$work/b.xml" 2>/dev/null || bad "JUnit files that differ in times only are reported different"
sed 's/name="two"/name="three"/' "$work/a.xml" >"$work/c.xml"
same_junit_but_times "$work/a.xml" "$work/c.xml" 2>/dev/null && bad "a renamed test case is not reported"
same_junit_but_times "$work/a.xml" "$work/missing.xml" 2>/dev/null && bad "a missing JUnit file is not reported"
failures=0
check_comparison_catches "$work/a.xml" "$work/b.xml" "$work/catches"
[ "$failures" -eq 0 ] || bad "check_comparison_catches: $failures failure(s) with a working comparison"
grep -c '<testcase' "$work/catches/dropped.xml" | grep -qx 1 || bad "dropped.xml does not hold one test case less"
grep -q '<failure message="altered"/>' "$work/catches/altered.xml" || bad "altered.xml holds no failure"
# With a comparison that cannot fail, both alterations pass unnoticed: the guard must say so.
(
  # shellcheck disable=SC2317 # called by check_comparison_catches
  same_junit_but_times() { return 0; }
  failures=0
  check_comparison_catches "$work/a.xml" "$work/b.xml" "$work/blind" 2>"$work/blind.err"
  [ "$failures" -eq 2 ]
) || bad "check_comparison_catches did not report a comparison that cannot fail twice: $(cat "$work/blind.err")"

# --- The process bookkeeping: a detached process carrying the marker is found and killed.
proc=$work/proc
mark=$(marker_of "$proc")
env "$mark" setsid --fork sleep 300 </dev/null >/dev/null 2>&1
sleep 0.5
[ -n "$(marked_pids "$proc")" ] || bad "a detached marked process is not found"
[ -z "$(marked_pids "$work/other")" ] || bad "a marker of another folder matches"
kill_marked "$proc" || bad "kill_marked failed"
[ -z "$(marked_pids "$proc")" ] || bad "kill_marked left $(marked_pids "$proc")"
# The watchdog: a shell that starts a detached marked process and then is SIGKILLed.
bash -c '. "$1"; start_watchdog "$2" "$3/watchdog.pid"; env "$4" setsid --fork sleep 300 </dev/null >/dev/null 2>&1
  sleep 0.5; kill -KILL $$' shell "$here/lib.sh" "$proc" "$work" "$mark" 2>/dev/null
[ -n "$(marked_pids "$proc")" ] || bad "no marked process right after the shell was killed (the fixture did not start one)"
for _ in $(seq 1 20); do
  [ -z "$(marked_pids "$proc")" ] && break
  sleep 0.25
done
[ -z "$(marked_pids "$proc")" ] || { bad "the watchdog left $(marked_pids "$proc")"; kill_marked "$proc"; }

[ $errors -eq 0 ] || { echo "$errors failure(s)" >&2; exit 1; }
echo "lib.sh: recipe blocks, JUnit comparison and process bookkeeping checked"
