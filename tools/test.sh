#!/usr/bin/env bash
# Runs the whole test suite: installs what is missing, configures and builds with a preset
# (warnings are errors), runs CTest. The build's output goes to <build dir>/build.log; the
# terminal shows one line per phase, CTest's results and its summary.
#   tools/test.sh          preset `default`: Release build in build/
#   tools/test.sh asan     preset `asan`: AddressSanitizer + UndefinedBehaviorSanitizer in build-asan/
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh

preset=${1:-default}
case "$preset" in
  default) dir=build ;;
  asan) dir=build-asan ;;
  *) echo "usage: tools/test.sh [default|asan]" >&2; exit 2 ;;
esac
mkdir -p "$dir"
log="$dir/build.log"

# A failed phase shows the log's errors and where the whole log is.
fail() {
  echo "test.sh: $1 failed; the full log is $log. Its errors:" >&2
  grep -E -A5 'error|Error|FAILED' "$log" | head -80 >&2 || tail -40 "$log" >&2
  exit 1
}

start=$SECONDS
echo "test.sh: configuring and building (preset $preset, log: $log) ..."
cmake --preset "$preset" >"$log" 2>&1 || fail "configure"
cmake --build --preset "$preset" -j "$(nproc)" >>"$log" 2>&1 || fail "build"
echo "test.sh: built in $((SECONDS - start)) s; running the tests"
ctest --preset "$preset" -j "$(nproc)" --timeout 900
