// LAZ's layered chunked compressor (compressor 3: LAS point formats 6-8, items POINT14, RGB14,
// RGBNIR14 and BYTE14 of version 3), the chunk's layout. Written by hand from the LAZ format
// description, as Debian 12 packages no LAZ library; the layout is the format's:
//
//   the first record, raw | u32 point count | u32 byte size of every layer | the layers' bytes
//
// the layers in item order, each item's in the format's order (POINT14 nine, RGB one, NIR one,
// BYTE14 one per byte). Splitting a point's fields into layers lets a reader decode only some.
#include <algorithm>
#include <cstring>
#include <limits>
#include <string>

#include "aerial_lift/core/error.h"
#include "aerial_lift/pointcloud/las_format.h"
#include "aerial_lift/pointcloud/laz/chunk_codec.h"
#include "aerial_lift/pointcloud/laz/layered_parts.h"

namespace aerial_lift {

std::vector<std::uint8_t> LazLayerWriter::finish() {
  if (!kept) return {};
  coder.done();
  return coder.bytes();
}

void LazLayerReader::open(const std::uint8_t* begin, const std::uint8_t* end) {
  present = begin != end;
  if (present) coder = LazDecoder(begin, end);
}

namespace {

constexpr std::size_t kPoint14Size = 30;
// A valid layer's decoder never reads past its end (the encoder's final bytes cover the
// look-ahead); a few bytes of slack, more is a truncated or corrupt layer.
constexpr std::size_t kMaxOverrun = 4;

Error corrupt(const std::string& problem) { return Error("corrupt LAZ chunk: " + problem); }

// What follows POINT14 in a record, in item order.
struct FollowerItem {
  enum Kind { Rgb, Nir, Bytes } kind;
  std::size_t size;
};

std::string itemName(const LazItem& item) {
  return "item type " + std::to_string(static_cast<int>(item.type)) + " (" +
         std::to_string(item.size) + " bytes, version " + std::to_string(item.version) + ")";
}

// The record's followers, checking the items are the layered compressor's: POINT14 first, then
// RGB14 or RGBNIR14 and BYTE14, all of version 3. Error otherwise.
std::vector<FollowerItem> layeredFollowers(const std::vector<LazItem>& items) {
  const auto unsupported = [](const LazItem& item, const char* why) {
    return Error("LAZ layered compressor: " + itemName(item) + " " + why);
  };
  if (items.empty() || items[0].type != LazItemType::Point14)
    throw Error("LAZ layered compressor: the items must start with POINT14");
  std::vector<FollowerItem> followers;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const LazItem& item = items[i];
    if (item.version != 3) throw unsupported(item, "is not of version 3");
    switch (item.type) {
      case LazItemType::Point14:
        if (i != 0 || item.size != kPoint14Size) throw unsupported(item, "is misplaced or sized");
        break;
      case LazItemType::Rgb14:
        if (item.size != 6) throw unsupported(item, "is not of 6 bytes");
        followers.push_back({FollowerItem::Rgb, 6});
        break;
      case LazItemType::RgbNir14:
        if (item.size != 8) throw unsupported(item, "is not of 8 bytes");
        followers.push_back({FollowerItem::Rgb, 6});
        followers.push_back({FollowerItem::Nir, 2});
        break;
      case LazItemType::Byte14:
        if (item.size == 0) throw unsupported(item, "has no bytes");
        followers.push_back({FollowerItem::Bytes, item.size});
        break;
      default:
        throw unsupported(item, "is not supported");
    }
  }
  return followers;
}

std::size_t layerCount(const FollowerItem& f) { return f.kind == FollowerItem::Bytes ? f.size : 1; }

void appendU32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

// --- encoder ---

class LayeredChunkEncoder final : public LazChunkEncoder {
 public:
  explicit LayeredChunkEncoder(const std::vector<LazItem>& items) {
    for (const FollowerItem& f : layeredFollowers(items)) {
      if (f.kind == FollowerItem::Rgb) followers_.push_back(makeLayeredRgbEncoder());
      if (f.kind == FollowerItem::Nir) followers_.push_back(makeLayeredNirEncoder());
      if (f.kind == FollowerItem::Bytes) followers_.push_back(makeLayeredBytesEncoder(f.size));
      record_size_ += f.size;
    }
  }

  void add(const std::uint8_t* record) override {
    if (count_ == std::numeric_limits<std::uint32_t>::max())
      throw Error("LAZ layered compressor: more than 2^32 - 1 points in a chunk");
    const bool first = count_++ == 0;
    if (first) first_record_.assign(record, record + record_size_);
    // POINT14 picks the context the other parts code the point in.
    const std::uint32_t context = first ? point_.start(record) : point_.encode(record);
    const std::uint8_t* at = record + kPoint14Size;
    for (auto& follower : followers_) {
      if (first)
        follower->start(at, context);
      else
        follower->encode(at, context);
      at += follower->size();
    }
  }

  // A chunk without points has no bytes (LASzip never writes one).
  std::vector<std::uint8_t> finish() override {
    if (count_ == 0) return {};
    std::vector<std::vector<std::uint8_t>> layers;
    point_.finish(layers);
    for (auto& follower : followers_) follower->finish(layers);

    std::vector<std::uint8_t> chunk = std::move(first_record_);
    appendU32(chunk, count_);
    for (const auto& layer : layers) {
      if (layer.size() > std::numeric_limits<std::uint32_t>::max())
        throw Error("LAZ layered compressor: a layer of over 4 GiB");
      appendU32(chunk, static_cast<std::uint32_t>(layer.size()));
    }
    for (const auto& layer : layers) chunk.insert(chunk.end(), layer.begin(), layer.end());
    return chunk;
  }

 private:
  LayeredPoint14Encoder point_;
  std::vector<std::unique_ptr<LayeredFollowerEncoder>> followers_;
  std::size_t record_size_ = kPoint14Size;
  std::vector<std::uint8_t> first_record_;
  std::uint32_t count_ = 0;
};

// --- decoder ---

class LayeredChunkDecoder final : public LazChunkDecoder {
 public:
  LayeredChunkDecoder(const std::vector<LazItem>& items, const std::uint8_t* begin,
                      const std::uint8_t* end, std::uint32_t points) {
    const std::vector<FollowerItem> followers = layeredFollowers(items);
    std::size_t layers = LayeredPoint14Decoder::kLayers;
    for (const FollowerItem& f : followers) {
      record_size_ += f.size;
      layers += layerCount(f);
    }
    readLayout(begin, end, points, layers);

    point_ = std::make_unique<LayeredPoint14Decoder>(ranges_.data());
    const LazLayerRange* next = ranges_.data() + LayeredPoint14Decoder::kLayers;
    for (const FollowerItem& f : followers) {
      if (f.kind == FollowerItem::Rgb) followers_.push_back(makeLayeredRgbDecoder(next));
      if (f.kind == FollowerItem::Nir) followers_.push_back(makeLayeredNirDecoder(next));
      if (f.kind == FollowerItem::Bytes)
        followers_.push_back(makeLayeredBytesDecoder(f.size, next));
      next += layerCount(f);
    }
  }

  void next(std::uint8_t* record) override {
    if (delivered_ == count_)
      throw Error("LAZ chunk decoder: all " + std::to_string(count_) + " points were read");
    const bool first = delivered_++ == 0;
    std::uint32_t context;
    if (first) {
      std::memcpy(record, first_record_, record_size_);
      context = point_->start(record);
    } else {
      context = point_->decode(record);
    }
    std::uint8_t* at = record + kPoint14Size;
    for (auto& follower : followers_) {
      if (first)
        follower->start(at, context);
      else
        follower->decode(at, context);
      at += follower->size();
    }
    if (!first) checkOverrun();
  }

 private:
  // The first record, the count and the layers' ranges; Error when they do not fit the bytes.
  void readLayout(const std::uint8_t* begin, const std::uint8_t* end, std::uint32_t points,
                  std::size_t layers) {
    const std::size_t available = begin && end > begin ? static_cast<std::size_t>(end - begin) : 0;
    const std::size_t header = record_size_ + 4 + 4 * layers;
    if (available < header)
      throw corrupt(std::to_string(available) + " bytes, short of its " + std::to_string(header) +
                    "-byte header");
    first_record_ = begin;
    count_ = loadLe<std::uint32_t>(begin + record_size_);
    if (count_ != points)
      throw corrupt("it says " + std::to_string(count_) + " points, the chunk table " +
                    std::to_string(points));
    if (count_ == 0) throw corrupt("no points");

    const std::uint8_t* sizes = begin + record_size_ + 4;
    const std::uint8_t* at = begin + header;
    ranges_.resize(layers);
    for (std::size_t l = 0; l < layers; ++l) {
      const std::uint32_t size = loadLe<std::uint32_t>(sizes + 4 * l);
      if (size > static_cast<std::size_t>(end - at))
        throw corrupt("layer " + std::to_string(l) + " of " + std::to_string(size) +
                      " bytes runs past the chunk's end");
      ranges_[l] = {at, at + size};
      at += size;
    }
  }

  void checkOverrun() const {
    std::size_t most = point_->overrun();
    for (const auto& follower : followers_) most = std::max(most, follower->overrun());
    if (most > kMaxOverrun)
      throw corrupt("a layer ends " + std::to_string(most) + " bytes too soon (point " +
                    std::to_string(delivered_) + " of " + std::to_string(count_) + ")");
  }

  std::size_t record_size_ = kPoint14Size;
  const std::uint8_t* first_record_ = nullptr;
  std::uint32_t count_ = 0;
  std::uint32_t delivered_ = 0;
  std::vector<LazLayerRange> ranges_;
  std::unique_ptr<LayeredPoint14Decoder> point_;
  std::vector<std::unique_ptr<LayeredFollowerDecoder>> followers_;
};

}  // namespace

std::unique_ptr<LazChunkEncoder> makeLayeredChunkEncoder(const std::vector<LazItem>& items) {
  return std::make_unique<LayeredChunkEncoder>(items);
}

std::unique_ptr<LazChunkDecoder> makeLayeredChunkDecoder(const std::vector<LazItem>& items,
                                                         const std::uint8_t* begin,
                                                         const std::uint8_t* end,
                                                         std::uint32_t points) {
  return std::make_unique<LayeredChunkDecoder>(items, begin, end, points);
}

}  // namespace aerial_lift
