#!/usr/bin/env bash
# Long fuzz run of one target, outside ctest (docs/fuzzing.md), one core, niced (NICE=15 by default):
#   scripts/fuzz.sh TARGET [-runs=N | -max_total_time=S] [more libFuzzer flags]
# TARGET: blob, recording, calibration_json, model_json, train_config (fuzz/CMakeLists.txt).
# Needs the sanitize build (cmake --preset sanitize && cmake --build build/sanitize --target fuzz_TARGET;
# BUILD=dir picks another). The corpus grows in BUILD/fuzz/corpus/TARGET (kept between runs), the
# seeds are read from BUILD/fuzz/seeds/TARGET, a crashing input lands in BUILD/fuzz/artifacts/ and
# the log in BUILD/fuzz/logs/TARGET.log; the last line printed is the executions libFuzzer counted.
set -euo pipefail
cd "$(dirname "$0")/.."
target=${1:?usage: scripts/fuzz.sh TARGET [-runs=N | -max_total_time=S] [libFuzzer flags]}
shift
build=${BUILD:-build/sanitize}
exe=$build/bin/fuzz_$target
[[ -x $exe ]] || { echo "fuzz.sh: no $exe: cmake --preset sanitize && cmake --build $build --target fuzz_$target" >&2; exit 2; }
mkdir -p "$build/fuzz/corpus/$target" "$build/fuzz/artifacts" "$build/fuzz/logs"
log=$build/fuzz/logs/$target.log
(($#)) || set -- -max_total_time=600
status=0
nice -n "${NICE:-15}" "$exe" -seed=1 -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
  -artifact_prefix="$build/fuzz/artifacts/${target}-" "$@" \
  "$build/fuzz/corpus/$target" "$build/fuzz/seeds/$target" >"$log" 2>&1 || status=$?
grep -E '^#[0-9]+ +DONE|^Done|stat::number_of_executed_units|stat::average_exec_per_sec|ERROR|SUMMARY' "$log" | tail -6
((status == 0)) || { echo "fuzz.sh: $target FAILED (exit $status), see $log and $build/fuzz/artifacts/" >&2; exit "$status"; }
