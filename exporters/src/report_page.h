#pragma once
// The HTML, CSS and JavaScript of the building inventory report, around its JSON data (written by
// hand: no Debian package makes such a report).

#include <string>

namespace aerial_lift {

// `title` is plain text (escaped here); `data_json` must already be safe inside a <script>
// element (no '<').
std::string reportPage(const std::string& title, const std::string& data_json);

}  // namespace aerial_lift
