#include "las_test_files.h"

#include <fstream>
#include <iterator>

#include "test_support.h"

namespace aerial_lift::testing {

std::filesystem::path sharedLas(const std::string& folder, const std::string& name) {
  return sharedDir() / "data" / "las" / folder / name;
}

Bytes readBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return Bytes(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void writeBytes(const std::filesystem::path& path, const Bytes& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
}

Bytes assembleLas(LasHeader header, const std::vector<LasVlr>& vlrs, const Bytes& records,
                  const std::vector<LasVlr>& evlrs) {
  header.header_size = header.atLeast(1, 4)   ? kLasHeaderSize14
                       : header.atLeast(1, 3) ? kLasHeaderSize13
                                              : kLasHeaderSize10;
  Bytes body;
  for (const LasVlr& vlr : vlrs) {
    const Bytes encoded = encodeLasVlr(vlr);
    body.insert(body.end(), encoded.begin(), encoded.end());
  }
  header.vlr_count = static_cast<std::uint32_t>(vlrs.size());
  header.point_data_offset = static_cast<std::uint32_t>(header.header_size + body.size());
  const std::uint64_t count = records.size() / header.point_record_length;
  header.legacy_point_count = static_cast<std::uint32_t>(count);
  if (header.atLeast(1, 4)) header.point_count = count;
  body.insert(body.end(), records.begin(), records.end());
  if (!evlrs.empty()) {
    header.evlr_offset = header.point_data_offset + records.size();
    header.evlr_count = static_cast<std::uint32_t>(evlrs.size());
    for (const LasVlr& evlr : evlrs) {
      const Bytes encoded = encodeLasVlr(evlr);
      body.insert(body.end(), encoded.begin(), encoded.end());
    }
  }
  Bytes file = encodeLasHeader(header);
  file.insert(file.end(), body.begin(), body.end());
  return file;
}

}  // namespace aerial_lift::testing
