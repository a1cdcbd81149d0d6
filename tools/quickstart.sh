#!/usr/bin/env bash
# The main job: installs what is missing, builds, and runs every bundled scenario headless.
# Outputs go to out/<scenario>/ (summary.json, telemetry.csv).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j "$(nproc)" --target hyperdog

status=0
for scenario in scenarios/*.yaml; do
  name=$(basename "$scenario" .yaml)
  build/bin/hyperdog run "$scenario" --out "out/$name" || status=$?
done
echo "outputs: $(pwd)/out/"
exit $status
