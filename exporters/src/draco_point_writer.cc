#include "aerial_lift/exporters/draco_point_writer.h"

#include <draco/point_cloud/point_cloud.h>

#include <cstdio>
#include <limits>
#include <optional>
#include <string>

#include "aerial_lift/core/atomic_file.h"
#include "aerial_lift/core/available_memory.h"
#include "aerial_lift/core/error.h"
#include "announced_point_set.h"
#include "draco_support.h"

namespace aerial_lift {
namespace {

// Adds an attribute with one value per point (identity mapping).
int addAttribute(draco::PointCloud& cloud, draco::GeometryAttribute::Type type, int components,
                 draco::DataType data_type, bool normalized) {
  draco::GeometryAttribute attribute;
  attribute.Init(type, nullptr, static_cast<std::int8_t>(components), data_type, normalized,
                 draco::DataTypeLength(data_type) * components, 0);
  return cloud.AddAttribute(attribute, true, cloud.num_points());
}

// Copies `values` (one per point of the chunk) to the attribute's values from point `first` on.
template <class Value>
void copyValues(draco::PointCloud& cloud, int attribute, std::uint64_t first,
                const std::vector<Value>& values) {
  cloud.attribute(attribute)->buffer()->Write(static_cast<std::int64_t>(first * sizeof(Value)),
                                              values.data(), values.size() * sizeof(Value));
}

// The writer's points and the encoder's working copies at commit(), measured (`bench export`).
constexpr std::uint64_t kPeakBytesPerPoint = 85;

std::string gigabytes(std::uint64_t bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f GB", bytes / 1e9);
  return text;
}

}  // namespace

void requireMemoryForDraco(const std::filesystem::path& path, std::uint64_t points, std::uint64_t available) {
  const std::uint64_t needed = points * kPeakBytesPerPoint;
  if (needed > available)
    throw fileError(path, "a Draco cloud of " + std::to_string(points) + " points needs about " + gigabytes(needed) +
                              " of memory to encode (Draco has no streamed encoder) and " + gigabytes(available) +
                              " is available: export LAS, LAZ or PLY, which stream, or fewer points");
}

DracoWriter::DracoWriter() = default;
DracoWriter::~DracoWriter() = default;

void DracoWriter::open(const std::filesystem::path& path, const PointSetDescription& description) {
  if (file_) throw fileError(path, "DracoWriter::open called while " + path_.string() + " is open");
  path_ = path;
  if (description.crs.wkt1.empty())
    throw fileError(path_, "the point set has no CRS (WKT1) to record");
  if (description.count > std::numeric_limits<std::uint32_t>::max())
    throw fileError(path_, "Draco holds at most 4294967295 points, the set has " +
                               std::to_string(description.count));
  if (const std::optional<std::uint64_t> available = availableMemoryBytes())
    requireMemoryForDraco(path_, description.count, *available);
  if (description.count > 0 && description.bounds.isEmpty())
    throw fileError(path_, "the point set description has no bounds to choose the origin from");
  announced_ = std::make_unique<AnnouncedPointSet>(path_, description);
  crs_ = description.crs;
  software_ =
      description.software.empty() ? "aerial_lift " AERIAL_LIFT_VERSION : description.software;
  classes_ = description.has_labels ? description.classes->classes() : std::vector<ClassInfo>();
  origin_ = dracoOrigin(description.bounds);
  file_ = std::make_unique<AtomicFile>(path_);

  cloud_ = std::make_unique<draco::PointCloud>();
  cloud_->set_num_points(static_cast<draco::PointIndex::ValueType>(description.count));
  position_ = color_ = class_ = building_id_ = confidence_ = -1;
  written_ = 0;
  relative_bounds_.setEmpty();
  // Draco cannot decode attributes without values: an empty set is a cloud with metadata alone.
  if (description.count == 0) return;
  position_ =
      addAttribute(*cloud_, draco::GeometryAttribute::POSITION, 3, draco::DT_FLOAT32, false);
  if (description.has_colors)
    color_ = addAttribute(*cloud_, draco::GeometryAttribute::COLOR, 3, draco::DT_UINT8, true);
  if (description.has_labels) {
    class_ = addAttribute(*cloud_, draco::GeometryAttribute::GENERIC, 1, draco::DT_UINT8, false);
    building_id_ =
        addAttribute(*cloud_, draco::GeometryAttribute::GENERIC, 1, draco::DT_UINT32, false);
    confidence_ =
        addAttribute(*cloud_, draco::GeometryAttribute::GENERIC, 1, draco::DT_UINT8, false);
  }
}

void DracoWriter::write(const PointChunk& chunk) {
  if (!file_)
    throw fileError(path_,
                    "DracoWriter::write needs an open file (not opened, committed, or a "
                    "write failed)");
  try {
    announced_->checkChunk(chunk, written_);
    if (chunk.empty()) return;
    std::vector<Eigen::Vector3f> relative(chunk.size());
    for (std::size_t i = 0; i < chunk.size(); ++i) {
      relative[i] = (chunk.positions[i] - origin_).cast<float>();
      if (!relative[i].allFinite())
        throw fileError(path_, "point " + std::to_string(written_ + i) +
                                   " has a coordinate that is not finite");
      relative_bounds_.extend(relative[i].cast<double>());
    }
    copyValues(*cloud_, position_, written_, relative);
    if (color_ >= 0) copyValues(*cloud_, color_, written_, chunk.colors);
    if (class_ >= 0) {
      copyValues(*cloud_, class_, written_, chunk.classes);
      copyValues(*cloud_, building_id_, written_, chunk.building_ids);
      copyValues(*cloud_, confidence_, written_, chunk.confidences);
    }
    written_ += chunk.size();
  } catch (...) {
    // A failed write abandons the file: nothing will appear at the destination.
    file_.reset();
    cloud_.reset();
    throw;
  }
}

void DracoWriter::commit() {
  if (!file_)
    throw fileError(path_,
                    "DracoWriter::commit needs an open file (not opened, committed, or a "
                    "write failed)");
  try {
    announced_->checkComplete(written_);
    const DracoPositionQuantization quantization = dracoPositionQuantization(relative_bounds_);
    // The geometry metadata first: adding it replaces any attribute metadata.
    cloud_->AddMetadata(dracoGeoreferenceMetadata(origin_, crs_, software_, quantization));
    if (class_ >= 0) {
      auto classes = dracoAttributeMetadata("class", "class-table id");
      for (const ClassInfo& info : classes_) {
        classes->AddEntryString("class_" + std::to_string(info.id), info.name);
        classes->AddEntryInt("las_class_" + std::to_string(info.id), info.las_code);
      }
      cloud_->AddAttributeMetadata(class_, std::move(classes));
      cloud_->AddAttributeMetadata(
          building_id_, dracoAttributeMetadata("building_id", "building instance id, 0 = none"));
      cloud_->AddAttributeMetadata(confidence_,
                                   dracoAttributeMetadata("confidence", "label confidence 0-255"));
    }
    commitDracoFile(*file_, encodeDraco(*cloud_, quantization.bits, path_));
  } catch (...) {
    file_.reset();
    cloud_.reset();
    throw;
  }
  file_.reset();
  cloud_.reset();
}

}  // namespace aerial_lift
