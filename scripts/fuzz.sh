#!/usr/bin/env bash
# Fuzzes every reader of outside data (fuzz/): builds the libFuzzer targets with clang,
# AddressSanitizer and UndefinedBehaviorSanitizer into build-fuzz/, seeds each target's corpus
# (build-fuzz/corpus/TARGET, kept between runs) from ../shared/data/las, the mini scene, fuzz/seeds
# and the inputs of past findings (fuzz/regressions), and runs each for SECONDS (default 60). A
# crash, a sanitizer report, an input that takes over 10 s or an allocation over 512 MB fails the
# run; the input is kept under build-fuzz/findings/TARGET/ and its name printed, and each target's
# executions and coverage are printed.
# Usage: scripts/fuzz.sh [SECONDS] [--runs N] [TARGET...]   (targets: the reader names of
# fuzz/fuzzed_readers.cc). --runs N: N inputs per target from a fixed random seed, the same inputs
# on every machine with the same corpus (the test command's short run). Both: whichever comes
# first (`scripts/fuzz.sh 600 --runs 1000000`: 10 minutes or a million inputs per target).
set -euo pipefail
cd "$(dirname "$0")/.."
limit=()
what=""
if [[ "${1:-}" =~ ^[0-9]+$ ]]; then
  limit+=(-max_total_time="$1")
  what="$1 s"
  shift
fi
if [ "${1:-}" = "--runs" ]; then
  limit+=(-runs="$2" -seed=1)
  what="${what:+$what or }$2 inputs"
  shift 2
fi
if [ ${#limit[@]} -eq 0 ]; then
  limit=(-max_total_time=60)
  what="60 s"
fi
build=build-fuzz
ubsan_suppressions="$PWD/scripts/ubsan.supp"

cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang \
  -DCMAKE_CXX_COMPILER=clang++ -DAERIAL_LIFT_FUZZ=ON -DAERIAL_LIFT_BUILD_TESTS=OFF >/dev/null
cmake --build "$build" --target fuzz_targets -j"$(nproc)"

targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  targets=($(sed -n 's/^ *{"\([a-z_0-9]*\)", {.*/\1/p' fuzz/fuzzed_readers.cc))
fi

separator=$'\n#aerial_lift-fuzz-next-file#\n'  # fuzzed_readers.h: kFileSeparator
mini=samples/mini_scene
# seed TARGET FILE...: copies the files into the target's corpus.
seed() {
  local target="$1"; shift
  mkdir -p "$build/corpus/$target"
  cp -n "$@" "$build/corpus/$target/" 2>/dev/null || true
}
# Inputs of readers that take a folder: its files joined by the separator.
joined() { local first=1; for f in "$@"; do [ $first -eq 1 ] || printf '%s' "$separator"; cat "$f"; first=0; done; }

for target in "${targets[@]}"; do
  for kind in seeds regressions; do
    if [ -d "fuzz/$kind/$target" ]; then seed "$target" fuzz/"$kind"/"$target"/*; fi
  done
done
# LAS files up to 128 kB (larger ones only slow the mutations down), valid and malformed.
seed las_reader $(find ../shared/data/las -name '*.las' -size -129k 2>/dev/null)
seed ply_reader "$mini/dense.ply"
seed colmap_depth "$mini"/depth/*.bin
seed sam_png "$mini"/labels/sam/*.png "$mini"/labels/semantic/img_1.png
seed sam_json "$mini"/labels/sam/*.json
seed geo_json "$mini/geo.json"
mkdir -p "$build/corpus/colmap_text" "$build/corpus/colmap_binary"
joined "$mini"/sparse/{cameras,images,points3D}.txt >"$build/corpus/colmap_text/mini_scene"
if command -v colmap >/dev/null 2>&1 && [ ! -s "$build/corpus/colmap_binary/mini_scene" ]; then
  binary=$(mktemp -d)
  QT_QPA_PLATFORM=offscreen colmap model_converter --input_path "$mini/sparse" --output_path "$binary" \
    --output_type BIN >/dev/null 2>&1
  joined "$binary"/{cameras,images,points3D}.bin >"$build/corpus/colmap_binary/mini_scene"
  rm -rf "$binary"
fi

# Inputs as long as the seeds of a LAS or LAZ file (its points and EVLRs lie past the first 4 kB, where
# libFuzzer stops by default); the other readers keep the default.
max_len() { if [ "$1" = las_reader ] || [ "$1" = laz_reader ]; then echo -max_len=131072; fi; }
# "executions N, coverage E edges (F features), corpus C inputs" of a finished target.
summary() {
  local log="$build/findings/$1/log.txt"
  local runs done
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
  done=$(grep -E '^#[0-9]+[[:space:]]+DONE' "$log" | tail -1 || true)
  echo "fuzz: $1: $runs executions, coverage $(sed -n 's/.*cov: \([0-9]*\) ft: \([0-9]*\) corp: \([0-9]*\).*/\1 edges (\2 features), corpus \3 inputs/p' <<<"$done")"
}

failed=()
for target in "${targets[@]}"; do
  mkdir -p "$build/corpus/$target" "$build/findings/$target"
  echo "fuzz: $target, $what" >&2
  if ! (cd "$build/findings/$target" && \
        ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=0 UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$ubsan_suppressions" \
        "../../fuzz/fuzz_$target" "${limit[@]}" $(max_len "$target") -timeout=10 -rss_limit_mb=2048 \
        -malloc_limit_mb=512 -print_final_stats=1 "../../corpus/$target" >log.txt 2>&1); then
    failed+=("$target")
    echo "fuzz: $target FAILED: $(ls "$build/findings/$target" | grep -v '^log.txt$' | head -1) (log: $build/findings/$target/log.txt)" >&2
    grep -m1 -E "ERROR: |runtime error|terminate called|SUMMARY" "$build/findings/$target/log.txt" >&2 || true
  else
    summary "$target" >&2
  fi
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz: ${#failed[@]} of ${#targets[@]} targets failed: ${failed[*]}" >&2
  exit 1
fi
echo "fuzz: all ${#targets[@]} targets ran ($what each) without a finding" >&2
