#!/usr/bin/env bash
# The results table of the paper's Tables 2-6 on the synthetic benchmark: for each preset and seed,
# the demo pipeline (geometry with the MVS depth prior, fused semantic labels, grouped instances),
# then from the same geometry: the semantic field on the raw labels (Semantic-NeRF style), the
# instance ablation (SAM masks / + geometry filter / + filter + cross-view grouping per view or in
# the ground plan) for both instance methods, a geometry without the depth prior, and the 3-D point
# baseline of bench/classify_baseline.sh (trained on other seeds' cities). Every figure comes from
# `aerial_lift eval`; the script only gathers them into OUT/results.md (the main figures, the IoU of
# each class from the labels to the points, each instance method on each kind of masks) and
# OUT/results.json (every seed's value).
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
    # Every training stage runs to its iterations (no time budget), so that no row depends on how
    # loaded the machine was.
    "$AL" demo --preset "$preset" --seed "$seed" --out "$CASE" --time-budget 0 > "$CASE.demo.txt"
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
    "$AL" --quiet train "$SCENE" --run "$CASE/no_depth_prior" --stage geometry --no-depth-prior --time-budget 0
    "$AL" --quiet eval "$SCENE" --run "$CASE/no_depth_prior" --json > "$CASE/no_depth_prior.eval.json"
  done
done
[ "$RUN_PIPELINE" = 1 ] && AERIAL_LIFT="$AL" "$ROOT/bench/classify_baseline.sh" --out "$OUT" --presets "$PRESETS" --seeds "$SEEDS" > /dev/null

python3 - "$OUT" "$ROOT/bench" <<'PY'
import glob, json, math, os, sys
out = sys.argv[1]
sys.path.insert(0, sys.argv[2])
from eval_figures import cell, get

# Where the semantic figures are in an eval JSON: on the test views (2-D), over the dense points (3-D).
SEMANTIC_2D = ("fields", "semantic")
SEMANTIC_3D = ("points", "semantic")
rows = [  # the main table: (table, row label, run, json path)
    ("Tab. 2 labels", "2-D mIoU, raw labels (all views)", "run", ("raw_labels", "semantic_all_views", "miou")),
    ("Tab. 2 labels", "2-D mIoU, fused labels (all views)", "run", ("fused_labels", "semantic_all_views", "miou")),
    ("Tab. 3 semantic field", "2-D mIoU, field on raw labels (Semantic-NeRF)", "semantic_raw", SEMANTIC_2D + ("miou",)),
    ("Tab. 3 semantic field", "2-D mIoU, field on fused labels", "run", SEMANTIC_2D + ("miou",)),
    ("Tab. 3 semantic field", "2-D mIoU, field on true labels", "semantic_gt", SEMANTIC_2D + ("miou",)),
    ("Tab. 3 semantic field", "3-D mIoU, field on raw labels", "semantic_raw", SEMANTIC_3D + ("miou",)),
    ("Tab. 3 semantic field", "3-D mIoU, field on fused labels", "run", SEMANTIC_3D + ("miou",)),
    ("Tab. 3 semantic field", "3-D mIoU, field on true labels", "semantic_gt", SEMANTIC_3D + ("miou",)),
    ("Tab. 3 semantic field", "3-D mIoU, 3-D point baseline (random trees, other seeds' true 3-D classes)", "baseline_3d", SEMANTIC_3D + ("miou",)),
    ("Tab. 5 instances", "PQ^scene 2-D of the masks themselves: raw SAM", "run", ("raw_labels", "sam_pq_test_views", "pq")),
    ("Tab. 5 instances", "PQ^scene 2-D of the masks themselves: ground-plan groups", "run", ("grouped_labels", "groups", "pq")),
    ("Tab. 6 geometry", "PSNR, with MVS depth prior (dB)", "run", ("fields", "psnr")),
    ("Tab. 6 geometry", "PSNR, without depth prior (dB)", "no_depth_prior", ("fields", "psnr")),
    ("Tab. 6 geometry", "depth error % altitude, with prior", "run", ("fields", "depth_median_abs_error_pct_of_altitude")),
    ("Tab. 6 geometry", "depth error % altitude, without prior", "no_depth_prior", ("fields", "depth_median_abs_error_pct_of_altitude")),
    ("Buildings", "footprint IoU (median)", "run", ("buildings", "median_footprint_iou")),
    ("Buildings", "abs. height error m (median)", "run", ("buildings", "median_abs_height_error_m")),
    ("Buildings", "volume error % (median)", "run", ("buildings", "median_abs_volume_error_pct")),
    ("Buildings", "matched % of the survey area's", "run", ("buildings", "matched_pct")),
]
# Per class: where each class's IoU is lost, from the labels to the field and the points.
class_columns = [  # (column, run, json path before the class)
    ("raw labels 2-D", "run", ("raw_labels", "semantic_all_views", "class_iou")),
    ("fused labels 2-D", "run", ("fused_labels", "semantic_all_views", "class_iou")),
    ("field on raw 2-D", "semantic_raw", SEMANTIC_2D + ("class_iou",)),
    ("field on fused 2-D", "run", SEMANTIC_2D + ("class_iou",)),
    ("field on true 2-D", "semantic_gt", SEMANTIC_2D + ("class_iou",)),
    ("field on raw 3-D", "semantic_raw", SEMANTIC_3D + ("class_iou",)),
    ("field on fused 3-D", "run", SEMANTIC_3D + ("class_iou",)),
    ("field on true 3-D", "semantic_gt", SEMANTIC_3D + ("class_iou",)),
    ("3-D baseline", "baseline_3d", SEMANTIC_3D + ("class_iou",)),
]
classes = ("building", "ground", "car", "tree")
# Instances (Tab. 4/5): each method on each kind of masks, on the test views and over the points.
instance_labels = [("gt", "true building ids"), ("sam", "SAM masks"), ("filtered", "+ geometry filter"),
                   ("per_view", "+ filter + cross-view per view (Algorithm 1)"),
                   ("groups", "+ filter + cross-view in the ground plan (default)")]
PQ_2D, PQ_3D = ("fields", "instance_pq"), ("points", "building_pq")
instance_columns = [  # (column, figures, part; None: the TP / FP / FN counts)
    ("PQ 2-D", PQ_2D, "pq"), ("SQ 2-D", PQ_2D, "sq"), ("RQ 2-D", PQ_2D, "rq"), ("TP / FP / FN 2-D", PQ_2D, None),
    ("PQ 3-D points", PQ_3D, "pq"), ("TP / FP / FN 3-D points", PQ_3D, None)]

cases = sorted(d for d in glob.glob(os.path.join(out, "*_seed*")) if os.path.isdir(d))
presets = sorted({os.path.basename(c).split("_seed")[0] for c in cases})


def values_of(preset, run, path):
    """The figure of every seed of `preset` that has it."""
    values = []
    for case in cases:
        if os.path.basename(case).split("_seed")[0] != preset:
            continue
        f = os.path.join(case, run + ".eval.json")
        if os.path.exists(f):
            v = get(json.load(open(f)), *path)
            if not math.isnan(v):
                values.append(v)
    return values


def counts_cell(preset, run, figures):
    """'TP / FP / FN' as means over the seeds."""
    means = []
    for part in ("true_positives", "false_positives", "false_negatives"):
        v = values_of(preset, run, figures + (part,))
        means.append(f"{sum(v) / len(v):.1f}" if v else "-")
    return " / ".join(means)


result = {"seeds": {p: [os.path.basename(c).split("_seed")[1] for c in cases if os.path.basename(c).startswith(p + "_seed")]
                    for p in presets}, "rows": []}
lines = []
for preset in presets:
    lines += [f"**{preset}**, seeds {', '.join(result['seeds'][preset])}: mean ± sd over the seeds", "",
              "| table | figure | mean ± sd |", "|---|---|---|"]
    for table, label, run, path in rows:
        values = values_of(preset, run, path)
        result["rows"].append({"preset": preset, "table": table, "figure": label, "values": values})
        lines.append(f"| {table} | {label} | {cell(values)} |")
    seconds = [int(open(c + ".demo_seconds").read()) for c in cases
               if os.path.basename(c).startswith(preset + "_seed") and os.path.exists(c + ".demo_seconds")]
    result.setdefault("demo_seconds", {})[preset] = seconds
    lines.append(f"| Time | demo (s, each seed) | " + ", ".join(map(str, seconds)) + " |")
    lines += ["", "| IoU per class | " + " | ".join(c for c, _, _ in class_columns) + " |",
              "|---|" + "---|" * len(class_columns)]
    for name in classes:
        cells = []
        for column, run, path in class_columns:
            values = values_of(preset, run, path + (name,))
            result["rows"].append({"preset": preset, "table": "per class", "figure": f"{name}, {column}", "values": values})
            cells.append(cell(values))
        lines.append(f"| {name} | " + " | ".join(cells) + " |")
    lines += ["", "| PQ^scene of the instance field | labels | " + " | ".join(c for c, _, _ in instance_columns) + " |",
              "|---|---|" + "---|" * len(instance_columns)]
    for method in ("contrastive", "assignment"):
        for labels, name in instance_labels:
            run = f"instance_{method}_{labels}"
            cells = []
            for column, figures, part in instance_columns:
                if part is None:
                    cells.append(counts_cell(preset, run, figures))
                    continue
                values = values_of(preset, run, figures + (part,))
                result["rows"].append({"preset": preset, "table": "instances", "figure": f"{method}, {labels}, {column}",
                                       "values": values})
                cells.append(cell(values))
            lines.append(f"| {method} | {name} | " + " | ".join(cells) + " |")
    lines.append("")
json.dump(result, open(os.path.join(out, "results.json"), "w"), indent=2)
open(os.path.join(out, "results.md"), "w").write("\n".join(lines))
print("\n".join(lines))
PY
