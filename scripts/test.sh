#!/usr/bin/env bash
# The test command (README, CI): the whole GoogleTest suite of build/, then a short reproducible
# run of every fuzz target (5 000 inputs each from a fixed seed: scripts/fuzz.sh --runs).
set -euo pipefail
cd "$(dirname "$0")/.."
ctest --test-dir build --output-on-failure -j"$(nproc)"
scripts/fuzz.sh --runs 5000
