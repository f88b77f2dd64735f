#!/usr/bin/env bash
# The 3-D point baseline (the paper's RandLA-Net row): `aerial_lift classify` — random trees on
# geometric features — trained on the true 3-D classes of other synthetic cities and applied to
# each test city's dense cloud, scored by `aerial_lift eval` with the same 3-D mIoU as lifting.
# For each test seed the training seeds are the others of --train-seeds (the default holds seed 4
# out as a city no default was chosen on). Then real LiDAR: the Delft AHN3 tile cut at y = 447527
# (RD New) into a north and a south part, each classified by a model trained on the other, compared
# with the classes the tile was delivered with.
#
#   bench/classify_baseline.sh [--out DIR] [--presets "small"] [--seeds "1 2 3 4"] [--train-seeds "1 2 3 4"]
#                              [--table-only]
# A scene already at DIR/<preset>_seed<N>/scene (results_table.sh's) is used as it is; others are
# synthesised under DIR/classify_scenes/. Writes DIR/<preset>_seed<N>/baseline_3d(.eval.json),
# DIR/delft/, and the table DIR/classify_baseline.md (mean ± sd over the test seeds).
set -euo pipefail
source "$(dirname "$0")/lib.sh"
OUT=classify_baseline
PRESETS="small"
SEEDS="1 2 3 4"
TRAIN_SEEDS="1 2 3 4"
parse_options "$0 [--out DIR] [--presets \"small\"] [--seeds \"1 2 3 4\"] [--train-seeds \"1 2 3 4\"] [--table-only]" \
  "OUT PRESETS SEEDS TRAIN_SEEDS" "$@"

scene_of() {  # preset seed -> a scene folder of that city (synthesised once)
  local case_scene="$OUT/${1}_seed$2/scene" own="$OUT/classify_scenes/${1}_seed$2"
  if [ -f "$case_scene/geo.json" ]; then echo "$case_scene"; return; fi
  [ -f "$own/geo.json" ] || "$AL" --quiet synth --preset "$1" --seed "$2" --out "$own" >&2
  echo "$own"
}

if [ "$RUN_PIPELINE" = 1 ]; then
  for preset in $PRESETS; do
    for seed in $SEEDS; do
      echo "== $preset, test seed $seed" >&2
      CASE="$OUT/${preset}_seed$seed"
      mkdir -p "$CASE"
      train=()
      for other in $TRAIN_SEEDS; do [ "$other" = "$seed" ] || train+=(--scene "$(scene_of "$preset" "$other")"); done
      test_scene="$(scene_of "$preset" "$seed")"
      start=$(date +%s)
      "$AL" --quiet classify train "${train[@]}" --out "$CASE/baseline_3d.yml.gz"
      rm -rf "$CASE/baseline_3d"
      "$AL" --quiet classify apply "$test_scene" --run "$CASE/baseline_3d" --model "$CASE/baseline_3d.yml.gz"
      echo $(( $(date +%s) - start )) > "$CASE/baseline_3d.seconds"
      "$AL" --quiet eval "$test_scene" --run "$CASE/baseline_3d" --json > "$CASE/baseline_3d.eval.json"
    done
  done

  echo "== Delft AHN3, north and south parts" >&2
  DELFT="$OUT/delft"
  mkdir -p "$DELFT"
  python3 - "$ROOT/../shared/data/real/delft/ahn3_delft_east.las" "$DELFT" 447527 <<'PY'
# Cuts the LAS 1.2 tile record by record at a northing, each part's point counts set (bounds kept).
import struct, sys
source, folder, northing = sys.argv[1], sys.argv[2], float(sys.argv[3])
data = open(source, "rb").read()
offset, = struct.unpack_from("<I", data, 96)
length, = struct.unpack_from("<H", data, 105)
count, = struct.unpack_from("<I", data, 107)
scale_y, = struct.unpack_from("<d", data, 139)
offset_y, = struct.unpack_from("<d", data, 163)
parts = {"north": [], "south": []}
for i in range(count):
    record = data[offset + i * length: offset + (i + 1) * length]
    y = struct.unpack_from("<i", record, 4)[0] * scale_y + offset_y
    parts["north" if y >= northing else "south"].append(record)
for name, records in parts.items():
    header = bytearray(data[:offset])
    struct.pack_into("<I", header, 107, len(records))
    by_return = [0] * 5
    for record in records:
        if 1 <= record[14] & 7 <= 5:
            by_return[(record[14] & 7) - 1] += 1
    struct.pack_into("<5I", header, 111, *by_return)
    open(f"{folder}/{name}.las", "wb").write(bytes(header) + b"".join(records))
PY
  for pair in "north south" "south north"; do
    set -- $pair
    "$AL" --quiet classify train --points "$DELFT/$1.las" --crs EPSG:7415 --out "$DELFT/model_$1.yml.gz"
    rm -rf "$DELFT/$2_classified"
    "$AL" --quiet classify apply --points "$DELFT/$2.las" --crs EPSG:7415 --model "$DELFT/model_$1.yml.gz" --out "$DELFT/$2_classified"
  done
fi

python3 - "$OUT" "$ROOT/bench" <<'PY'
import glob, json, os, sys
out = sys.argv[1]
sys.path.insert(0, sys.argv[2])
from eval_figures import cell, get

rows = [("3-D mIoU", ("semantic", "miou"))] + [
    (f"3-D IoU {c}", ("semantic", "class_iou", c)) for c in ("building", "ground", "car", "tree")] + [
    ("PQ^scene 3-D points (ids from the class)", ("building_pq", "pq"))]
lines = ["| figure | test seeds | baseline (mean ± sd) | per seed |", "|---|---|---|---|"]
result = {"synthetic": {}, "delft": {}}
for preset in sorted({os.path.basename(d).split("_seed")[0] for d in glob.glob(os.path.join(out, "*_seed*"))}):
    files = sorted(glob.glob(os.path.join(out, f"{preset}_seed*", "baseline_3d.eval.json")))
    seeds = [int(f.split("_seed")[1].split("/")[0]) for f in files]
    evals = [json.load(open(f)).get("points", {}) for f in files]
    for label, path in rows:
        values = [get(e, *path) for e in evals]
        held_in = [v for s, v in zip(seeds, values) if s <= 3]
        per_seed = ", ".join(f"{s}: {v:.2f}" for s, v in zip(seeds, values))
        lines.append(f"| {preset}: {label} | 1–3 | {cell(held_in, ' (1 seed)')} | {per_seed} |")
        result["synthetic"].setdefault(preset, {})[label] = dict(zip(map(str, seeds), values))
lines += ["", "| Delft AHN3 (trained on the other part) | points | IoU building | IoU ground | IoU other (class 1) | mIoU | buildings from the class |",
          "|---|---|---|---|---|---|---|"]
for part in ("north", "south"):
    run = os.path.join(out, "delft", f"{part}_classified", "run.json")
    if not os.path.exists(run):
        continue
    stage = json.load(open(run))["stages"]["classify"]
    a = stage["agreement_with_given_classes"]
    iou = a["class_iou"]
    lines.append(f"| {part} | {stage['points']} | {iou.get('building', float('nan')):.2f} | {iou.get('ground', float('nan')):.2f} | "
                 f"{iou.get('unlabelled', float('nan')):.2f} | {a['miou']:.2f} | {stage['buildings_from_class']} |")
    result["delft"][part] = stage
open(os.path.join(out, "classify_baseline.md"), "w").write("\n".join(lines) + "\n")
json.dump(result, open(os.path.join(out, "classify_baseline.json"), "w"), indent=2)
print("\n".join(lines))
PY
