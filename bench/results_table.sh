#!/usr/bin/env bash
# The results table of the paper's Tables 2-6 on the synthetic benchmark: for each preset and seed,
# the demo pipeline (geometry with the MVS depth prior, fused semantic labels, grouped instances),
# then from the same geometry: the semantic field on the raw labels (Semantic-NeRF style), the
# instance ablation (SAM masks / + geometry filter / + filter + cross-view grouping per view or in
# the ground plan) for both instance methods, a geometry without the depth prior, and the 3-D point
# baseline of bench/classify_baseline.sh (trained on other seeds' cities). Every figure comes from
# `aerial_lift eval`; the script only gathers them into OUT/results.md and OUT/results.json.
#
#   bench/results_table.sh [--out DIR] [--presets "small medium"] [--seeds "1 2 3"] [--table-only]
# --table-only gathers the table from the eval files already in DIR.
set -euo pipefail
source "$(dirname "$0")/lib.sh"
OUT=results
PRESETS="small"
SEEDS="1"
parse_options "$0 [--out DIR] [--presets \"small medium\"] [--seeds \"1 2 3\"] [--table-only]" "OUT PRESETS SEEDS" "$@"

# A copy of run $1 at $2 without the stages named after it (and without what depends on them).
derived_run() {
  local from=$1 to=$2; shift 2
  rm -rf "$to"; cp -r "$from" "$to"
  rm -rf "$to/points" "$to/buildings" "$to/eval.json"
  for stage in "$@"; do rm -f "$to/checkpoints/$stage.ckpt"; done
  python3 - "$to/run.json" "$@" <<'PY'
import json, sys
path, stages = sys.argv[1], sys.argv[2:]
run = json.load(open(path))
for name in stages + ["query", "analyse"]:
    run["stages"].pop(name, None)
json.dump(run, open(path, "w"), indent=2)
PY
}

evaluate() {  # run folder -> its eval JSON next to it
  "$AL" --quiet query "$SCENE" --run "$1"
  "$AL" --quiet eval "$SCENE" --run "$1" --json > "$1.eval.json"
}

[ "$RUN_PIPELINE" = 1 ] && for preset in $PRESETS; do
  for seed in $SEEDS; do
    CASE="$OUT/${preset}_seed$seed"
    SCENE="$CASE/scene"
    echo "== $preset, seed $seed" >&2
    start=$(date +%s)
    "$AL" demo --preset "$preset" --seed "$seed" --out "$CASE" > "$CASE.demo.txt"
    echo $(( $(date +%s) - start )) > "$CASE.demo_seconds"
    cp "$CASE/run/eval.json" "$CASE/run.eval.json"
    RUN="$CASE/run"
    "$AL" --quiet group "$SCENE" --run "$RUN" --output sam --no-filter --no-cross-view
    "$AL" --quiet group "$SCENE" --run "$RUN" --output filtered --no-cross-view
    "$AL" --quiet group "$SCENE" --run "$RUN" --output per_view --method views
    derived_run "$RUN" "$CASE/semantic_raw" semantic instance
    "$AL" --quiet train "$SCENE" --run "$CASE/semantic_raw" --stage semantic --semantic-labels raw
    evaluate "$CASE/semantic_raw"
    # Capacity checks: the semantic field, then each instance field, on the true labels.
    derived_run "$RUN" "$CASE/semantic_gt" semantic instance
    "$AL" --quiet train "$SCENE" --run "$CASE/semantic_gt" --stage semantic --semantic-labels gt
    evaluate "$CASE/semantic_gt"
    for method in contrastive assignment; do
      derived_run "$CASE/semantic_gt" "$CASE/instance_${method}_gt"
      "$AL" --quiet train "$SCENE" --run "$CASE/instance_${method}_gt" --stage instance \
        --instance-method "$method" --instance-labels gt
      evaluate "$CASE/instance_${method}_gt"
    done
    for method in contrastive assignment; do
      for labels in sam filtered per_view groups; do
        derived_run "$RUN" "$CASE/instance_${method}_$labels" instance
        "$AL" --quiet train "$SCENE" --run "$CASE/instance_${method}_$labels" --stage instance \
          --instance-method "$method" --instance-labels "$labels"
        evaluate "$CASE/instance_${method}_$labels"
      done
    done
    "$AL" --quiet train "$SCENE" --run "$CASE/no_depth_prior" --stage geometry --no-depth-prior --time-budget 900
    "$AL" --quiet eval "$SCENE" --run "$CASE/no_depth_prior" --json > "$CASE/no_depth_prior.eval.json"
  done
done
[ "$RUN_PIPELINE" = 1 ] && AERIAL_LIFT="$AL" "$ROOT/bench/classify_baseline.sh" --out "$OUT" --presets "$PRESETS" --seeds "$SEEDS" > /dev/null

python3 - "$OUT" "$ROOT/bench" <<'PY'
import glob, json, math, os, sys
out = sys.argv[1]
sys.path.insert(0, sys.argv[2])
from eval_figures import cell, get

rows = [  # (table, row label, file, json path)
    ("Tab. 2 labels", "2-D mIoU, raw labels (all views)", "run", ("raw_labels", "semantic_all_views", "miou")),
    ("Tab. 2 labels", "2-D mIoU, fused labels (all views)", "run", ("fused_labels", "semantic_all_views", "miou")),
    ("Tab. 2 labels", "2-D building IoU, raw labels", "run", ("raw_labels", "semantic_all_views", "building_iou")),
    ("Tab. 2 labels", "2-D building IoU, fused labels", "run", ("fused_labels", "semantic_all_views", "building_iou")),
    ("Tab. 3 semantic field", "2-D mIoU, field on raw labels (Semantic-NeRF)", "semantic_raw", ("fields", "semantic", "miou")),
    ("Tab. 3 semantic field", "2-D mIoU, field on fused labels", "run", ("fields", "semantic", "miou")),
    ("Tab. 3 semantic field", "3-D mIoU, field on raw labels", "semantic_raw", ("points", "semantic", "miou")),
    ("Tab. 3 semantic field", "3-D mIoU, field on fused labels", "run", ("points", "semantic", "miou")),
    ("Tab. 3 semantic field", "2-D mIoU, field on true labels", "semantic_gt", ("fields", "semantic", "miou")),
    ("Tab. 3 semantic field", "3-D mIoU, 3-D point baseline (random trees, other seeds' true 3-D classes)", "baseline_3d", ("points", "semantic", "miou")),
]
for c in ("building", "ground", "car", "tree"):
    rows += [("Tab. 3 per class", f"2-D IoU {c}, field on fused labels", "run", ("fields", "semantic", "class_iou", c)),
             ("Tab. 3 per class", f"3-D IoU {c}, field on fused labels", "run", ("points", "semantic", "class_iou", c)),
             ("Tab. 3 per class", f"3-D IoU {c}, 3-D point baseline", "baseline_3d", ("points", "semantic", "class_iou", c))]
for method in ("contrastive", "assignment"):
    rows.append(("Tab. 4 instances", f"PQ^scene 2-D, {method}, true building ids", f"instance_{method}_gt", ("fields", "instance_pq", "pq")))
for method in ("contrastive", "assignment"):
    for labels, name in (("sam", "SAM masks"), ("filtered", "+ geometry filter"),
                         ("per_view", "+ filter + cross-view per view (Algorithm 1)"),
                         ("groups", "+ filter + cross-view in the ground plan")):
        rows.append(("Tab. 5 instances", f"PQ^scene 2-D, {method}, {name}", f"instance_{method}_{labels}", ("fields", "instance_pq", "pq")))
        rows.append(("Tab. 5 instances", f"PQ^scene 3-D points, {method}, {name}", f"instance_{method}_{labels}", ("points", "building_pq", "pq")))
for part, name in (("sq", "SQ"), ("rq", "RQ"), ("true_positives", "TP"), ("false_positives", "FP"), ("false_negatives", "FN")):
    rows.append(("Tab. 5 instances", f"{name} 3-D points, contrastive, ground-plan groups", "instance_contrastive_groups", ("points", "building_pq", part)))
rows += [
    ("Tab. 6 geometry", "PSNR, with MVS depth prior (dB)", "run", ("fields", "psnr")),
    ("Tab. 6 geometry", "PSNR, without depth prior (dB)", "no_depth_prior", ("fields", "psnr")),
    ("Tab. 6 geometry", "depth error % altitude, with prior", "run", ("fields", "depth_median_abs_error_pct_of_altitude")),
    ("Tab. 6 geometry", "depth error % altitude, without prior", "no_depth_prior", ("fields", "depth_median_abs_error_pct_of_altitude")),
    ("Buildings", "footprint IoU (median)", "run", ("buildings", "median_footprint_iou")),
    ("Buildings", "abs. height error m (median)", "run", ("buildings", "median_abs_height_error_m")),
    ("Buildings", "volume error % (median)", "run", ("buildings", "median_abs_volume_error_pct")),
    ("Buildings", "matched % of the survey area's", "run", ("buildings", "matched_pct")),
]

cases = sorted(d for d in glob.glob(os.path.join(out, "*_seed*")) if os.path.isdir(d))
presets = sorted({os.path.basename(c).split("_seed")[0] for c in cases})
result = {"rows": []}
lines = ["| table | figure | " + " | ".join(f"{p} (mean ± sd over seeds)" for p in presets) + " |",
         "|---|---|" + "---|" * len(presets)]
for table, label, run, path in rows:
    row = {"table": table, "figure": label}
    cells = []
    for preset in presets:
        values = []
        for case in cases:
            if os.path.basename(case).split("_seed")[0] != preset:
                continue
            f = os.path.join(case, run + ".eval.json")
            if os.path.exists(f):
                v = get(json.load(open(f)), *path)
                if not math.isnan(v):
                    values.append(v)
        row[preset] = values
        cells.append(cell(values))
    result["rows"].append(row)
    lines.append(f"| {table} | {label} | " + " | ".join(cells) + " |")
for preset in presets:
    seconds = [int(open(c + ".demo_seconds").read()) for c in cases
               if os.path.basename(c).startswith(preset + "_seed") and os.path.exists(c + ".demo_seconds")]
    result.setdefault("demo_seconds", {})[preset] = seconds
    lines.append(f"| Time | demo, {preset} (s) | " + ", ".join(map(str, seconds)) + " |")
json.dump(result, open(os.path.join(out, "results.json"), "w"), indent=2)
open(os.path.join(out, "results.md"), "w").write("\n".join(lines) + "\n")
print("\n".join(lines))
PY
