#pragma once
// Extra Bytes descriptors (LAS 1.4 VLR "LASF_Spec" record 4): the typed attributes that follow the
// standard fields of every point record, parsed, encoded, and decoded from a record's bytes.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace aerial_lift {

struct LasExtraBytesField {
  // The scalar data types 1-10; 0 is "undocumented bytes" (`options` then holds the byte count);
  // 11-30 are the deprecated 2- and 3-element arrays of the same scalars.
  enum class Scalar : std::uint8_t {
    Undocumented = 0,
    UInt8,
    Int8,
    UInt16,
    Int16,
    UInt32,
    Int32,
    UInt64,
    Int64,
    Float,
    Double
  };
  enum Option : std::uint8_t { kNoData = 1, kMin = 2, kMax = 4, kScale = 8, kOffset = 16 };

  std::uint8_t data_type = 0;
  std::uint8_t options = 0;  // Option bits saying which of the values below the file gives
  std::string name;          // at most 32 characters
  std::string description;   // at most 32 characters
  // Per element; an absent scale is 1 and an absent offset 0.
  std::array<double, 3> no_data{0.0, 0.0, 0.0};
  std::array<double, 3> min{0.0, 0.0, 0.0};
  std::array<double, 3> max{0.0, 0.0, 0.0};
  std::array<double, 3> scale{1.0, 1.0, 1.0};
  std::array<double, 3> offset{0.0, 0.0, 0.0};
  std::size_t byte_offset = 0;  // where the field starts within a record's extra bytes

  Scalar scalar() const;
  int elementCount() const;
  std::size_t size() const;  // bytes per record
  bool has(Option option) const { return (options & option) != 0; }
  // Element `element` of the field in a record's extra bytes, scale and offset applied.
  double value(const std::uint8_t* extra_bytes, int element = 0) const;
};

// The descriptors of an Extra Bytes VLR payload (192 bytes each), with their byte offsets; errors
// say "<where>: problem".
std::vector<LasExtraBytesField> parseLasExtraBytes(const std::vector<std::uint8_t>& payload,
                                                   const std::string& where);
// The VLR payload for these descriptors.
std::vector<std::uint8_t> encodeLasExtraBytes(const std::vector<LasExtraBytesField>& fields);

}  // namespace aerial_lift
