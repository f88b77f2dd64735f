#include "draco_support.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "aerial_lift/core/error.h"

namespace aerial_lift {
namespace {

constexpr double kQuantizationStep = 0.0005;  // metres
constexpr int kMaxQuantizationBits = 30;      // Draco's limit
constexpr int kFloatErrorUlps = 3;
// draco_encoder's default (compression level 7). On the benchmark city, speed 5 (the library's
// default) gives files twice as large (14 bytes a point instead of 7) in half the time; speeds
// 0 to 3 give the same kd-tree point clouds.
constexpr int kEncodingSpeed = 3;

void configure(draco::Encoder& encoder, const draco::PointCloud& geometry, int position_bits) {
  encoder.SetSpeedOptions(kEncodingSpeed, kEncodingSpeed);
  // libdraco 1.5.5 crashes quantising positions where there are none.
  if (geometry.num_points() > 0)
    encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, position_bits);
}

void requireEncoded(const draco::Status& status, const std::filesystem::path& path) {
  if (!status.ok())
    throw fileError(path, "Draco cannot encode the geometry: " + status.error_msg_string());
}

}  // namespace

Eigen::Vector3d dracoOrigin(const Eigen::AlignedBox3d& bounds) {
  return bounds.isEmpty() ? Eigen::Vector3d::Zero() : Eigen::Vector3d(bounds.min().array().floor());
}

DracoPositionQuantization dracoPositionQuantization(const Eigen::AlignedBox3d& relative) {
  DracoPositionQuantization quantization;
  if (relative.isEmpty()) return quantization;
  const double range = relative.sizes().maxCoeff();
  while (quantization.bits < kMaxQuantizationBits &&
         range / (std::ldexp(1.0, quantization.bits) - 1.0) > kQuantizationStep)
    ++quantization.bits;
  const double step = range / (std::ldexp(1.0, quantization.bits) - 1.0);
  const float largest = static_cast<float>(
      std::max(relative.min().cwiseAbs().maxCoeff(), relative.max().cwiseAbs().maxCoeff()));
  const double ulp = std::nextafter(largest, std::numeric_limits<float>::infinity()) - largest;
  quantization.max_error_m = step / 2.0 + kFloatErrorUlps * ulp;
  return quantization;
}

std::unique_ptr<draco::GeometryMetadata> dracoGeoreferenceMetadata(
    const Eigen::Vector3d& origin, const Crs& crs, const std::string& software,
    const DracoPositionQuantization& quantization) {
  auto metadata = std::make_unique<draco::GeometryMetadata>();
  metadata->AddEntryDouble("origin_x", origin.x());
  metadata->AddEntryDouble("origin_y", origin.y());
  metadata->AddEntryDouble("origin_z", origin.z());
  metadata->AddEntryString("crs", crs.code());
  metadata->AddEntryInt("crs_epsg", crs.epsg);
  metadata->AddEntryString("crs_name", crs.name);
  metadata->AddEntryString("crs_wkt", crs.wkt1);
  metadata->AddEntryString("software", software);
  metadata->AddEntryInt("position_quantization_bits", quantization.bits);
  metadata->AddEntryDouble("position_max_error_m", quantization.max_error_m);
  return metadata;
}

std::unique_ptr<draco::AttributeMetadata> dracoAttributeMetadata(const std::string& name,
                                                                 const std::string& description) {
  auto metadata = std::make_unique<draco::AttributeMetadata>();
  metadata->AddEntryString("name", name);
  metadata->AddEntryString("description", description);
  return metadata;
}

draco::EncoderBuffer encodeDraco(const draco::PointCloud& cloud, int position_bits,
                                 const std::filesystem::path& path) {
  draco::Encoder encoder;
  configure(encoder, cloud, position_bits);
  draco::EncoderBuffer buffer;
  requireEncoded(encoder.EncodePointCloudToBuffer(cloud, &buffer), path);
  return buffer;
}

draco::EncoderBuffer encodeDraco(const draco::Mesh& mesh, int position_bits,
                                 const std::filesystem::path& path) {
  draco::Encoder encoder;
  configure(encoder, mesh, position_bits);
  draco::EncoderBuffer buffer;
  requireEncoded(encoder.EncodeMeshToBuffer(mesh, &buffer), path);
  return buffer;
}

void commitDracoFile(AtomicFile& file, const draco::EncoderBuffer& buffer) {
  file.stream().write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
  file.commit();
}

}  // namespace aerial_lift
