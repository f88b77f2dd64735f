#pragma once
// `aerial_lift synth-segment --scene SCENE IN OUT`: the synthetic segmenter of the segmenter
// protocol (DESIGN.md §4). For every camera of IN/cameras.json it ray-traces the true classes of
// the scene's city (rebuilt from SCENE/gt/city.json; IN's pixels are ignored), applies the
// scene's label-noise model (SCENE/gt/noise.json) keyed by that camera, and writes OUT/<stem>.png
// (8-bit class ids; <stem> is the image name without its extension, sub-folders kept). A camera
// raised above the city sees roofs smaller, so they are confused less often — the effect the
// scale-adaptive fusion relies on.

#include <cstddef>
#include <filesystem>

namespace aerial_lift {

// Returns the number of label maps written. Bad input (missing or malformed cameras.json,
// missing gt/city.json, gt/noise.json or geo.json) is an Error naming the file.
std::size_t runSyntheticSegmenter(const std::filesystem::path& scene, const std::filesystem::path& in,
                                  const std::filesystem::path& out);

}  // namespace aerial_lift
