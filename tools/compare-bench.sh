#!/usr/bin/env bash
# Times `hyperdog compare` (with its report) on two suites of every bundled scenario with 5
# seeds each: the baseline with seeds 1..5, the candidate with seeds 2..6 (4 in common, so
# the bootstrap pairs them). The suites are run once and reused.
#   tools/compare-bench.sh [BUILD_DIR] [OUT_DIR]      (defaults: build, out/compare-bench)
set -euo pipefail
build=${1:-build}
out=${2:-out/compare-bench}
bin="$build/bin/hyperdog"
[ -x "$bin" ] || { echo "compare-bench: $bin not found (build first)" >&2; exit 2; }
mkdir -p "$out"
for side in base:1 cand:2; do
  name=${side%%:*}
  seed_base=${side##*:}
  if [ ! -f "$out/$name/suite.json" ]; then
    echo "compare-bench: running the $name suite (22 scenarios x 5 seeds, seeds from $seed_base)"
    "$bin" suite scenarios --seeds 5 --seed-base "$seed_base" --jobs 2 --out "$out/$name" >"$out/$name.log" 2>&1 || true
  fi
done
runs=$(find -L "$out/base" "$out/cand" -name telemetry.csv | wc -l)
bytes=$(find -L "$out/base" "$out/cand" -name telemetry.csv -printf '%s\n' | awk '{s += $1} END {print s}')
start_ns=$(date +%s%N)
code=0
"$bin" compare "$out/base" "$out/cand" --out "$out/compare" --quiet || code=$?
end_ns=$(date +%s%N)
ms=$(((end_ns - start_ns) / 1000000))
echo "compare-bench: $runs telemetry files, $((bytes / 1000000)) MB; compare + report in $((ms / 1000)).$(printf %03d $((ms % 1000))) s (exit code $code)"
ls -l "$out/compare"
