#!/usr/bin/env bash
# The kill -9 campaign of tests/cli/crash_safety_test.cc at length: `demo --preset tiny` on one
# thread killed at random moments KILLS times (default 50; the test suite does 3), each killed demo
# run again until it finishes, every file checked whole after each kill and the finished runs'
# figures compared with an unkilled run's. Prints each kill's stage and the count per stage.
# Usage: scripts/kill_campaign.sh [KILLS [SEED]]   (build/ must be built: scripts/build.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
export AERIAL_LIFT_KILLS="${1:-50}" AERIAL_LIFT_KILL_SEED="${2:-1}"
ctest --test-dir build -R '^CrashSafety\.' -V --timeout 0 |
  grep --line-buffered -E '^[0-9]+: (kill |[0-9]+ kills|.*Failure|Expected|  Which|\[  FAILED)|tests passed'
