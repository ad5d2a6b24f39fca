#!/usr/bin/env bash
# Builds IndentLab with sanitizers and runs the test suite under each.
#   scripts/sanitize.sh            ASan+UBSan, then TSan
#   scripts/sanitize.sh asan       only ASan+UBSan (build-asan)
#   scripts/sanitize.sh tsan       only TSan (build-tsan)
#   scripts/sanitize.sh tsan-omp   TSan with OpenMP (build-tsan-omp; not in the
#                                  default run): clang, LLVM's libomp and its
#                                  Archer tool, which tells TSan how OpenMP's
#                                  regions and barriers order the threads
# Environment:
#   BUILD_ROOT=/tmp     where build-asan / build-tsan go (default: the checkout)
#   LABEL=quick         ctest -L LABEL (default: every test)
#   EXCLUDE=regex       ctest -LE regex (e.g. EXCLUDE=slow)
#   GUI=ON|OFF|auto     build the Qt GUI and its tests (default auto: ON when
#                       the GUI sources and tests/gui exist). The TSan run then
#                       covers the worker-thread frame hand-off (tests labelled
#                       gui, run under xvfb-run when there is no display).
#   JOBS=N              parallel build and test jobs (default nproc)
#   TARGETS="a b"       every mode: build only these ninja targets (default:
#                       all), e.g. "test_blocking test_blocking_probes
#                       test_blocking_budget"
#   TESTS=regex         every mode: ctest -R regex (default: every test), e.g.
#                       "Blocked|TimeBlocking" with the TARGETS above; set it
#                       with TARGETS: each test executable not built stands
#                       in ctest as one failing test, <target>_NOT_BUILT
# Options come from cmake/Warnings.cmake: INDENTLAB_SANITIZE_ADDRESS (ASan +
# UBSan, -fno-sanitize-recover) and INDENTLAB_SANITIZE_THREAD. The TSan build
# disables OpenMP: libgomp is not instrumented and TSan reports its internal
# synchronisation as races; the solver then runs serially and TSan checks the
# threads the project creates itself (the GUI's run controller). tsan-omp
# checks the solver's threads (scripts/install-deps.sh --tests installs clang
# and libomp-14-dev): a blocked pass's tiles waiting for their neighbours'
# waves (step/tile_progress.hpp) and the probes' team barriers. A tile under
# those barriers that waited for its neighbour's wave w - 2 where it needs
# w - 1 gave every value right in the equality tests on this machine; TSan
# with Archer reports the race on every run.
set -euo pipefail
cd "$(dirname "$0")/.."
src=$(pwd)
which=${1:-all}
root=${BUILD_ROOT:-$src}
jobs=${JOBS:-$(nproc)}
gui=${GUI:-auto}
if [ "$gui" = auto ]; then
  if [ -f "$src/tests/gui/CMakeLists.txt" ] && ls "$src"/ui/qt/src/*.cpp >/dev/null 2>&1; then gui=ON; else gui=OFF; fi
fi
ctest_args=(--output-on-failure -j "$jobs" --timeout 1800)
[ -n "${LABEL:-}" ] && ctest_args+=(-L "$LABEL")
[ -n "${EXCLUDE:-}" ] && ctest_args+=(-LE "$EXCLUDE")
[ -n "${TESTS:-}" ] && ctest_args+=(-R "$TESTS")
targets=()
[ -n "${TARGETS:-}" ] && read -r -a targets <<<"$TARGETS"

build() { # dir: TARGETS, else everything
  cmake --build "$1" -j "$jobs" ${targets[@]+--target "${targets[@]}"}
}

run_ctest() { # dir
  if [ "$gui" = ON ] && [ -z "${DISPLAY:-}" ] && command -v xvfb-run >/dev/null; then
    xvfb-run -a ctest --test-dir "$1" "${ctest_args[@]}"
  else
    ctest --test-dir "$1" "${ctest_args[@]}"
  fi
}

status=0
if [ "$which" = all ] || [ "$which" = asan ]; then
  dir="$root/build-asan"
  start=$(date +%s)
  # Set before the build: gtest discovery runs the test binaries at build time.
  # verify_asan_link_order=0: the fault tests LD_PRELOAD their faultfs shim
  # ahead of libasan.
  export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=1:check_initialization_order=1:verify_asan_link_order=0}
  export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
  # Leaks inside system libraries only (lsan.supp: libdbus, seen with the GUI).
  export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$src/scripts/lsan.supp}
  cmake -S "$src" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DINDENTLAB_SANITIZE_ADDRESS=ON \
    -DINDENTLAB_BUILD_GUI="$gui" -DINDENTLAB_BUILD_BENCHMARKS=OFF -DINDENTLAB_WERROR=OFF >/dev/null
  build "$dir"
  built=$(date +%s)
  run_ctest "$dir" || status=1
  echo "sanitize.sh: ASan+UBSan: build $((built - start)) s, tests $(($(date +%s) - built)) s, $([ $status = 0 ] && echo passed || echo FAILED)"
fi
if [ "$which" = all ] || [ "$which" = tsan ]; then
  dir="$root/build-tsan"
  start=$(date +%s)
  # Set before the build: gtest discovery runs the test binaries at build time.
  # verify_asan_link_order=0: the fault tests LD_PRELOAD their faultfs shim
  # ahead of libasan.
  # Qt and Mesa are not instrumented: ignore accesses made inside them (their
  # own locking is invisible to TSan); races touching IndentLab code remain.
  export TSAN_OPTIONS=${TSAN_OPTIONS:-halt_on_error=1:second_deadlock_stack=1:ignore_noninstrumented_modules=1:suppressions=$src/scripts/tsan.supp}
  cmake -S "$src" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DINDENTLAB_SANITIZE_THREAD=ON \
    -DCMAKE_DISABLE_FIND_PACKAGE_OpenMP=ON -DINDENTLAB_BUILD_GUI="$gui" -DINDENTLAB_BUILD_BENCHMARKS=OFF \
    -DINDENTLAB_WERROR=OFF >/dev/null
  build "$dir"
  built=$(date +%s)
  tstatus=0
  run_ctest "$dir" || tstatus=1
  [ "$gui" = ON ] && echo "sanitize.sh: TSan: Qt and Mesa are not instrumented; reports whose racing accesses are inside libQt6*/swrast_dri (Qt's futex-based QMutex is invisible to TSan) are not IndentLab races"
  [ "$gui" = ON ] || echo "sanitize.sh: TSan: no GUI built (GUI=$gui); the GUI worker-thread hand-off was not covered"
  echo "sanitize.sh: TSan: build $((built - start)) s, tests $(($(date +%s) - built)) s, $([ $tstatus = 0 ] && echo passed || echo FAILED)"
  [ $tstatus = 0 ] || status=1
fi
if [ "$which" = tsan-omp ]; then
  dir="$root/build-tsan-omp"
  start=$(date +%s)
  archer=$(clang++ -print-file-name=libarcher.so)
  [ -f "$archer" ] || archer=$(ls /usr/lib/llvm-*/lib/libarcher.so 2>/dev/null | tail -n 1)
  [ -f "$archer" ] || { echo "sanitize.sh: tsan-omp needs libarcher.so (Debian: libomp-14-dev)" >&2; exit 2; }
  # libomp loads Archer as an OpenMP tool (libomp itself is not instrumented).
  export OMP_TOOL_LIBRARIES=$archer OMP_NUM_THREADS=${OMP_NUM_THREADS:-2}
  export TSAN_OPTIONS=${TSAN_OPTIONS:-halt_on_error=1:second_deadlock_stack=1:ignore_noninstrumented_modules=1:suppressions=$src/scripts/tsan.supp}
  cmake -S "$src" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang \
    -DCMAKE_CXX_COMPILER=clang++ -DINDENTLAB_SANITIZE_THREAD=ON -DINDENTLAB_BUILD_GUI=OFF \
    -DINDENTLAB_BUILD_BENCHMARKS=OFF -DINDENTLAB_WERROR=OFF >/dev/null
  build "$dir"
  built=$(date +%s)
  # Counts libgomp's regions (its gompcount shim wraps GOMP_parallel), which
  # libomp's do not pass through.
  ctest_args+=(-E 'Faults\.OneThreadStartsNoOpenMPRegion')
  ostatus=0
  ctest --test-dir "$dir" "${ctest_args[@]}" || ostatus=1
  echo "sanitize.sh: TSan with OpenMP ($archer): build $((built - start)) s, tests $(($(date +%s) - built)) s, $([ $ostatus = 0 ] && echo passed || echo FAILED)"
  [ $ostatus = 0 ] || status=1
fi
exit $status
