#pragma once
// Checks that a folder of outputs holds only whole files, for the crash-safety tests (a process
// killed at a random moment, a full disk): every file under its final name is read to its end by
// the reader of its kind (ours, OpenMesh, draco_decoder, GDAL, OpenCV, nlohmann-json, node), and no
// temporary of an interrupted write is left where none may be.

#include <filesystem>
#include <string>
#include <vector>

namespace aerial_lift::testing {

// "path: problem" for each file of `folder` (recursively) that is not whole, and for each
// temporary ("dir/.name.tmp-...") unless `temporaries_allowed` (right after a kill, before the next
// write into its folder removes it). A kind of file without a check here is a problem too, so that
// a new output gets one. Empty when everything is whole.
std::vector<std::string> problemsWithOutputs(const std::filesystem::path& folder, bool temporaries_allowed = false);

}  // namespace aerial_lift::testing
