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
  # the compare report's browser test (headless)
  chromium
  # formatting (the style.clang_format test)
  clang-format
  # fuzzing (fuzz/: clang with libFuzzer and the sanitizer runtimes)
  clang libclang-rt-14-dev
  # an independent JSON reader for the summary tests
  python3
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
[ ${#missing[@]} -eq 0 ] && exit 0

echo "install-deps: installing ${#missing[@]} package(s): ${missing[*]}"
sudo_cmd=()
[ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq >/dev/null
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
