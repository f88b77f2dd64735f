#pragma once
// Writes the buildings as an OGC 3D Tiles 1.1 tileset (https://docs.ogc.org/cs/22-025r4/) for
// CesiumJS, ArcGIS and deck.gl: DIR/tileset.json and DIR/tiles/*.glb.
//
// The tree: a quadtree over the buildings' footprint centroids (at most 32 buildings a cell). Each
// cell's tile holds its buildings' LoD 1.2 solids (geometric error: the largest roof height span
// the flat LoD 1.2 roof hides, roof_z_max - roof_z_70p) and refines (REPLACE) to a child with
// each building's most detailed mesh (geometric error 0). An inner tile has no content; its
// geometric error is its tallest building's height (what leaving it out would miss). Every
// content is a glb of buildingsGlb (one feature per building with the attributes of
// buildingAttributes(), heights in context.crs's vertical) in the scene's ENU frame around the
// tile's centre, placed by the root transform (ENU at the georeference's origin -> ECEF, WGS 84).
// Bounding volumes are regions (WGS 84 longitude/latitude in radians, ellipsoidal heights).

#include <cstddef>
#include <filesystem>

#include "aerial_lift/exporters/building_export_context.h"

namespace aerial_lift {

struct TilesetSummary {
  std::size_t buildings = 0;
  std::size_t tiles = 0;     // tiles with content
  int depth = 0;             // levels of the tree
};

// The folder is replaced as a whole (writeDirectoryAtomically). Error naming the folder for an
// inventory without buildings.
TilesetSummary writeTileset(const std::filesystem::path& folder, const BuildingExportContext& context);

}  // namespace aerial_lift
