#!/usr/bin/env bash
# Runs every libFuzzer target (tests/fuzz/) for SECONDS each (default 60), one after the other,
# each from its seeds and a corpus kept in build/tests/fuzz/corpus/<target>/ (it grows from run to
# run). Prints one line per target: executions, coverage (cov: edges, ft: features), crashes.
# A crash leaves its input in build/tests/fuzz/artifacts/; copy it to tests/fuzz/regressions/<target>/
# once fixed, so CTest replays it.
#   tools/fuzz.sh [SECONDS] [TARGET...]      targets: urdf scenario heightfield_png
#                                            heightfield_csv suite_json link (default: all)
# Needs the plain build (build/, `cmake --build build`), which builds the targets with clang.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(urdf scenario heightfield_png heightfield_csv suite_json link)
fuzz=build/tests/fuzz
[ -d "$fuzz/clang" ] || { echo "fuzz.sh: no $fuzz/clang: build first (cmake --build build)" >&2; exit 2; }

status=0
for t in "${targets[@]}"; do
  bin=$fuzz/clang/${t}_fuzz
  [ -x "$bin" ] || { echo "fuzz.sh: no $bin" >&2; exit 2; }
  mkdir -p "$fuzz/corpus/$t" "$fuzz/artifacts"
  log=$fuzz/$t.log
  set +e
  "$bin" "$fuzz/corpus/$t" -seed_inputs=@"$fuzz/seeds/$t.txt" -max_total_time="$seconds" -timeout=10 \
    -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$fuzz/artifacts/$t-" >"$log" 2>&1
  code=$?
  set -e
  runs=$(grep -oE 'stat::number_of_executed_units: *[0-9]+' "$log" | grep -oE '[0-9]+$' || echo '?')
  cov=$(grep -oE 'cov: [0-9]+ ft: [0-9]+' "$log" | tail -1 || true)
  crash=$([ $code -eq 0 ] && echo "no crash" || echo "CRASH (exit $code, see $log)")
  echo "fuzz.sh: $t: ${seconds} s, $runs executions, ${cov:-cov: ?}, $crash"
  [ $code -eq 0 ] || status=1
done
exit $status
