#!/usr/bin/env bash
# Set-up in one step on Debian 12: installs the Debian packages imucal needs (as root, only the
# missing ones), then configures and builds into build/ (the command lands in build/bin/imucal).
# Safe to run again: it only rebuilds what changed.
#   --peers  also installs the measuring peers of the speed benchmarks (python3-torch, python3-numpy:
#            bench/train_peer.py, docs/training.md "Training speed"); nothing builds or tests with them.
set -euo pipefail
cd "$(dirname "$0")/.."

peers=0
for arg in "$@"; do
  case "$arg" in
    --peers) peers=1 ;;
    *) echo "bootstrap: unknown option '$arg' (the only option is --peers)" >&2; exit 2 ;;
  esac
done

packages=(
  build-essential cmake pkg-config          # compiler, make, CMake 3.25
  libeigen3-dev libceres-dev                # Eigen 3.4, Ceres 2.1 (least squares, autodiff)
  nlohmann-json3-dev libcli11-dev catch2    # JSON, command line, tests
  libfast-float-dev                         # the csv reader's number parser (fast_float)
  gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib      # firmware: C, C++ headers
  binutils-arm-none-eabi qemu-system-arm                                     # firmware: tools, QEMU
  gnuplot-nox                               # Allan deviation plots, imucal report's figures
  chromium                                  # report_browser_test: the report opened headless (docs/reports.md)
  clang-format                              # the source_format test (clang-format 14)
  clang libclang-rt-14-dev llvm             # sanitize preset + fuzz/ (docs/fuzzing.md): libFuzzer, ASan/UBSan runtimes, llvm-symbolizer
  git                                       # the source_format test lists the tracked sources
)
if ((peers)); then
  packages+=(python3-torch python3-numpy)   # measuring peers only: PyTorch 1.13 for bench/train_peer.py
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  if [[ $(id -u) -ne 0 ]]; then
    echo "bootstrap: missing Debian packages: ${missing[*]}" >&2
    echo "bootstrap: run as root, or: sudo apt-get install ${missing[*]}" >&2
    exit 1
  fi
  echo "bootstrap: installing ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)"
