// Extra Bytes descriptors of LAS 1.4 R15 (section 2.5, table 24), written by hand: Debian 12
// packages no LAS library (no PDAL, libLAS or LASzip).
#include "aerial_lift/pointcloud/las_extra_bytes.h"

#include "aerial_lift/core/error.h"
#include "aerial_lift/pointcloud/las_format.h"

namespace aerial_lift {
namespace {

constexpr std::size_t kDescriptorSize = 192;
// Offsets within a descriptor.
constexpr std::size_t kDataType = 2, kOptions = 3, kName = 4, kNoData = 40, kMin = 64, kMax = 88,
                      kScale = 112, kOffset = 136, kDescription = 160;

using Scalar = LasExtraBytesField::Scalar;

std::size_t scalarSize(Scalar scalar) {
  switch (scalar) {
    case Scalar::Undocumented:
      return 0;
    case Scalar::UInt8:
    case Scalar::Int8:
      return 1;
    case Scalar::UInt16:
    case Scalar::Int16:
      return 2;
    case Scalar::UInt32:
    case Scalar::Int32:
    case Scalar::Float:
      return 4;
    case Scalar::UInt64:
    case Scalar::Int64:
    case Scalar::Double:
      return 8;
  }
  return 0;
}

bool isUnsigned(Scalar s) {
  return s == Scalar::UInt8 || s == Scalar::UInt16 || s == Scalar::UInt32 || s == Scalar::UInt64;
}
bool isFloating(Scalar s) { return s == Scalar::Float || s == Scalar::Double; }

// no_data, min and max are stored as 8 bytes of the type's widest kind (uint64, int64 or double).
double loadAnyType(Scalar scalar, const std::uint8_t* at) {
  if (isFloating(scalar)) return loadLe<double>(at);
  if (isUnsigned(scalar)) return static_cast<double>(loadLe<std::uint64_t>(at));
  return static_cast<double>(loadLe<std::int64_t>(at));
}

void storeAnyType(Scalar scalar, std::uint8_t* at, double value) {
  if (isFloating(scalar))
    storeLe(at, value);
  else if (isUnsigned(scalar))
    storeLe(at, static_cast<std::uint64_t>(value));
  else
    storeLe(at, static_cast<std::int64_t>(value));
}

}  // namespace

Scalar LasExtraBytesField::scalar() const {
  return data_type == 0 ? Scalar::Undocumented : static_cast<Scalar>((data_type - 1) % 10 + 1);
}

int LasExtraBytesField::elementCount() const {
  return data_type == 0 ? 1 : (data_type - 1) / 10 + 1;
}

std::size_t LasExtraBytesField::size() const {
  return data_type == 0 ? options : scalarSize(scalar()) * elementCount();
}

double LasExtraBytesField::value(const std::uint8_t* extra_bytes, int element) const {
  if (data_type == 0)
    throw Error("extra bytes field \"" + name + "\" is undocumented bytes, not a number");
  if (element < 0 || element >= elementCount())
    throw Error("extra bytes field \"" + name + "\" has no element " + std::to_string(element));
  const std::uint8_t* at = extra_bytes + byte_offset + scalarSize(scalar()) * element;
  double raw = 0.0;
  switch (scalar()) {
    case Scalar::UInt8:
      raw = loadLe<std::uint8_t>(at);
      break;
    case Scalar::Int8:
      raw = loadLe<std::int8_t>(at);
      break;
    case Scalar::UInt16:
      raw = loadLe<std::uint16_t>(at);
      break;
    case Scalar::Int16:
      raw = loadLe<std::int16_t>(at);
      break;
    case Scalar::UInt32:
      raw = loadLe<std::uint32_t>(at);
      break;
    case Scalar::Int32:
      raw = loadLe<std::int32_t>(at);
      break;
    case Scalar::UInt64:
      raw = static_cast<double>(loadLe<std::uint64_t>(at));
      break;
    case Scalar::Int64:
      raw = static_cast<double>(loadLe<std::int64_t>(at));
      break;
    case Scalar::Float:
      raw = loadLe<float>(at);
      break;
    case Scalar::Double:
      raw = loadLe<double>(at);
      break;
    case Scalar::Undocumented:
      break;
  }
  return raw * scale[element] + offset[element];
}

std::vector<LasExtraBytesField> parseLasExtraBytes(const std::vector<std::uint8_t>& payload,
                                                   const std::string& where) {
  if (payload.size() % kDescriptorSize != 0)
    throw Error(where + ": Extra Bytes VLR of " + std::to_string(payload.size()) +
                " bytes is not a whole number of 192-byte descriptors");
  std::vector<LasExtraBytesField> fields;
  std::size_t byte_offset = 0;
  for (std::size_t start = 0; start < payload.size(); start += kDescriptorSize) {
    const std::uint8_t* d = payload.data() + start;
    LasExtraBytesField field;
    field.data_type = d[kDataType];
    field.options = d[kOptions];
    field.name = loadFixedString(d + kName, 32);
    field.description = loadFixedString(d + kDescription, 32);
    if (field.data_type > 30)
      throw Error(where + ": extra bytes field \"" + field.name + "\" has unknown data type " +
                  std::to_string(field.data_type));
    if (field.data_type != 0) {
      const Scalar scalar = field.scalar();
      for (int e = 0; e < field.elementCount(); ++e) {
        if (field.has(LasExtraBytesField::kNoData))
          field.no_data[e] = loadAnyType(scalar, d + kNoData + 8 * e);
        if (field.has(LasExtraBytesField::kMin))
          field.min[e] = loadAnyType(scalar, d + kMin + 8 * e);
        if (field.has(LasExtraBytesField::kMax))
          field.max[e] = loadAnyType(scalar, d + kMax + 8 * e);
        if (field.has(LasExtraBytesField::kScale))
          field.scale[e] = loadLe<double>(d + kScale + 8 * e);
        if (field.has(LasExtraBytesField::kOffset))
          field.offset[e] = loadLe<double>(d + kOffset + 8 * e);
      }
    }
    field.byte_offset = byte_offset;
    byte_offset += field.size();
    fields.push_back(field);
  }
  return fields;
}

std::vector<std::uint8_t> encodeLasExtraBytes(const std::vector<LasExtraBytesField>& fields) {
  std::vector<std::uint8_t> payload(fields.size() * kDescriptorSize, 0);
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const LasExtraBytesField& field = fields[i];
    std::uint8_t* d = payload.data() + i * kDescriptorSize;
    d[kDataType] = field.data_type;
    d[kOptions] = field.options;
    storeFixedString(d + kName, 32, field.name, "extra bytes name");
    storeFixedString(d + kDescription, 32, field.description, "extra bytes description");
    if (field.data_type == 0) continue;
    for (int e = 0; e < field.elementCount(); ++e) {
      if (field.has(LasExtraBytesField::kNoData))
        storeAnyType(field.scalar(), d + kNoData + 8 * e, field.no_data[e]);
      if (field.has(LasExtraBytesField::kMin))
        storeAnyType(field.scalar(), d + kMin + 8 * e, field.min[e]);
      if (field.has(LasExtraBytesField::kMax))
        storeAnyType(field.scalar(), d + kMax + 8 * e, field.max[e]);
      if (field.has(LasExtraBytesField::kScale)) storeLe(d + kScale + 8 * e, field.scale[e]);
      if (field.has(LasExtraBytesField::kOffset)) storeLe(d + kOffset + 8 * e, field.offset[e]);
    }
  }
  return payload;
}

}  // namespace aerial_lift
