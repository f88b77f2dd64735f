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

# -O1 (what the sanitizers' authors advise) with line tables only (-g1): the reports name file and
# line, and the build takes far less time than at -O2 -g.
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -DNDEBUG" \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -DNDEBUG" -DAERIAL_LIFT_SANITIZE="$sanitizers" >/dev/null
cmake --build "$build" -j"$(nproc)"
# Leaks inside the libraries we call (Open MPI, Python's allocator, ...) are theirs: suppressed by
# name in scripts/lsan.supp; every report from our code stays.
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=1"
export LSAN_OPTIONS="suppressions=$PWD/scripts/lsan.supp:print_suppressions=0"
# CGAL's own downcasts are silenced by name in scripts/ubsan.supp (the vptr check recovers so that
# a suppression can apply); every other report stops the program.
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$PWD/scripts/ubsan.supp"
ctest --test-dir "$build" --output-on-failure -j"$(nproc)" "$@"
