#!/bin/sh
# Instruction counts of the geometry step by phase (valgrind's callgrind: repeatable, whatever else
# the machine does), one thread, over the iterations `bench train` fits in SECONDS of valgrind time.
# Usage: bench/callgrind_phases.sh BINARY SCENE [SECONDS]   (e.g. build/src/cli/aerial_lift small1 40)
set -eu
binary=$1
scene=$2
seconds=${3:-40}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
valgrind --tool=callgrind --callgrind-out-file="$out/callgrind.out" \
  --toggle-collect='aerial_lift::GeometryTrainer::step()' \
  "$binary" --quiet --threads 1 bench train --scene "$scene" --iters 100000 --seconds "$seconds" \
  --eval-every 1000000 --json >"$out/bench.json" 2>"$out/valgrind.log"
iterations=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['iterations'])" "$out/bench.json")
callgrind_annotate --inclusive=yes --threshold=100 "$out/callgrind.out" >"$out/annotate.txt"
python3 - "$out/annotate.txt" "$iterations" <<'PY'
import re, sys
text, iterations = open(sys.argv[1]).read(), int(sys.argv[2])
def inclusive(pattern):
    total = 0
    for line in text.splitlines():
        m = re.match(r"\s*([\d,]+)\s+\([^)]*\)\s+[^:]*:(.*)$", line)
        if m and re.search(pattern, m.group(2)):
            total = max(total, int(m.group(1).replace(",", "")))
    return total
phases = [("whole step", r"GeometryTrainer::step\(\)"),
          ("ray marching", r"aerial_lift::marchRays\("),
          ("encoding forward", r"HashGridEncoding::forward\("),
          ("MLP forward", r"^aerial_lift::Mlp::forward\("),
          ("volume rendering backward", r"aerial_lift::renderRayBackward\("),
          ("MLP backward", r"^aerial_lift::Mlp::backward\("),
          ("encoding backward", r"HashGridEncoding::backward\("),
          ("Adam (grid)", r"^aerial_lift::Adam::step\(std::vector<float, std::allocator<float> >&, aerial_lift::SparseGridGradient")]
print(f"iterations {iterations}; instructions per iteration (inclusive; an occupancy update, every 16th iteration, adds forward passes)")
for name, pattern in phases:
    print(f"{name:55s} {inclusive(pattern) / max(1, iterations) / 1e6:10.1f} M")
PY
