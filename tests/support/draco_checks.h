#pragma once
// The independent Draco decoders that check our .drc files: Debian's draco_decoder (package
// draco) and npm draco3d (tests/js/check_draco.mjs). A missing one fails the test, naming it.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace aerial_lift::testing {

// draco_decoder -i drc -o ply: the decoded positions (relative to the file's origin), colours and
// faces as PLY. Throws std::runtime_error when the tool is missing or fails.
void dracoDecodeToPly(const std::filesystem::path& drc, const std::filesystem::path& ply);

// The JSON that tests/js/check_draco.mjs prints for the file (every point's values). Throws
// std::runtime_error when tests/js/node_modules/draco3d is missing or the script fails.
nlohmann::json dracoJsCheck(const std::filesystem::path& drc);

// The attribute of check_draco.mjs's JSON whose metadata "name" is `name` (or, for an empty
// name, the attribute of that type); a test failure and an empty object when there is none.
nlohmann::json dracoAttribute(const nlohmann::json& decoded, const std::string& type,
                              const std::string& name = "");

}  // namespace aerial_lift::testing
