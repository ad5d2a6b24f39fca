#!/usr/bin/env bash
# Builds the libFuzzer target over the scene reader and validator with clang
# (-fsanitize=fuzzer,address,undefined) and runs it for a bounded time.
#   scripts/fuzz.sh                 60 s on one core
#   FUZZ_SECONDS=600 scripts/fuzz.sh
#   FUZZ_JOBS=2 scripts/fuzz.sh     two fuzzing processes
#   BUILD_DIR=/tmp/build-fuzz scripts/fuzz.sh
# The seed corpus is resources/scenes/*.json plus tests/fuzz/corpus/; new
# inputs go to $BUILD_DIR/corpus (kept between runs). A crash, a sanitizer
# report, a timeout or an out-of-memory leaves crash-*/timeout-*/oom-* in
# $BUILD_DIR/artifacts and the script fails. Exit 0: no finding.
set -euo pipefail
cd "$(dirname "$0")/.."
src=$(pwd)
build=${BUILD_DIR:-build-fuzz}
seconds=${FUZZ_SECONDS:-60}
jobs=${FUZZ_JOBS:-1}
command -v clang++ >/dev/null || { echo "fuzz.sh: clang++ not found (apt-get install clang)" >&2; exit 2; }

cmake -S "$src" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link" -DCMAKE_C_FLAGS="-fsanitize=fuzzer-no-link" \
  -DINDENTLAB_SANITIZE_ADDRESS=ON -DINDENTLAB_BUILD_GUI=OFF -DINDENTLAB_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$build" -j "$(nproc)" --target fuzz_scene

rm -rf "$build/artifacts"
mkdir -p "$build/corpus" "$build/artifacts"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
fuzzer="$build/tests/fuzz/fuzz_scene"
args=(-max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=4096
      -dict="$src/tests/fuzz/scene.dict" -artifact_prefix="$build/artifacts/" -print_final_stats=1)
log="$build/fuzz.log"
start=$(date +%s)
status=0
if [ "$jobs" -gt 1 ]; then
  "$fuzzer" "${args[@]}" -jobs="$jobs" -workers="$jobs" "$build/corpus" "$src/resources/scenes" \
    "$src/tests/fuzz/corpus" >"$log" 2>&1 || status=$?
  cat fuzz-*.log >>"$log" 2>/dev/null && rm -f fuzz-*.log
else
  "$fuzzer" "${args[@]}" "$build/corpus" "$src/resources/scenes" "$src/tests/fuzz/corpus" >"$log" 2>&1 || status=$?
fi
end=$(date +%s)
execs=$(grep -h 'stat::number_of_executed_units' "$log" | awk '{s += $2} END {print s + 0}')
echo "fuzz.sh: $execs executions in $((end - start)) s, corpus $(ls "$build/corpus" | wc -l) files, exit $status"
if [ "$status" -ne 0 ] || ls "$build/artifacts" | grep -q .; then
  echo "fuzz.sh: FINDING; see $log and $build/artifacts/" >&2
  grep -h -A30 -E 'ERROR|fuzz_scene:|runtime error' "$log" | head -60 >&2 || true
  exit 1
fi
