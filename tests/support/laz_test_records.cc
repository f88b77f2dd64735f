#include "laz_test_records.h"

#include <random>
#include <sstream>

#include "aerial_lift/pointcloud/las_format.h"
#include "aerial_lift/pointcloud/las_header.h"
#include "aerial_lift/pointcloud/laz/laz_record_writer.h"

namespace aerial_lift::testing {

int recordLength(int format, int extra_bytes) { return lasPointLayout(format).size + extra_bytes; }

std::vector<std::uint8_t> assembleLaz(int format, int extra_bytes,
                                      const std::vector<std::uint8_t>& records,
                                      std::uint32_t chunk_size) {
  const LazParameters parameters = LazParameters::forPointFormat(format, extra_bytes, chunk_size);
  LasVlr vlr;
  vlr.user_id = LazParameters::kUserId;
  vlr.record_id = LazParameters::kRecordId;
  vlr.payload = encodeLazVlr(parameters);
  const std::vector<std::uint8_t> encoded_vlr = encodeLasVlr(vlr);

  LasHeader header;
  header.version_minor = format >= 6 ? 4 : 2;
  header.header_size = format >= 6 ? kLasHeaderSize14 : kLasHeaderSize10;
  if (format >= 6) header.global_encoding = kLasGlobalEncodingWkt;
  header.point_format = static_cast<std::uint8_t>(format);
  header.laz_compressed = true;
  header.point_record_length = static_cast<std::uint16_t>(recordLength(format, extra_bytes));
  header.scale = Eigen::Vector3d::Constant(0.01);
  header.vlr_count = 1;
  header.point_data_offset = static_cast<std::uint32_t>(header.header_size + encoded_vlr.size());
  const std::uint64_t count = records.size() / header.point_record_length;
  header.legacy_point_count = static_cast<std::uint32_t>(count);
  if (format >= 6) header.point_count = count;
  header.max = Eigen::Vector3d::Constant(1e6);  // the records' extent is not the test's concern

  std::ostringstream out;
  const std::vector<std::uint8_t> header_bytes = encodeLasHeader(header);
  out.write(reinterpret_cast<const char*>(header_bytes.data()), header_bytes.size());
  out.write(reinterpret_cast<const char*>(encoded_vlr.data()), encoded_vlr.size());
  LazRecordWriter writer(out, parameters);
  writer.write(records.data(), count);
  writer.finish();
  const std::string bytes = out.str();
  return std::vector<std::uint8_t>(bytes.begin(), bytes.end());
}

std::vector<std::uint8_t> lidarLikeRecords(int format, int extra_bytes, std::size_t count,
                                           unsigned seed) {
  const LasPointLayout layout = lasPointLayout(format);
  const int length = layout.size + extra_bytes;
  std::vector<std::uint8_t> records(count * length, 0);
  std::mt19937 random(seed);
  std::int32_t x = 100000, y = -50000, z = 2000;
  double gps = 123456.789;
  int returns_left = 0, returns = 1;
  std::uint16_t red = 30000, green = 31000, blue = 29000;
  std::uint8_t classification = 2;
  for (std::size_t i = 0; i < count; ++i) {
    std::uint8_t* b = records.data() + i * length;
    if (returns_left == 0) {
      returns = 1 + static_cast<int>(random() % 10 == 0 ? random() % 4 : 0);
      returns_left = returns;
      gps += (random() % 500 == 0) ? 1000.0 + random() % 100 : 1e-5 * (1 + random() % 3);
      x += 30 + static_cast<std::int32_t>(random() % 7);
      if (random() % 300 == 0) {  // next scan line
        x -= 9000;
        y += 150;
      }
    }
    const int return_number = returns - returns_left + 1;
    --returns_left;
    z += static_cast<std::int32_t>(random() % 41) - 20;
    if (random() % 1000 == 0) z += 30000;  // a spike
    if (random() % 50 == 0) classification = static_cast<std::uint8_t>(random() % 20);
    const std::uint16_t intensity = static_cast<std::uint16_t>(
        random() % 20 == 0 ? random() % 65536 : 200 + random() % 50);
    const bool scan_direction = (i / 700) % 2;
    const bool edge = random() % 200 == 0;
    const std::uint16_t point_source = static_cast<std::uint16_t>(7 + (i / 5000));
    const std::uint8_t user_data = static_cast<std::uint8_t>(random() % 100 == 0 ? random() : 0);
    storeLe(b, x + static_cast<std::int32_t>(random() % 5));
    storeLe(b + 4, y + static_cast<std::int32_t>(random() % 5));
    storeLe(b + 8, z);
    storeLe(b + 12, intensity);
    if (layout.extended) {
      b[14] = static_cast<std::uint8_t>(return_number | (returns << 4));
      const int channel = static_cast<int>((i / 3000) % 4);
      b[15] = static_cast<std::uint8_t>((random() % 30 == 0 ? random() % 16 : 0) | (channel << 4) |
                                        (scan_direction << 6) | (edge << 7));
      b[16] = classification;
      b[17] = user_data;
      storeLe(b + 18, static_cast<std::int16_t>(static_cast<int>(random() % 2000) - 1000));
      storeLe(b + 20, point_source);
    } else {
      b[14] = static_cast<std::uint8_t>(return_number | (returns << 3) | (scan_direction << 6) |
                                        (edge << 7));
      b[15] = static_cast<std::uint8_t>((classification & 31) |
                                        (random() % 40 == 0 ? 0x20 << (random() % 3) : 0));
      b[16] = static_cast<std::uint8_t>(static_cast<std::int8_t>(random() % 60 - 30));
      b[17] = user_data;
      storeLe(b + 18, point_source);
    }
    if (layout.gps_time >= 0) storeLe(b + layout.gps_time, gps);
    if (layout.rgb >= 0) {
      if (random() % 3 == 0) {
        red = static_cast<std::uint16_t>(red + random() % 600 - 300);
        green = static_cast<std::uint16_t>(red + random() % 200 - 100);
        blue = static_cast<std::uint16_t>(green + random() % 200 - 100);
      }
      const bool grey = random() % 10 == 0;
      storeLe(b + layout.rgb, red);
      storeLe(b + layout.rgb + 2, grey ? red : green);
      storeLe(b + layout.rgb + 4, grey ? red : blue);
    }
    if (layout.nir >= 0) storeLe(b + layout.nir, static_cast<std::uint16_t>(red / 2 + random() % 100));
    for (int e = 0; e < extra_bytes; ++e)
      b[layout.size + e] = static_cast<std::uint8_t>(e == 0 ? i / 100 : random() % 4);
  }
  return records;
}

}  // namespace aerial_lift::testing
