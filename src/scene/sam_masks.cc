#include "aerial_lift/scene/sam_masks.h"

#include <algorithm>
#include <numeric>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "aerial_lift/core/error.h"
#include "aerial_lift/core/json_file.h"

namespace aerial_lift {
namespace {

SamMask cropMask(const cv::Mat1b& full, float score) {
  SamMask mask;
  mask.box = cv::boundingRect(full);
  mask.pixels = full(mask.box).clone();
  mask.area = cv::countNonZero(mask.pixels);
  mask.score = score;
  return mask;
}

// pycocotools' compressed counts: 5 bits per char (offset 48), continuation bit 0x20, sign bit
// 0x10, counts after the second stored as differences to the count two before.
std::vector<std::uint32_t> uncompressCounts(const std::string& s) {
  std::vector<std::uint32_t> counts;
  std::size_t p = 0;
  while (p < s.size()) {
    long long x = 0;
    int k = 0;
    bool more = true;
    while (more) {
      if (p >= s.size()) throw Error("truncated RLE string");
      const long long c = static_cast<long long>(s[p]) - 48;
      if (c < 0 || c > 63) throw Error("invalid character in RLE string");
      x |= (c & 0x1f) << (5 * k);
      more = (c & 0x20) != 0;
      ++p;
      ++k;
      if (!more && (c & 0x10))  // sign-extend
        x = static_cast<long long>(static_cast<unsigned long long>(x) | (~0ULL << (5 * k)));
      if (k > 12) throw Error("invalid RLE string");
    }
    if (counts.size() > 2) x += counts[counts.size() - 2];
    if (x < 0) throw Error("negative run in RLE string");
    counts.push_back(static_cast<std::uint32_t>(x));
  }
  return counts;
}

}  // namespace

cv::Mat1b decodeCocoRle(const std::vector<std::uint32_t>& counts, int height, int width) {
  const std::uint64_t total = std::uint64_t(height) * width;
  const std::uint64_t sum = std::accumulate(counts.begin(), counts.end(), std::uint64_t{0});
  if (sum != total)
    throw Error("RLE runs cover " + std::to_string(sum) + " pixels, the mask has " + std::to_string(total));
  // Runs are column-major: decode into the transposed image, then transpose.
  cv::Mat1b transposed(width, height, static_cast<unsigned char>(0));
  unsigned char* data = transposed.ptr();
  std::uint64_t position = 0;
  bool inside = false;
  for (std::uint32_t run : counts) {
    if (inside) std::fill(data + position, data + position + run, static_cast<unsigned char>(255));
    position += run;
    inside = !inside;
  }
  cv::Mat1b mask;
  cv::transpose(transposed, mask);
  return mask;
}

cv::Mat1b decodeCocoRle(const std::string& compressed_counts, int height, int width) {
  return decodeCocoRle(uncompressCounts(compressed_counts), height, width);
}

std::string encodeCocoRle(const cv::Mat1b& mask) {
  cv::Mat1b transposed;
  cv::transpose(mask, transposed);
  std::vector<long long> counts;
  bool inside = false;
  long long run = 0;
  for (auto it = transposed.begin(); it != transposed.end(); ++it) {
    const bool value = *it != 0;
    if (value != inside) {
      counts.push_back(run);
      run = 0;
      inside = value;
    }
    ++run;
  }
  counts.push_back(run);
  std::string s;
  for (std::size_t i = 0; i < counts.size(); ++i) {
    long long x = counts[i];
    if (i > 2) x -= counts[i - 2];
    bool more = true;
    while (more) {
      long long c = x & 0x1f;
      x >>= 5;
      more = (c & 0x10) ? x != -1 : x != 0;
      if (more) c |= 0x20;
      s.push_back(static_cast<char>(c + 48));
    }
  }
  return s;
}

cv::Mat1w SamMaskSet::toIdMap() const {
  cv::Mat1w ids(size, static_cast<unsigned short>(0));
  std::vector<std::size_t> order(masks.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return masks[a].area > masks[b].area; });
  for (std::size_t index : order) {
    const SamMask& m = masks[index];
    ids(m.box).setTo(static_cast<unsigned short>(std::min<std::size_t>(index + 1, 65535)), m.pixels);
  }
  return ids;
}

SamMaskSet samMasksFromIdMap(const cv::Mat1w& ids) {
  SamMaskSet set;
  set.size = ids.size();
  double max_id = 0;
  cv::minMaxLoc(ids, nullptr, &max_id);
  std::vector<int> present(static_cast<std::size_t>(max_id) + 1, 0);
  for (auto v : ids) present[v] = 1;
  for (std::size_t id = 1; id < present.size(); ++id) {
    if (!present[id]) continue;
    const cv::Mat1b full = ids == static_cast<unsigned short>(id);
    set.masks.push_back(cropMask(full, 1.0f));
  }
  return set;
}

SamMaskSet readSamMaskPng(const std::filesystem::path& path) {
  requireReadableFile(path);
  const cv::Mat image = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
  if (image.empty()) throw fileError(path, "cannot be decoded as an image");
  if (image.channels() != 1 || (image.depth() != CV_16U && image.depth() != CV_8U))
    throw fileError(path, "SAM masks must be a single-channel 16-bit (or 8-bit) PNG of instance ids");
  cv::Mat1w ids;
  image.convertTo(ids, CV_16U);
  return samMasksFromIdMap(ids);
}

SamMaskSet readSamMaskJson(const std::filesystem::path& path) {
  const nlohmann::json json = readJsonFile(path);
  const nlohmann::json& list = json.is_object() && json.contains("annotations") ? json["annotations"] : json;
  if (!list.is_array()) throw fileError(path, "expected a list of SAM masks");
  SamMaskSet set;
  int index = 0;
  for (const auto& entry : list) {
    const std::string label = "mask " + std::to_string(index++);
    if (!entry.is_object() || !entry.contains("segmentation"))
      throw fileError(path, label + " has no \"segmentation\"");
    const auto& segmentation = entry["segmentation"];
    if (!segmentation.is_object() || !segmentation.contains("size") || !segmentation.contains("counts") ||
        !segmentation["size"].is_array() || segmentation["size"].size() != 2)
      throw fileError(path, label + ": segmentation must be COCO RLE {\"size\": [h, w], \"counts\": ...}");
    const int height = static_cast<int>(integerIn(segmentation["size"][0], 1, 100000, path, label + ": its height"));
    const int width = static_cast<int>(integerIn(segmentation["size"][1], 1, 100000, path, label + ": its width"));
    if (set.size.area() == 0) set.size = cv::Size(width, height);
    if (set.size != cv::Size(width, height))
      throw fileError(path, label + " has a different size from the first mask");
    cv::Mat1b full;
    try {
      const auto& counts = segmentation["counts"];
      if (counts.is_string())
        full = decodeCocoRle(counts.get<std::string>(), height, width);
      else if (counts.is_array())
        full = decodeCocoRle(counts.get<std::vector<std::uint32_t>>(), height, width);
      else
        throw Error("counts must be a string or a list");
    } catch (const nlohmann::json::exception&) {
      throw fileError(path, label + ": counts must be a string or a list of non-negative integers");
    } catch (const Error& e) {
      throw fileError(path, label + ": " + e.what());
    }
    if (cv::countNonZero(full) == 0) continue;
    set.masks.push_back(cropMask(full, entry.value("predicted_iou", 1.0f)));
  }
  return set;
}

SamMaskSet readSamMasks(const std::filesystem::path& path) {
  return path.extension() == ".json" ? readSamMaskJson(path) : readSamMaskPng(path);
}

}  // namespace aerial_lift
