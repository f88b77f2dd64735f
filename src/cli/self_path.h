#pragma once
// The path of the running aerial_lift executable, for commands that call aerial_lift again (the
// default segmenter of synthetic scenes is `aerial_lift synth-segment`).

#include <string>

namespace aerial_lift::cli {

std::string selfExecutable();

}  // namespace aerial_lift::cli
