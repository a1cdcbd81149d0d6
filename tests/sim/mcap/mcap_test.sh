#!/usr/bin/env bash
# End-to-end tests of `hyperdog run --mcap` and `suite --mcap` through the independent MCAP
# reader (tools/mcap-reader/mcap_dump.mjs: @mcap/core and @foxglove/rosmsg2-serialization under
# nodejs; every CRC, index and the summary checked):
#   mcap_test.sh CASE HYPERDOG NODE READER SCENARIO_DIR MODEL WORK_DIR
# CASE: run (none and zstd, each compared with the run's CSV), mismatch (the comparison fails
# against another seed's CSV and a CSV with one value off), suite (--mcap, a seed sweep),
# bad_path (exit 2 naming the path), killed (a SIGKILLed run's .partial read up to its last chunk),
# interrupted (a SIGTERMed run's file closed).
set -euo pipefail
case_=$1 hyperdog=$2 node=$3 reader=$4 scenarios=$5 model=$6 work=$7
here=$(cd "$(dirname "$0")" && pwd)
compare="$here/mcap_vs_csv.mjs"
scenario="$scenarios/link_loss_failsafe.yaml"  # controller, twin, protection events, a /joy gap
rm -rf "$work" && mkdir -p "$work"

# Decoded messages of FILE into OUT.json.
read_mcap() { "$node" "$reader" "$1" > "$2"; }

case $case_ in
  run)
    for c in none zstd; do
      "$hyperdog" run "$scenario" --out "$work/$c" --mcap "$work/$c/run.mcap" --mcap-compression "$c" --quiet || true
      test -f "$work/$c/run.mcap" && test ! -e "$work/$c/run.mcap.partial"
      read_mcap "$work/$c/run.mcap" "$work/$c/messages.json"
      "$node" "$compare" "$work/$c/messages.json" "$work/$c" "$model"
    done
    # Compression changes the file, never the messages.
    msgs='console.log(JSON.stringify(require(process.argv[1]).messages))'
    cmp <("$node" -e "$msgs" "$work/none/messages.json") <("$node" -e "$msgs" "$work/zstd/messages.json")
    echo "zstd $(stat -c %s "$work/zstd/run.mcap") bytes, none $(stat -c %s "$work/none/run.mcap") bytes"
    # Recording never changes the simulation: the same telemetry without --mcap, bit for bit.
    "$hyperdog" run "$scenario" --out "$work/plain" --quiet || true
    cmp "$work/plain/telemetry.csv" "$work/zstd/telemetry.csv"
    ;;
  mismatch)
    "$hyperdog" run "$scenario" --out "$work/s1" --seed 1 --mcap "$work/s1/run.mcap" --quiet || true
    "$hyperdog" run "$scenario" --out "$work/s2" --seed 2 --quiet || true
    read_mcap "$work/s1/run.mcap" "$work/s1/messages.json"
    "$node" "$compare" "$work/s1/messages.json" "$work/s1" "$model"
    # The same file against another seed's telemetry: the comparison must see the difference.
    cp "$work/s1/summary.json" "$work/s2/summary.json"
    if "$node" "$compare" "$work/s1/messages.json" "$work/s2" "$model"; then
      echo "FAIL: the MCAP file of seed 1 matched the CSV of seed 2"; exit 1
    fi
    # One value off by its last digit in a copy of the CSV.
    mkdir -p "$work/off" && cp "$work/s1/summary.json" "$work/off/"
    awk -F, 'BEGIN{OFS=","} NR==3{$2=$2+1e-9} {print}' "$work/s1/telemetry.csv" > "$work/off/telemetry.csv"
    if "$node" "$compare" "$work/s1/messages.json" "$work/off" "$model"; then
      echo "FAIL: a base x off by 1e-9 m went unnoticed"; exit 1
    fi
    echo "the comparison fails against another seed's CSV and a CSV with one value off"
    ;;
  suite)
    "$hyperdog" suite "$scenarios/push_standing.yaml" "$scenarios/stand_hold.yaml" --seeds 2 --jobs 2 \
      --out "$work/suite" --mcap --force > "$work/suite.log" 2>&1 || true
    for d in "$work"/suite/*/seed-*; do
      test -f "$d/run.mcap" || { echo "FAIL: no $d/run.mcap"; cat "$work/suite.log"; exit 1; }
      read_mcap "$d/run.mcap" "$d/messages.json"
      "$node" "$compare" "$d/messages.json" "$d" "$model"
      grep -q -- "--mcap $d/run.mcap" "$d/run.log"
    done
    test "$(ls -d "$work"/suite/*/seed-* | wc -l)" = 4
    ;;
  bad_path)
    for p in "$work/no/such/folder/run.mcap" "/proc/run.mcap"; do
      set +e
      "$hyperdog" run "$scenario" --out "$work/bad" --mcap "$p" --quiet 2> "$work/err.txt"
      code=$?
      set -e
      test $code = 2 || { echo "FAIL: exit $code for --mcap $p"; cat "$work/err.txt"; exit 1; }
      grep -qF "$p" "$work/err.txt" || { echo "FAIL: the error does not name $p"; cat "$work/err.txt"; exit 1; }
      # Before the run: no summary, and no telemetry left behind.
      test ! -e "$work/bad/summary.json"
      test ! -e "$work/bad/telemetry.csv.partial" || { echo "FAIL: telemetry.csv.partial left for --mcap $p"; exit 1; }
    done
    set +e
    "$hyperdog" run "$scenario" --out "$work/bad" --mcap "$work/x.mcap" --mcap-compression lz4 2> "$work/err.txt"
    code=$?
    set -e
    test $code = 2 && grep -q "mcap-compression" "$work/err.txt"
    echo "bad paths and a bad compression: exit code 2, named"
    ;;
  killed)
    "$hyperdog" run "$scenarios/walk_forward.yaml" --out "$work/k" --mcap "$work/k/run.mcap" --quiet &
    pid=$!
    # Killed once the first chunks are on disk.
    for _ in $(seq 1 600); do
      test -s "$work/k/run.mcap.partial" && test "$(stat -c %s "$work/k/run.mcap.partial")" -gt 200000 && break
      sleep 0.05
    done
    kill -KILL $pid; wait $pid || true
    test -f "$work/k/run.mcap.partial" && test ! -e "$work/k/run.mcap"
    "$node" "$reader" --stream "$work/k/run.mcap.partial" > "$work/k/messages.json"
    "$node" -e 'const l=require(process.argv[1]).messages;
      const js=l.filter(x=>x.topic==="/joint_states").length;
      if (js<10) { console.log("FAIL: "+js+" joint states recovered"); process.exit(1); }
      console.log("recovered "+l.length+" messages, "+js+" joint states, from the killed run");' "$work/k/messages.json"
    ;;
  interrupted)
    # SIGTERM mid-run (a background job ignores SIGINT): exit 143, and the file still closed
    # (renamed, with its summary and the final verdicts).
    "$hyperdog" run "$scenarios/walk_forward.yaml" --out "$work/i" --mcap "$work/i/run.mcap" --quiet &
    pid=$!
    for _ in $(seq 1 600); do
      test -s "$work/i/telemetry.csv.partial" && test "$(wc -l < "$work/i/telemetry.csv.partial")" -gt 300 && break
      sleep 0.05
    done
    kill -TERM $pid
    set +e
    wait $pid
    code=$?
    set -e
    test $code = 143 || { echo "FAIL: exit $code after SIGTERM"; exit 1; }
    test -f "$work/i/run.mcap" && test ! -e "$work/i/run.mcap.partial"
    read_mcap "$work/i/run.mcap" "$work/i/messages.json"
    "$node" "$compare" "$work/i/messages.json" "$work/i" "$model"
    ;;
  *) echo "unknown case $case_"; exit 2 ;;
esac
