#pragma once
// The path of the running aerial_lift executable, for commands that call aerial_lift again (the
// default segmenter of synthetic scenes is `aerial_lift synth-segment`).

#include <string>

namespace aerial_lift::cli {

std::string selfExecutable();

// The segmenter command of a synthetic scene: this executable's synth-segment on `scene`. Error
// when the scene is not synthetic (real scenes need --segmenter).
std::string syntheticSegmenter(const std::string& scene);

}  // namespace aerial_lift::cli
