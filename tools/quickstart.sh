#!/usr/bin/env bash
# The main job: installs what is missing, builds, and runs the bundled suite of scenarios
# headless, two at a time. Outputs go to out/<scenario>/ (summary.json, telemetry.csv, run.log),
# the JUnit report to out/report.xml. Exit code: 0 all passed, 1 an expectation failed, 2 bad input.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j "$(nproc)" --target hyperdog

build/bin/hyperdog suite scenarios --jobs 2 --junit out/report.xml --out out
