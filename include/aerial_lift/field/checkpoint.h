#pragma once
// A checkpoint: JSON metadata plus named float tensors in one binary file ("ALCK" magic, version,
// JSON length, JSON, raw little-endian floats), written atomically so a kill -9 at any moment
// leaves either the previous or the new checkpoint, never a torn one.

#include <cstdint>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace aerial_lift {

class Checkpoint {
 public:
  nlohmann::json& meta() { return meta_; }
  const nlohmann::json& meta() const { return meta_; }

  void put(const std::string& name, const std::vector<float>& values) { tensors_[name] = values; }
  bool has(const std::string& name) const { return tensors_.count(name) > 0; }
  // Copies the tensor into `values`, which must already have the stored size (Error otherwise).
  void get(const std::string& name, std::vector<float>& values) const;

  void write(const std::filesystem::path& path) const;
  static Checkpoint read(const std::filesystem::path& path);

 private:
  nlohmann::json meta_ = nlohmann::json::object();
  std::map<std::string, std::vector<float>> tensors_;
  std::string source_;
};

}  // namespace aerial_lift
