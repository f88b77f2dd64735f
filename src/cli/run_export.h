#pragma once
// One export of a run (DESIGN.md §5), shared by the export and demo commands: the labelled points
// (las, laz, copc, ply, draco, pgpointcloud), the building meshes, the building inventory's GIS
// feeds, glTF and 3D Tiles, or the web viewer.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace aerial_lift {
class Run;
struct RunFrame;
}  // namespace aerial_lift

namespace aerial_lift::cli {

struct ExportRequest {
  std::string format;  // one of exportFormats()
  std::string out;     // file or folder (meshes); for postgis and pgpointcloud the libpq DSN
  std::string crs;     // "", "utm", "enu", "EPSG:n" or "EPSG:h+v" (Georeference::resolveCrs)
  std::string table{};  // postgis (default aerial_lift_buildings), pgpointcloud (aerial_lift_points)
  std::optional<std::uint32_t> building = std::nullopt;  // gltf: this building only
};

std::vector<std::string> exportFormats();

// Error naming the format when it is unknown. Building formats analyse the run first when it has no
// up-to-date inventory. Returns a one-line summary ("12 buildings to out.gpkg").
std::string exportRun(Run& run, const RunFrame& frame, const ExportRequest& request);

}  // namespace aerial_lift::cli
