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

# ThreadSanitizer sees only the synchronisation of code it instruments. Debian's TBB, which hands
# our parallel loops to its threads, is not instrumented, so each loop would be reported as a race:
# for thread the script first builds oneTBB of Debian's version with -fsanitize=thread (from its
# GitHub repository, once, into build-tbb-thread/) and builds and runs the project against it.
tbb_options=()
if [ "$sanitizers" = "thread" ]; then
  tbb="$PWD/build-tbb-thread"
  if [ ! -f "$tbb/install/lib/cmake/TBB/TBBConfig.cmake" ]; then
    tbb_version="$(dpkg-query -W -f='${Version}' libtbb-dev | cut -d- -f1)"
    [ -d "$tbb/src" ] || git clone -q --depth 1 --branch "v$tbb_version" https://github.com/oneapi-src/oneTBB.git "$tbb/src"
    cmake -S "$tbb/src" -B "$tbb/build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTBB_SANITIZE=thread -DTBB_TEST=OFF \
      -DTBB_EXAMPLES=OFF -DTBB_STRICT=OFF -DCMAKE_INSTALL_PREFIX="$tbb/install" >/dev/null
    cmake --build "$tbb/build" -j"$(nproc)"
    cmake --install "$tbb/build" >/dev/null
  fi
  tbb_options=(-DTBB_DIR="$tbb/install/lib/cmake/TBB")
  # OpenCV and PCL load libtbb.so.12 too: the instrumented one first, for every library.
  export LD_LIBRARY_PATH="$tbb/install/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
fi

# The options hold for the build too: it runs each test program to list its tests.
# Leaks inside the libraries we call (Open MPI, VTK) are theirs: suppressed by name in
# scripts/lsan.supp; every report from our code stays.
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=1"
export LSAN_OPTIONS="suppressions=$PWD/scripts/lsan.supp:print_suppressions=0"
# CGAL's own downcasts are silenced by name in scripts/ubsan.supp (the vptr check recovers so that
# a suppression can apply); every other report stops the program.
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$PWD/scripts/ubsan.supp"
# A race stops the program. PCL's and GDAL's OpenMP (libgomp, not instrumented) runs on one thread.
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$PWD/scripts/tsan.supp"
[ "$sanitizers" != "thread" ] || export OMP_NUM_THREADS=1
# -O1 (what the sanitizers' authors advise) with line tables only (-g1): the reports name file and
# line, and the build takes far less time than at -O2 -g.
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -DNDEBUG" \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -DNDEBUG" -DAERIAL_LIFT_SANITIZE="$sanitizers" "${tbb_options[@]}" >/dev/null
cmake --build "$build" -j"$(nproc)"
run_tests() { ctest --test-dir "$build" --output-on-failure -j"$(nproc)" "$@"; }
# Open MPI is built without frame pointers: only the slow unwinder (fast_unwind_on_malloc=0) finds
# its library names in the stacks of its leaks, and it doubles a test's time. The tests that start
# MPI ranks (named *Mpi*) get it, the others the fast one; chosen tests (arguments) get it too.
slow_unwinding="$ASAN_OPTIONS:fast_unwind_on_malloc=0"
if [ $# -gt 0 ]; then
  ASAN_OPTIONS="$slow_unwinding" run_tests "$@"
else
  status=0
  run_tests -E Mpi || status=$?
  ASAN_OPTIONS="$slow_unwinding" run_tests -R Mpi || status=$?
  exit "$status"
fi
