#!/usr/bin/env bash
# Installs every Debian 12 package HyperDog Twin needs to build, test and run.
# Idempotent and quiet: packages already present are skipped, apt runs only when needed.
# Used by both README quick-start commands (through tools/quickstart.sh and tools/test.sh).
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake ninja-build pkg-config git
  # physics and model loading
  libbullet-dev liburdfdom-dev liburdfdom-headers-dev libtinyxml2-dev libassimp-dev libeigen3-dev
  # CLI and scenarios
  libcli11-dev libyaml-cpp-dev nlohmann-json3-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev
  # the side-by-side benchmark against MuJoCo 2.2 (hyperdog_bench_vs_mujoco, sim/mujoco/; benchmark-only)
  libmujoco-dev
  # the compare report's browser test (headless)
  chromium
  # formatting (the style.clang_format test)
  clang-format
  # fuzzing (fuzz/: clang with libFuzzer and the sanitizer runtimes)
  clang libclang-rt-14-dev
  # an independent JSON reader for the summary tests
  python3
  # MCAP recording: zstd chunks (sim/mcap); the independent MCAP reader of the tests runs on
  # nodejs (tools/mcap-reader; npm comes with some nodejs builds, else Debian's `npm` below)
  libzstd-dev nodejs
  # the README's sharded-sweep recipes, run by tests/cluster/: GNU parallel, a single-node Slurm
  parallel slurm-wlm munge
  # controller / firmware cross-build and emulation
  gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib qemu-system-arm
  # off-screen rendering and video
  libosmesa6-dev libavcodec-dev libavformat-dev libavutil-dev libswscale-dev libx264-dev libpng-dev
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
command -v npm >/dev/null || dpkg-query -W -f='${Status}' npm 2>/dev/null | grep -q "install ok installed" ||
  missing+=(npm)

if [ ${#missing[@]} -gt 0 ]; then
  echo "install-deps: installing ${#missing[@]} package(s): ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq >/dev/null
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# The MCAP reader's npm modules at its lock file's exact versions, into
# tools/mcap-reader/node_modules (git-ignored; tools/mcap-reader/README.md). The only use of the
# npm registry: the build and the tests never download. Again only when the lock file changed.
reader="$(cd "$(dirname "$0")" && pwd)/mcap-reader"
lock_sha=$(sha256sum "$reader/package-lock.json" | cut -d' ' -f1)
if [ "$(cat "$reader/node_modules/.hyperdog-lock.sha256" 2>/dev/null)" != "$lock_sha" ]; then
  echo "install-deps: npm ci in tools/mcap-reader (its package-lock.json)"
  (cd "$reader" && npm ci --ignore-scripts --no-audit --no-fund --loglevel=error >/dev/null)
  echo "$lock_sha" >"$reader/node_modules/.hyperdog-lock.sha256"
fi
