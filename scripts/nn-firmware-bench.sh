#!/usr/bin/env bash
# Instructions per sample of the reference network model (models/golden/reference_model.json:
# Eq. 2.13/2.14 on both sensors + LSTM 6->16 + dense 16->3) on the Cortex-M4F firmware under QEMU:
# SysTick under -icount (exact), and the qemu-insn-count TCG plugin when it is beside the project.
#   scripts/nn-firmware-bench.sh [BUILD_DIR]      (default build/arm)
# Needs gcc-arm-none-eabi, libnewlib-arm-none-eabi, qemu-system-arm (and gcc for the plugin).
# "runtime_fast" is Runtime::correct of the default build (fast activations on the M4F).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build/arm}
cmake -S "$root" -B "$build" -DCMAKE_TOOLCHAIN_FILE="$root/toolchains/arm-none-eabi-cortex-m4f.cmake" \
  -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build "$build" --target nn_bench -j"$(nproc)" > /dev/null
arm-none-eabi-size "$build/nn_bench.elf"
timeout 300 qemu-system-arm -M mps2-an386 -cpu cortex-m4 -nographic -monitor none -serial none \
  -chardev stdio,id=semi0 -semihosting-config enable=on,target=native,chardev=semi0 \
  -icount shift=10,align=off,sleep=off -kernel "$build/nn_bench.elf" < /dev/null \
  | tee "$build/nn_bench_output.txt" | grep -v '^nn_sample'
echo "nn_sample lines (Runtime::correct outputs, float bits): $build/nn_bench_output.txt"
count_sh=$root/../shared/tools/qemu-insn-count/count.sh
if [[ -f $count_sh ]]; then
  # 4 calibration regions, then 1000 regions per measured path (runtime, libm, fast).
  bash "$count_sh" "$build/nn_bench.elf" imucal_bench_begin imucal_bench_end 4 > "$build/nn_bench_insn_count.txt" 2>&1 || true
  echo "plugin count: $build/nn_bench_insn_count.txt"
  sed -n '1,15p' "$build/nn_bench_insn_count.txt"
fi
