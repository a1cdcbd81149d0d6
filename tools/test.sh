#!/usr/bin/env bash
# Runs the whole test suite: installs what is missing, builds (warnings are errors), runs CTest.
#   tools/test.sh          Release build in build/
#   tools/test.sh asan     AddressSanitizer + UndefinedBehaviorSanitizer build in build-asan/
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh

preset=${1:-default}
case "$preset" in
  default) dir=build; flags=(-DCMAKE_BUILD_TYPE=Release) ;;
  asan) dir=build-asan; flags=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DHYPERDOG_SANITIZE=ON) ;;
  *) echo "usage: tools/test.sh [default|asan]" >&2; exit 2 ;;
esac

cmake -S . -B "$dir" -DHYPERDOG_WERROR=ON "${flags[@]}" >/dev/null
cmake --build "$dir" -j "$(nproc)"
ctest --test-dir "$dir" --output-on-failure -j "$(nproc)" --timeout 900
