#include "aerial_lift/blocks/block_labels.h"

#include <string>

#include "aerial_lift/core/atomic_file.h"
#include "aerial_lift/core/binary_reader.h"

namespace aerial_lift {
namespace {

constexpr char kHeader[] = "aerial_lift block labels 1\n";

template <typename T>
void writeArray(std::ofstream& out, const std::vector<T>& values) {
  out.write(reinterpret_cast<const char*>(values.data()), static_cast<std::streamsize>(values.size() * sizeof(T)));
}

template <typename T>
void readArray(BinaryReader& in, std::vector<T>& values, std::uint64_t count, const char* what) {
  values.resize(count);
  in.readBytes(values.data(), count * sizeof(T), what);
}

}  // namespace

void writeBlockLabels(const std::filesystem::path& path, const BlockLabels& labels) {
  std::filesystem::create_directories(path.parent_path());
  AtomicFile file(path);
  std::ofstream& out = file.stream();
  out.write(kHeader, sizeof kHeader - 1);
  const std::uint64_t count = labels.size();
  out.write(reinterpret_cast<const char*>(&count), sizeof count);
  writeArray(out, labels.indices);
  writeArray(out, labels.classes);
  writeArray(out, labels.building_ids);
  writeArray(out, labels.confidences);
  file.commit();
}

BlockLabels readBlockLabels(const std::filesystem::path& path) {
  BinaryReader in(path);
  std::string header(sizeof kHeader - 1, '\0');
  in.readBytes(header.data(), header.size(), "header");
  if (header != kHeader) throw in.error("not an aerial_lift block labels file");
  const auto count = in.read<std::uint64_t>("point count");
  constexpr std::uint64_t kBytesPerPoint = 8 + 1 + 4 + 1;
  if (count > in.remaining() / kBytesPerPoint || count * kBytesPerPoint != in.remaining())
    throw in.error("announces " + std::to_string(count) + " points but holds " + std::to_string(in.remaining()) + " bytes of them");
  BlockLabels labels;
  readArray(in, labels.indices, count, "indices");
  readArray(in, labels.classes, count, "classes");
  readArray(in, labels.building_ids, count, "building ids");
  readArray(in, labels.confidences, count, "confidences");
  for (std::size_t k = 1; k < labels.indices.size(); ++k)
    if (labels.indices[k] <= labels.indices[k - 1]) throw in.error("point indices do not ascend at entry " + std::to_string(k));
  return labels;
}

}  // namespace aerial_lift
