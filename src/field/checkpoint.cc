#include "aerial_lift/field/checkpoint.h"

#include "aerial_lift/core/atomic_file.h"
#include "aerial_lift/core/binary_reader.h"
#include "aerial_lift/core/error.h"

namespace aerial_lift {
namespace {
constexpr char kMagic[4] = {'A', 'L', 'C', 'K'};
constexpr std::uint32_t kVersion = 1;
}  // namespace

void Checkpoint::get(const std::string& name, std::vector<float>& values) const {
  const auto it = tensors_.find(name);
  if (it == tensors_.end()) throw Error(source_ + ": checkpoint has no tensor \"" + name + "\"");
  if (it->second.size() != values.size())
    throw Error(source_ + ": tensor \"" + name + "\" has " + std::to_string(it->second.size()) +
                " values, the model expects " + std::to_string(values.size()) +
                " (was the run trained with another configuration?)");
  values = it->second;
}

void Checkpoint::write(const std::filesystem::path& path) const {
  nlohmann::json header = meta_;
  header["tensors"] = nlohmann::json::array();
  for (const auto& [name, values] : tensors_) header["tensors"].push_back({{"name", name}, {"count", values.size()}});
  const std::string text = header.dump();
  AtomicFile file(path);
  auto& out = file.stream();
  out.write(kMagic, 4);
  out.write(reinterpret_cast<const char*>(&kVersion), 4);
  const std::uint64_t length = text.size();
  out.write(reinterpret_cast<const char*>(&length), 8);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  for (const auto& [name, values] : tensors_)
    out.write(reinterpret_cast<const char*>(values.data()), static_cast<std::streamsize>(values.size() * sizeof(float)));
  file.commit();
}

Checkpoint Checkpoint::read(const std::filesystem::path& path) {
  BinaryReader reader(path);
  char magic[4];
  reader.readBytes(magic, 4, "checkpoint magic");
  if (std::string(magic, 4) != std::string(kMagic, 4)) throw reader.error("not an aerial_lift checkpoint");
  const auto version = reader.read<std::uint32_t>("checkpoint version");
  if (version != kVersion) throw reader.error("unsupported checkpoint version " + std::to_string(version));
  const auto length = reader.read<std::uint64_t>("checkpoint header length");
  if (length > reader.remaining()) throw reader.error("truncated checkpoint header");
  std::string text(length, '\0');
  reader.readBytes(text.data(), length, "checkpoint header");
  Checkpoint checkpoint;
  checkpoint.source_ = path.string();
  try {
    checkpoint.meta_ = nlohmann::json::parse(text);
    for (const auto& entry : checkpoint.meta_.at("tensors")) {
      const auto count = entry.at("count").get<std::uint64_t>();
      if (count > reader.remaining() / sizeof(float)) throw reader.error("truncated checkpoint tensors");
      std::vector<float> values(count);
      reader.readBytes(values.data(), count * sizeof(float), "checkpoint tensor");
      checkpoint.tensors_[entry.at("name").get<std::string>()] = std::move(values);
    }
  } catch (const nlohmann::json::exception& e) {
    throw reader.error(std::string("corrupt checkpoint header: ") + e.what());
  }
  if (reader.remaining() != 0) throw reader.error("corrupt checkpoint: trailing bytes");
  checkpoint.meta_.erase("tensors");
  return checkpoint;
}

}  // namespace aerial_lift
