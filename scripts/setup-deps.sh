#!/usr/bin/env bash
# Installs every Debian package the TRaX toolchain needs, skipping those already present.
# Safe to run repeatedly; needs root (or sudo) only when something is missing.
set -euo pipefail

packages=(
  build-essential cmake ninja-build git python3 python3-pip
  llvm-19-dev llvm-19-tools clang-19 libclang-19-dev libclang-cpp19-dev lld-19
  libglm-dev libopenimageio-dev openimageio-tools
  libcli11-dev libgtest-dev libgmock-dev libbenchmark-dev libtbb-dev nlohmann-json3-dev
  libtinyobjloader-dev zlib1g-dev libzstd-dev libedit-dev libcurl4-openssl-dev libxml2-dev
  libffi-dev libncurses-dev
  libclang-rt-19-dev
  # The standard library of TRaX code (docs/runtime.md "Standard library").
  libc++-19-dev picolibc-riscv64-unknown-elf
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}" >&2
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO=sudo
  $SUDO apt-get update -q
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

# lit drives the compiler tests; Debian ships it inside llvm-19-tools' build tree, PyPI as `lit`.
if ! python3 -c 'import lit' 2>/dev/null && [ ! -f /usr/lib/llvm-19/build/utils/lit/lit.py ]; then
  python3 -m pip install --quiet lit
fi
# The accuracy sweep (bench/accuracy): NVIDIA's FLIP image metric (brings numpy) and matplotlib.
if ! python3 -c 'import flip_evaluator, matplotlib' 2>/dev/null; then
  python3 -m pip install --quiet flip-evaluator matplotlib
fi
