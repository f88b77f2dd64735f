#pragma once
// Writes one mesh file per building (DESIGN.md §5: meshes/building_<id>.{ply,obj,drc}) in the
// output CRS, keeping the surface type (ground, wall, roof) of every triangle.

#include <cstddef>
#include <filesystem>

#include "aerial_lift/exporters/building_export_context.h"

namespace aerial_lift {

struct MeshFormats {
  bool ply = true;
  bool obj = true;
  bool draco = true;
};

// Each building's most detailed mesh: lod22 where roof planes were found, else lod12 (recorded as
// lod 2.2 or 1.2), every vertex converted to context.crs and rounded to the millimetre
// (projectBuildings). Surface codes: 0 ground, 1 wall, 2 roof.
//   building_<id>.ply  binary little-endian; vertex: double x y z; face: list uchar uint
//                      vertex_indices, uchar surface; comments software, crs, crs_name, crs_wkt,
//                      building_id, lod and the surface legend, one line each.
//   building_<id>.obj  the same comments after '#', "o building_<id>", "v x y z" to the
//                      millimetre, faces (1-based) under "g ground", "g wall", "g roof".
//   building_<id>.drc  a Draco mesh: float32 positions relative to the building's origin (its
//                      minimum rounded down to the metre), the geometry metadata of DracoWriter
//                      (origin_x/y/z, crs, crs_epsg, crs_name, crs_wkt, software, quantisation)
//                      plus building_id (int) and lod (string); the surface as a GENERIC uint8
//                      attribute per face (attribute metadata name "surface", values "0 ground, 1
//                      wall, 2 roof"), so Draco splits a vertex shared by faces of different types
//                      into one point per type (same position).
// Triangles keep their orientation (counter-clockwise seen from outside). The folder is replaced
// as a whole (writeDirectoryAtomically) and holds the mesh files alone; an error leaves the
// previous folder, if any, untouched. Returns the number of files written.
std::size_t writeBuildingMeshes(const std::filesystem::path& folder,
                                const BuildingExportContext& context,
                                const MeshFormats& formats = {});

}  // namespace aerial_lift
