#pragma once
// Building meshes as binary glTF 2.0 (.glb) for CesiumJS, three.js and Blender: `export --format
// gltf`, the content of the 3D Tiles tileset and the viewer's buildings.
//
// One node per building ("building_<id>", its attributes as the node's extras), one primitive per
// surface type with the materials "ground", "wall" and "roof", flat normals. Each building is a
// feature as 3D Tiles 1.1 reads them: the EXT_mesh_features attribute _FEATURE_ID_0 is the
// building's row in an EXT_structural_metadata property table of class "building" whose
// properties are buildingAttributes() (integers INT64 with noData -1, reals FLOAT64 with noData
// -9999, texts STRING with noData ""; a text property without a value in any row is left out).

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "aerial_lift/analytics/building.h"
#include "aerial_lift/exporters/building_attributes.h"
#include "aerial_lift/exporters/building_export_context.h"

namespace aerial_lift {

struct GltfBuilding {
  std::uint32_t id = 0;
  const BuildingMesh* mesh = nullptr;      // metres, z up (ENU or a projected CRS)
  std::vector<AttributeValue> attributes;  // in the order of buildingAttributes()
};

// Where the vertices go: glTF's y-up axes, (x, z, -y) of (vertex - origin), as float32.
struct GltfPlacement {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  // true: a root node carries the origin as its translation, so the model lands where its source
  // coordinates say (3D Tiles content); false: the model sits at the glTF origin and the scene's
  // extras say where that is.
  bool translate_root = false;
};

// The .glb bytes; `scene_extras` become the scene's extras. Throws Error for a building without a
// mesh or with a triangle index out of range.
std::string buildingsGlb(const std::vector<GltfBuilding>& buildings, const GltfPlacement& placement,
                         const nlohmann::json& scene_extras);

// export --format gltf: every building of the inventory, or only `building_id`, with its most
// detailed mesh in context.crs, vertices relative to the data's minimum rounded down to the metre
// (scene extras: origin, crs, crs_name, crs_wkt, software, y_up). Written atomically; Error naming
// the file for an unknown building id or an inventory without buildings.
void writeGltf(const std::filesystem::path& path, const BuildingExportContext& context,
               std::optional<std::uint32_t> building_id = std::nullopt);

}  // namespace aerial_lift
