#!/usr/bin/env bash
# The main job: installs what is missing, builds, and runs the bundled suite of scenarios
# headless, two at a time. Outputs go to out/<scenario>/ (summary.json, telemetry.csv, run.log),
# the JUnit report to out/report.xml. Exit code: 0 all passed, 1 an expectation failed, 2 bad input.
# The build's output goes to build/build.log.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh

mkdir -p build
log=build/build.log
start=$SECONDS
echo "quickstart: building hyperdog (log: $log) ..."
if ! { cmake -S . -B build -DCMAKE_BUILD_TYPE=Release && cmake --build build -j "$(nproc)" --target hyperdog; } >"$log" 2>&1; then
  echo "quickstart: the build failed; the full log is $log. Its errors:" >&2
  grep -E -A5 'error|Error' "$log" | head -80 >&2 || tail -40 "$log" >&2
  exit 2
fi
echo "quickstart: built in $((SECONDS - start)) s"

build/bin/hyperdog suite scenarios --jobs 2 --junit out/report.xml --out out --force
