#!/usr/bin/env bash
# bench/colmap_registration.sh [SCENE]: the fraction of a synthetic scene's images that COLMAP's own
# structure-from-motion registers from the pixels alone (feature_extractor, exhaustive_matcher and
# mapper, all on the CPU) — a check that the synthetic textures are rich enough for photogrammetry.
# Without SCENE it generates the small preset (seed 1) with the aerial_lift binary
# ($AERIAL_LIFT_BIN, else build*/src/cli/aerial_lift under the repository root). Target: >= 80 %.
# The only prior given to COLMAP is the focal length an image's EXIF would hold.
set -euo pipefail

root="$(cd "$(dirname "$0")/.." && pwd)"
work="$(mktemp -d "${TMPDIR:-/tmp}/colmap_registration.XXXXXX")"
trap 'rm -rf "$work"' EXIT
export QT_QPA_PLATFORM=offscreen

scene="${1:-}"
if [[ -z "$scene" ]]; then
  binary="${AERIAL_LIFT_BIN:-}"
  if [[ -z "$binary" ]]; then
    for candidate in "$root"/build/src/cli/aerial_lift "$root"/build*/src/cli/aerial_lift; do
      [[ -x "$candidate" ]] && binary="$candidate" && break
    done
  fi
  [[ -x "${binary:-}" ]] || { echo "colmap_registration: no aerial_lift binary (set AERIAL_LIFT_BIN)" >&2; exit 1; }
  scene="$work/small"
  "$binary" --quiet synth --preset small --seed 1 --out "$scene"
fi
[[ -d "$scene/images" ]] || { echo "colmap_registration: $scene/images not found" >&2; exit 1; }
command -v colmap >/dev/null || { echo "colmap_registration: colmap not installed" >&2; exit 1; }

# Focal length prior as a factor of the larger image side: the mean focal of the scene's cameras
# (COLMAP's own default, 1.2, is what it assumes when an image has no EXIF).
focal_factor="$(awk '!/^#/ && NF >= 5 { f += $5; w = ($3 > $4 ? $3 : $4); n++ }
                     END { if (n) printf "%.4f", f / n / w; else print "1.2" }' "$scene/sparse/cameras.txt" 2>/dev/null || echo 1.2)"
images="$(find "$scene/images" -maxdepth 1 -type f | wc -l)"
start=$(date +%s)
colmap feature_extractor --database_path "$work/database.db" --image_path "$scene/images" \
  --ImageReader.camera_model SIMPLE_RADIAL --ImageReader.default_focal_length_factor "$focal_factor" \
  --SiftExtraction.use_gpu 0 > "$work/features.log" 2>&1
colmap exhaustive_matcher --database_path "$work/database.db" --SiftMatching.use_gpu 0 > "$work/matches.log" 2>&1
mkdir -p "$work/sparse"
colmap mapper --database_path "$work/database.db" --image_path "$scene/images" --output_path "$work/sparse" \
  > "$work/mapper.log" 2>&1
elapsed=$(( $(date +%s) - start ))

registered=0
for model in "$work"/sparse/*/; do
  [[ -f "$model/images.bin" || -f "$model/images.txt" ]] || continue
  count="$(colmap model_analyzer --path "$model" 2>&1 | awk -F': ' '/Registered images/ { print $2 }')"
  (( ${count:-0} > registered )) && registered="$count"
done
models="$(find "$work/sparse" -mindepth 1 -maxdepth 1 -type d | wc -l)"
awk -v r="$registered" -v n="$images" -v m="$models" -v s="$elapsed" 'BEGIN {
  printf "registered %d of %d images (%.1f %%) in the largest of %d model(s); COLMAP took %d s\n", r, n, 100 * r / n, m, s }'
