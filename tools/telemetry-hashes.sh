#!/usr/bin/env bash
# Prints the SHA-256 of every bundled scenario's telemetry.csv, one line per scenario, for
# checking that a change leaves the simulation bit-identical:
#   tools/telemetry-hashes.sh [BUILD_DIR] > before.txt   ...change, rebuild...
#   tools/telemetry-hashes.sh [BUILD_DIR] | diff before.txt -
# Runs the suite (two at a time) into a temporary folder; extra arguments go to `hyperdog suite`
# (e.g. --firmware where supported).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
shift || true
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$build/bin/hyperdog" suite scenarios --jobs 2 --out "$out" "$@" >/dev/null 2>&1 || true
for f in "$out"/*/telemetry.csv; do
  name=$(basename "$(dirname "$f")")
  echo "$(sha256sum "$f" | cut -c1-64)  $name"
done
