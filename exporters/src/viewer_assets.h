#pragma once
// The viewer's page and three.js, built into the executable (exporters/viewer/, embedded by
// cmake/EmbedFiles.cmake) so that an exported viewer works offline and needs no install folder.

#include <vector>

namespace aerial_lift {

struct ViewerAsset {
  const char* path;  // relative to the viewer folder, e.g. "lib/three.module.js"
  const unsigned char* begin;
  const unsigned char* end;
};

const std::vector<ViewerAsset>& viewerAssets();

}  // namespace aerial_lift
