// Point record layouts of the LAS 1.4 R15 specification (tables 7-17), written by hand: Debian 12
// packages no LAS library (no PDAL, libLAS or LASzip).
#include "aerial_lift/pointcloud/las_format.h"

#include <string>

#include "aerial_lift/core/error.h"

namespace aerial_lift {

LasPointLayout lasPointLayout(int format) {
  LasPointLayout layout;
  layout.format = format;
  switch (format) {
    case 0:
      layout.size = 20;
      break;
    case 1:
      layout.size = 28;
      layout.gps_time = 20;
      break;
    case 2:
      layout.size = 26;
      layout.rgb = 20;
      break;
    case 3:
      layout.size = 34;
      layout.gps_time = 20;
      layout.rgb = 28;
      break;
    case 4:
      layout.size = 57;
      layout.gps_time = 20;
      layout.wave_packet = 28;
      break;
    case 5:
      layout.size = 63;
      layout.gps_time = 20;
      layout.rgb = 28;
      layout.wave_packet = 34;
      break;
    case 6:
      layout.size = 30;
      layout.gps_time = 22;
      break;
    case 7:
      layout.size = 36;
      layout.gps_time = 22;
      layout.rgb = 30;
      break;
    case 8:
      layout.size = 38;
      layout.gps_time = 22;
      layout.rgb = 30;
      layout.nir = 36;
      break;
    case 9:
      layout.size = 59;
      layout.gps_time = 22;
      layout.wave_packet = 30;
      break;
    case 10:
      layout.size = 67;
      layout.gps_time = 22;
      layout.rgb = 30;
      layout.nir = 36;
      layout.wave_packet = 38;
      break;
    default:
      throw Error("LAS point data record format " + std::to_string(format) +
                  " does not exist (0-10)");
  }
  layout.extended = format >= 6;
  return layout;
}

std::string loadFixedString(const std::uint8_t* at, std::size_t length) {
  std::size_t n = 0;
  while (n < length && at[n] != 0) ++n;
  return std::string(reinterpret_cast<const char*>(at), n);
}

void storeFixedString(std::uint8_t* at, std::size_t length, const std::string& text,
                      const char* field) {
  if (text.size() > length)
    throw Error(std::string("LAS ") + field + " \"" + text + "\" is longer than " +
                std::to_string(length) + " characters");
  std::memcpy(at, text.data(), text.size());
  std::memset(at + text.size(), 0, length - text.size());
}

}  // namespace aerial_lift
