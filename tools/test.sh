#!/usr/bin/env bash
# Runs the whole test suite: installs what is missing, configures and builds with a preset
# (warnings are errors), runs CTest. The build's output goes to <build dir>/build.log; the
# terminal shows one line per phase, CTest's results and its summary.
#   tools/test.sh          preset `default`: Release build in build/, every test but the soak tests
#   tools/test.sh asan     preset `asan`: AddressSanitizer + UndefinedBehaviorSanitizer in build-asan/
#   tools/test.sh long     test preset `long`: only the soak tests (label long, tests/README.md), build/
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh

preset=${1:-default}
case "$preset" in
  default) dir=build build_preset=default ;;
  asan) dir=build-asan build_preset=asan ;;
  long) dir=build build_preset=default ;;
  *) echo "usage: tools/test.sh [default|asan|long]" >&2; exit 2 ;;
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
echo "test.sh: configuring and building (preset $build_preset, log: $log) ..."
cmake --preset "$build_preset" >"$log" 2>&1 || fail "configure"
cmake --build --preset "$build_preset" -j "$(nproc)" >>"$log" 2>&1 || fail "build"
echo "test.sh: built in $((SECONDS - start)) s; running the tests (test preset $preset)"
# The soak tests set their own, longer timeouts.
ctest --preset "$preset" -j "$(nproc)" --timeout 900
