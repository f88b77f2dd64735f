#!/usr/bin/env bash
# Builds everything, the test suite too, with AddressSanitizer (leaks included) and
# UndefinedBehaviorSanitizer (GCC) into build-sanitize/ and runs the whole suite there: a sanitizer
# report stops the program, so its test fails. Extra arguments go to ctest (e.g. -R Ply).
# AERIAL_LIFT_SANITIZE=thread scripts/sanitize.sh builds with ThreadSanitizer instead.
set -euo pipefail
cd "$(dirname "$0")/.."
sanitizers="${AERIAL_LIFT_SANITIZE:-address,undefined}"
build="build-sanitize"
[ "$sanitizers" = "address,undefined" ] || build="build-sanitize-${sanitizers//,/-}"

cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DAERIAL_LIFT_SANITIZE="$sanitizers" >/dev/null
cmake --build "$build" -j"$(nproc)"
# Leaks inside the libraries we call (Open MPI, Python's allocator, ...) are theirs: suppressed by
# name in scripts/lsan.supp; every report from our code stays.
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=1"
export LSAN_OPTIONS="suppressions=$PWD/scripts/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
ctest --test-dir "$build" --output-on-failure -j"$(nproc)" "$@"
