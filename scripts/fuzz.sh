#!/usr/bin/env bash
# Long fuzz run of one target, outside ctest (docs/fuzzing.md), one core, niced (NICE=15 by default):
#   scripts/fuzz.sh TARGET [-runs=N | -max_total_time=S] [more libFuzzer flags]
# TARGET: blob, recording, calibration_json, model_json, train_config (fuzz/CMakeLists.txt).
# Needs the sanitize build (cmake --preset sanitize && cmake --build build/sanitize --target fuzz_TARGET;
# BUILD=dir picks another). The seeds are read from BUILD/fuzz/seeds/TARGET; the last line printed is
# the executions libFuzzer counted. Where things go (environment, defaults in brackets):
#   CORPUS=dir     the corpus that grows, kept between runs [BUILD/fuzz/corpus/TARGET]; put it
#                  outside the build tree (e.g. /work/fuzz-corpus/TARGET) to keep it across builds
#   LOG=file       libFuzzer's output [BUILD/fuzz/logs/TARGET.log]
#   ARTIFACTS=dir  where a crashing, leaking or timing-out input lands [BUILD/fuzz/artifacts]
#   MAX_LEN=bytes  libFuzzer -max_len [8192 for blob and model_json, 4096 for the others: every seed
#                  of fuzz/make_seeds.cpp fits whole but the 37.7 kB reference model, whose structure
#                  the fixture networks repeat]; 0: libFuzzer's default, the largest corpus input.
#                  Size limits of the parsers are tested by the unit tests, not here.
set -euo pipefail
cd "$(dirname "$0")/.."
target=${1:?usage: scripts/fuzz.sh TARGET [-runs=N | -max_total_time=S] [libFuzzer flags]}
shift
build=${BUILD:-build/sanitize}
exe=$build/bin/fuzz_$target
[[ -x $exe ]] || { echo "fuzz.sh: no $exe: cmake --preset sanitize && cmake --build $build --target fuzz_$target" >&2; exit 2; }
corpus=${CORPUS:-$build/fuzz/corpus/$target}
log=${LOG:-$build/fuzz/logs/$target.log}
artifacts=${ARTIFACTS:-$build/fuzz/artifacts}
case $target in
  blob | model_json) max_len=${MAX_LEN:-8192} ;;
  *) max_len=${MAX_LEN:-4096} ;;
esac
[[ $max_len =~ ^[0-9]+$ ]] || { echo "fuzz.sh: MAX_LEN=$max_len: expected a byte count (0: libFuzzer's default)" >&2; exit 2; }
len_flag=()
((max_len == 0)) || len_flag=(-max_len="$max_len")
mkdir -p "$corpus" "$artifacts" "$(dirname "$log")"
(($#)) || set -- -max_total_time=600
status=0
nice -n "${NICE:-15}" "$exe" -seed=1 -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 "${len_flag[@]}" \
  -artifact_prefix="$artifacts/${target}-" "$@" \
  "$corpus" "$build/fuzz/seeds/$target" >"$log" 2>&1 || status=$?
grep -E '^#[0-9]+ +DONE|^Done|stat::number_of_executed_units|stat::average_exec_per_sec|ERROR|SUMMARY' "$log" | tail -6
((status == 0)) || { echo "fuzz.sh: $target FAILED (exit $status), see $log and $artifacts/" >&2; exit "$status"; }
