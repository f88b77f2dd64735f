#!/usr/bin/env bash
# Building instances under SAM styles (synth --sam-style): for each seed of the `small` preset, one
# base run (geometry with the depth prior, fused semantic labels, semantic field), then for each
# style and grouping method the instance chain from that base: group --method, the contrastive
# instance field on the groups, query, analyse, eval. A style changes only the SAM masks (the photos,
# depth and semantic labels of a seed are the same; checked), so the styles share the base run.
# Every figure comes from `aerial_lift eval`; the script gathers them into OUT/sam_styles.md and
# OUT/sam_styles.json (mean ± sd over seeds).
#
#   bench/sam_styles.sh [--out DIR] [--seeds "1 2 3"] [--styles "default heavy"] [--methods "plan views"]
#                       [--table-only]
# OUT/seed<N>/scene and OUT/seed<N>/run may be a finished demo's (they are only read).
set -euo pipefail
source "$(dirname "$0")/lib.sh"
OUT=sam_styles
SEEDS="1 2 3"
STYLES="default heavy"
METHODS="plan views"
parse_options "$0 [--out DIR] [--seeds \"1 2 3\"] [--styles \"default heavy\"] [--methods \"plan views\"] [--table-only]" \
  "OUT SEEDS STYLES METHODS" "$@"

# The instance chain of style scene $2 from base run $1 into run folder $3 with grouping method $4.
instance_chain() {
  local base=$1 scene=$2 run=$3 method=$4
  rm -rf "$run"; mkdir -p "$run/checkpoints" "$run/labels"
  cp "$base/checkpoints/geometry.ckpt" "$base/checkpoints/semantic.ckpt" "$run/checkpoints/"
  cp -r "$base/labels/fused" "$run/labels/"
  [ -d "$base/depth" ] && cp -r "$base/depth" "$run/"
  python3 - "$base/run.json" "$run/run.json" "$scene" <<'PY'
import json, sys
run = json.load(open(sys.argv[1]))
run["scene"] = sys.argv[3]
run["stages"] = {k: v for k, v in run["stages"].items() if k in ("geometry", "fusion", "semantic")}
json.dump(run, open(sys.argv[2], "w"), indent=2)
PY
  "$AL" --quiet group "$scene" --run "$run" --method "$method"
  "$AL" --quiet train "$scene" --run "$run" --stage instance --instance-labels groups --semantic-labels raw
  "$AL" --quiet query "$scene" --run "$run"
  "$AL" --quiet analyse "$run"
  "$AL" --quiet eval "$scene" --run "$run" --json > "$run.eval.json"
}

[ "$RUN_PIPELINE" = 1 ] && for seed in $SEEDS; do
  CASE="$OUT/seed$seed"
  mkdir -p "$CASE"
  [ -f "$CASE/scene/geo.json" ] || "$AL" --quiet synth --preset small --seed "$seed" --out "$CASE/scene"
  if [ ! -f "$CASE/run/checkpoints/semantic.ckpt" ]; then
    echo "== seed $seed: base run" >&2
    "$AL" --quiet train "$CASE/scene" --run "$CASE/run" --stage geometry --seed "$seed"
    "$AL" --quiet fuse "$CASE/scene" --run "$CASE/run"
    "$AL" --quiet train "$CASE/scene" --run "$CASE/run" --stage semantic --semantic-labels fused
  fi
  for style in $STYLES; do
    scene="$CASE/scene"
    if [ "$style" != default ]; then
      scene="$CASE/scene_$style"
      [ -f "$scene/geo.json" ] || "$AL" --quiet synth --preset small --seed "$seed" --sam-style "$style" --out "$scene"
      for shared in images labels/semantic depth dense.ply; do
        diff -rq "$CASE/scene/$shared" "$scene/$shared" > /dev/null ||
          { echo "$scene/$shared differs from $CASE/scene/$shared: the base run cannot be shared" >&2; exit 1; }
      done
    fi
    for method in $METHODS; do
      echo "== seed $seed, style $style, grouping $method" >&2
      start=$(date +%s)
      instance_chain "$CASE/run" "$scene" "$CASE/${style}_$method" "$method"
      echo $(( $(date +%s) - start )) > "$CASE/${style}_$method.seconds"
    done
  done
done

python3 - "$OUT" "$ROOT/bench" <<'PY'
import glob, json, math, os, sys
out = sys.argv[1]
sys.path.insert(0, sys.argv[2])
from eval_figures import cell, get

figures = [  # (label, json path)
    ("PQ^scene over the points", ("points", "building_pq", "pq")),
    ("SQ", ("points", "building_pq", "sq")),
    ("RQ", ("points", "building_pq", "rq")),
    ("TP", ("points", "building_pq", "true_positives")),
    ("FP", ("points", "building_pq", "false_positives")),
    ("FN", ("points", "building_pq", "false_negatives")),
    ("ids per true building", ("points", "building_pq", "ids_per_true_building")),
    ("true buildings per id", ("points", "building_pq", "true_buildings_per_id")),
    ("survey-area buildings matched %", ("buildings", "matched_pct")),
    ("PQ^scene 2-D, instance field", ("fields", "instance_pq", "pq")),
    ("PQ^scene 2-D, grouped masks", ("grouped_labels", "groups", "pq")),
]
evals = sorted(glob.glob(os.path.join(out, "seed*", "*.eval.json")))
configs = sorted({os.path.basename(f)[:-len(".eval.json")] for f in evals},
                 key=lambda c: (c.rsplit("_", 1)[0] != "default", c))
result = {"configurations": {}}
lines = ["| figure | " + " | ".join(f"{c.rsplit('_', 1)[0]}, grouping {c.rsplit('_', 1)[1]}" for c in configs) + " |",
         "|---|" + "---|" * len(configs)]
table = {c: {} for c in configs}
for config in configs:
    files = sorted(glob.glob(os.path.join(out, "seed*", config + ".eval.json")))
    seeds = [os.path.basename(os.path.dirname(f))[4:] for f in files]
    data = [json.load(open(f)) for f in files]
    result["configurations"][config] = {"seeds": seeds}
    for label, path in figures:
        values = [v for v in (get(d, *path) for d in data) if not math.isnan(v)]
        result["configurations"][config][label] = values
        table[config][label] = cell(values, f" (seed {seeds[0]})")
for label, _ in figures:
    lines.append(f"| {label} | " + " | ".join(table[c][label] for c in configs) + " |")
lines.append("| seeds | " + " | ".join(", ".join(result["configurations"][c]["seeds"]) for c in configs) + " |")
json.dump(result, open(os.path.join(out, "sam_styles.json"), "w"), indent=2)
open(os.path.join(out, "sam_styles.md"), "w").write("\n".join(lines) + "\n")
print("\n".join(lines))
PY
