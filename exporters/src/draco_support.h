#pragma once
// What the Draco point and mesh writers share: float32 positions relative to a local origin,
// quantised to stay within a millimetre, the georeferencing metadata, and the encoding.

#include <draco/compression/encode.h>
#include <draco/mesh/mesh.h>
#include <draco/metadata/geometry_metadata.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <filesystem>
#include <memory>
#include <string>

#include "aerial_lift/core/atomic_file.h"
#include "aerial_lift/geo/crs.h"

namespace aerial_lift {

// The origin positions are stored relative to: the minimum of `bounds` rounded down to the metre
// (zero for empty bounds). float32 rounds coordinates relative to it by at most half an ulp: 0.06
// mm within 1 km, 0.5 mm at 8 km.
Eigen::Vector3d dracoOrigin(const Eigen::AlignedBox3d& bounds);

struct DracoPositionQuantization {
  int bits = 1;
  double max_error_m = 0.0;  // bound on |decoded - original| per coordinate
};

// The fewest bits (1 to 30) whose step over the largest side of `relative` (the box of the float32
// positions relative to the origin; Draco quantises every axis over that same range) is at most
// 0.5 mm. The error bound adds, to the half step, three float32 ulps of the largest relative
// coordinate (the conversion to float, Draco's quantisation and dequantisation arithmetic):
// 0.42 mm for a 1 km extent, 0.97 mm for 4 km; beyond that float32 dominates (~7e-7 x extent).
DracoPositionQuantization dracoPositionQuantization(const Eigen::AlignedBox3d& relative);

// Geometry metadata entries: origin_x, origin_y, origin_z (double), crs ("EPSG:32650" | "ENU"),
// crs_epsg (int, 0 for local ENU), crs_name, crs_wkt (WKT1), software,
// position_quantization_bits (int), position_max_error_m (double).
std::unique_ptr<draco::GeometryMetadata> dracoGeoreferenceMetadata(
    const Eigen::Vector3d& origin, const Crs& crs, const std::string& software,
    const DracoPositionQuantization& quantization);

// Attribute metadata {"name": name, "description": description}.
std::unique_ptr<draco::AttributeMetadata> dracoAttributeMetadata(const std::string& name,
                                                                 const std::string& description);

// Encodes at speed 3, draco_encoder's default (kd-tree for point clouds, Edgebreaker for meshes,
// both of which reorder the points), with that position quantisation. Throws fileError(path, ...)
// when Draco refuses the geometry.
draco::EncoderBuffer encodeDraco(const draco::PointCloud& cloud, int position_bits,
                                 const std::filesystem::path& path);
draco::EncoderBuffer encodeDraco(const draco::Mesh& mesh, int position_bits,
                                 const std::filesystem::path& path);

// Writes the encoded bytes to `file` and commits it.
void commitDracoFile(AtomicFile& file, const draco::EncoderBuffer& buffer);

}  // namespace aerial_lift
