// GeoTIFF key directory decoding (GeoTIFF 1.0 section 2.4, as LAS 1.4 R15 section 2.6 stores it),
// written by hand: Debian 12 packages no LAS library (no PDAL, libLAS or LASzip).
#include "aerial_lift/pointcloud/las_geotiff.h"

#include "aerial_lift/core/error.h"
#include "aerial_lift/pointcloud/las_format.h"

namespace aerial_lift {

std::optional<std::uint16_t> GeoTiffKeys::shortValue(std::uint16_t id) const {
  for (const GeoTiffKey& key : keys)
    if (key.id == id && key.location == 0) return key.value;
  return std::nullopt;
}

int GeoTiffKeys::epsg() const {
  for (std::uint16_t id : {kProjectedCsType, kGeographicType}) {
    const auto code = shortValue(id);
    if (code && *code != 0 && *code != 32767) return *code;
  }
  return 0;
}

int GeoTiffKeys::verticalEpsg() const {
  const auto code = shortValue(kVerticalCsType);
  if (!code || *code == 0 || *code == 32767) return 0;
  // GeoTIFF's 5001-5033 are heights above an ellipsoid (5030 WGS 84, which LAStools writes), not
  // EPSG vertical CRSs: ellipsoidal heights, as a CRS without a vertical part.
  if (*code >= 5001 && *code <= 5033) return 0;
  return *code;
}

GeoTiffKeys parseGeoTiffKeys(const std::vector<std::uint8_t>& directory,
                             const std::vector<std::uint8_t>& doubles,
                             const std::vector<std::uint8_t>& ascii, const std::string& where) {
  if (directory.size() < 8)
    throw Error(where + ": GeoTIFF key directory of " + std::to_string(directory.size()) +
                " bytes is too short");
  const std::uint16_t version = loadLe<std::uint16_t>(directory.data());
  const std::uint16_t key_count = loadLe<std::uint16_t>(directory.data() + 6);
  if (version != 1)
    throw Error(where + ": GeoTIFF key directory version " + std::to_string(version) +
                " (1 expected)");
  if (8 + 8 * static_cast<std::size_t>(key_count) > directory.size())
    throw Error(where + ": GeoTIFF key directory announces " + std::to_string(key_count) +
                " keys but holds " + std::to_string((directory.size() - 8) / 8));
  GeoTiffKeys result;
  for (std::size_t k = 0; k < key_count; ++k) {
    const std::uint8_t* at = directory.data() + 8 + 8 * k;
    result.keys.push_back({loadLe<std::uint16_t>(at), loadLe<std::uint16_t>(at + 2),
                           loadLe<std::uint16_t>(at + 4), loadLe<std::uint16_t>(at + 6)});
  }
  for (std::size_t i = 0; i + 8 <= doubles.size(); i += 8)
    result.doubles.push_back(loadLe<double>(doubles.data() + i));
  result.ascii.assign(ascii.begin(), ascii.end());
  return result;
}

}  // namespace aerial_lift
