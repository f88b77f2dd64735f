#pragma once
// Point records of LAS point formats 0-3 and 6-8 (raw bytes) shaped like airborne LiDAR, for the
// LAZ codec tests: a scan line of pulses with one to four returns, GPS times that step per pulse
// and jump between flight lines, classes, flags, colours that vary smoothly and in steps.

#include <cstdint>
#include <vector>

namespace aerial_lift::testing {

// `count` records of `format`, each followed by `extra_bytes` varying extra bytes.
std::vector<std::uint8_t> lidarLikeRecords(int format, int extra_bytes, std::size_t count,
                                           unsigned seed);

// The record length of `format` with `extra_bytes`.
int recordLength(int format, int extra_bytes);

// A whole LAZ file of these records (LAS 1.2 for formats 0-3, 1.4 for 6-8), through our writer.
std::vector<std::uint8_t> assembleLaz(int format, int extra_bytes,
                                      const std::vector<std::uint8_t>& records,
                                      std::uint32_t chunk_size = 50000);

}  // namespace aerial_lift::testing
