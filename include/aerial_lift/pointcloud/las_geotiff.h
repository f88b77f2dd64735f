#pragma once
// The GeoTIFF keys with which LAS files before 1.4 give their CRS (VLRs "LASF_Projection" 34735 key
// directory, 34736 doubles, 34737 ASCII), decoded far enough to name the EPSG code.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace aerial_lift {

struct GeoTiffKey {
  std::uint16_t id = 0;
  std::uint16_t location = 0;  // 0: `value` is the value; 34736 / 34737: index into those arrays
  std::uint16_t count = 0;
  std::uint16_t value = 0;
};

struct GeoTiffKeys {
  static constexpr std::uint16_t kGeographicType = 2048;
  static constexpr std::uint16_t kProjectedCsType = 3072;
  static constexpr std::uint16_t kVerticalCsType = 4096;

  std::vector<GeoTiffKey> keys;
  std::vector<double> doubles;  // GeoDoubleParamsTag
  std::string ascii;            // GeoAsciiParamsTag

  // The value of a key stored in the directory itself (location 0), if the key is there.
  std::optional<std::uint16_t> shortValue(std::uint16_t id) const;
  // ProjectedCSTypeGeoKey, else GeographicTypeGeoKey, where it is an EPSG code (not 0 "unknown" nor
  // 32767 "user-defined"); 0 otherwise.
  int epsg() const;
  // VerticalCSTypeGeoKey where it is an EPSG code; 0 otherwise (ellipsoidal or unknown heights).
  int verticalEpsg() const;
};

// Decodes the three VLR payloads (`doubles` and `ascii` may be empty); errors "<where>: problem".
GeoTiffKeys parseGeoTiffKeys(const std::vector<std::uint8_t>& directory,
                             const std::vector<std::uint8_t>& doubles,
                             const std::vector<std::uint8_t>& ascii, const std::string& where);

}  // namespace aerial_lift
