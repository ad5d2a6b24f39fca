#!/usr/bin/env bash
# scripts/sanitize.sh against stand-ins for cmake, ctest and clang++ (label
# quick; nothing is built): in every mode (asan, tsan, tsan-omp and both of
# the default run) TARGETS="a b" builds those targets alone and TESTS=regex
# runs the tests it matches alone (ctest -R); with neither, everything is
# built and every test run.
#   tests/reliability/test_sanitize_options.sh SOURCE_DIR
set -euo pipefail
src=$(cd "$1" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "sanitize options test: $*" >&2; exit 1; }

# The stand-ins record their arguments, one call a line; clang++ names an
# Archer library (tsan-omp looks for it).
mkdir "$work/bin"
printf '#!/usr/bin/env bash\necho "cmake $*" >> "$STUB_LOG"\n' > "$work/bin/cmake"
printf '#!/usr/bin/env bash\necho "ctest $*" >> "$STUB_LOG"\n' > "$work/bin/ctest"
printf '#!/usr/bin/env bash\necho "$STUB_ARCHER"\n' > "$work/bin/clang++"
chmod +x "$work/bin/"*
: > "$work/libarcher.so"
export STUB_LOG="$work/calls" STUB_ARCHER="$work/libarcher.so"

# Runs sanitize.sh MODE with the environment given before it; prints its
# output on failure.
sanitize() { # MODE [VAR=VALUE...]
  local mode=$1
  shift
  : > "$STUB_LOG"
  env -u TARGETS -u TESTS -u LABEL -u EXCLUDE "$@" PATH="$work/bin:$PATH" BUILD_ROOT="$work" GUI=OFF JOBS=1 \
    bash "$src/scripts/sanitize.sh" "$mode" > "$work/out" 2>&1 || fail "sanitize.sh $mode failed: $(cat "$work/out")"
}
builds() { grep '^cmake --build ' "$STUB_LOG" || true; }
tests() { grep '^ctest ' "$STUB_LOG" || true; }

for mode in asan tsan tsan-omp all; do
  runs=1
  [ "$mode" = all ] && runs=2
  sanitize "$mode" TARGETS="test_analytic test_blocking" TESTS='^Analytic\.|Blocked'
  [ "$(builds | wc -l)" = $runs ] || fail "$mode: $(builds | wc -l) builds, not $runs: $(cat "$STUB_LOG")"
  [ "$(tests | wc -l)" = $runs ] || fail "$mode: $(tests | wc -l) test runs, not $runs: $(cat "$STUB_LOG")"
  while read -r line; do
    [[ "$line" == *" --target test_analytic test_blocking" ]] || fail "$mode builds more than TARGETS: $line"
  done < <(builds)
  while read -r line; do
    [[ "$line" == *" -R ^Analytic\.|Blocked"* ]] || fail "$mode runs more than TESTS: $line"
  done < <(tests)

  sanitize "$mode"
  [ "$(builds | wc -l)" = $runs ] || fail "$mode without TARGETS: $(builds | wc -l) builds, not $runs"
  ! builds | grep -q -- --target || fail "$mode without TARGETS builds some targets only: $(builds)"
  [ "$(tests | wc -l)" = $runs ] || fail "$mode without TESTS: $(tests | wc -l) test runs, not $runs"
  ! tests | grep -q -- ' -R ' || fail "$mode without TESTS runs some tests only: $(tests)"
done
echo "sanitize options test: ok"
