#pragma once
// The binary layout of LAS 1.0-1.4 R15 shared by the LAS reader and writer: where each point format
// (0-10) keeps its fields, the fixed sizes, and little-endian and char[N] field access.

#include <cstdint>
#include <cstring>
#include <string>

namespace aerial_lift {

struct LasPointLayout {
  int format = 0;
  int size = 0;           // bytes of the standard fields (a record may be longer: extra bytes)
  bool extended = false;  // formats 6-10: 4-bit returns, 8-bit class, 16-bit scan angle
  // Byte offsets within the record; -1 where the format lacks the field.
  int gps_time = -1;
  int rgb = -1;
  int nir = -1;
  int wave_packet = -1;
};

// The layout of point data record format `format`; Error for a format outside 0..10.
LasPointLayout lasPointLayout(int format);

// Bit 4 of the global encoding: the CRS is given as WKT (required for formats 6-10).
constexpr std::uint16_t kLasGlobalEncodingWkt = 1u << 4;
// The point format byte's two high bits flag LAZ compression.
constexpr std::uint8_t kLasCompressionBits = 0xC0;

// Sizes of the fixed parts of a LAS file.
constexpr int kLasHeaderSize10 = 227;  // LAS 1.0-1.2
constexpr int kLasHeaderSize13 = 235;  // LAS 1.3
constexpr int kLasHeaderSize14 = 375;  // LAS 1.4
constexpr int kLasVlrHeaderSize = 54;
constexpr int kLasEvlrHeaderSize = 60;

// Little-endian stores and loads at a byte address (every platform we build for is little-endian).
template <typename T>
inline void storeLe(std::uint8_t* at, T value) {
  std::memcpy(at, &value, sizeof(T));
}
template <typename T>
inline T loadLe(const std::uint8_t* at) {
  T value;
  std::memcpy(&value, at, sizeof(T));
  return value;
}

// The fixed-length, NUL-padded text fields of LAS (char[N]): read up to the first NUL; write, or
// Error("LAS <field> \"text\" is longer than N characters").
std::string loadFixedString(const std::uint8_t* at, std::size_t length);
void storeFixedString(std::uint8_t* at, std::size_t length, const std::string& text,
                      const char* field);

}  // namespace aerial_lift
