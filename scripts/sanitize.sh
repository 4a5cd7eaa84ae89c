#!/usr/bin/env bash
# The whole test suite under AddressSanitizer and UndefinedBehaviorSanitizer (docs/reliability.md),
# built with Debian's GCC into build-sanitize/ (BUILD_DIR overrides it). Run before a closing note;
# CI keeps its speed and does not run it.
#
#   scripts/sanitize.sh [CTEST_ARGS...]      e.g. scripts/sanitize.sh -R scene_tests
#
# UBSan stops at the first report (-fno-sanitize-recover), so a report fails its test. LeakSanitizer
# reports every leak except those tests/sanitize/lsan.supp lists, each inside a Debian library (Mesa's
# drivers keep their state for the process's life) and each explained there. Timeouts are scaled:
# sanitized code runs 2-5x slower.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${BUILD_DIR:-$root/build-sanitize}"
"$root/scripts/install-deps.sh"
# -Wno-error=maybe-uninitialized: GCC 12's flow analysis under ASan's instrumentation reports
# std::function inside libstdc++'s <regex> (engine/gl/ShaderSource.cpp) as maybe uninitialized, a known
# false positive reported against GCC 12 and std::regex; it stays a warning, every other one an error.
flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -Wno-error=maybe-uninitialized"
python=()
if [ -x /usr/bin/python3 ]; then python=(-DPython3_EXECUTABLE=/usr/bin/python3); fi
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DNACRE_WERROR=ON \
    -DNACRE_BUILD_BENCH=OFF "${python[@]}" \
    -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_C_FLAGS="$flags" \
    -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
    -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined"
cmake --build "$build" --parallel "$(nproc)"
# detect_leaks: LeakSanitizer at exit. Mesa's llvmpipe is not instrumented: its allocations go through
# ASan's malloc, which is all it needs. new_delete_type_mismatch stays on.
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=0}"
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$root/tests/sanitize/lsan.supp:print_suppressions=0}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
ctest --test-dir "$build" --output-on-failure --parallel "$(nproc)" --timeout 900 "$@"
