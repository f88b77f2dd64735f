#include "aerial_lift/pointcloud/laz/laz_record_reader.h"

#include <algorithm>

#include <tbb/parallel_for.h>

#include "aerial_lift/core/binary_reader.h"
#include "aerial_lift/pointcloud/las_format.h"

namespace aerial_lift {
namespace {

constexpr std::uint64_t kTableHeaderSize = 8;  // version + chunk count
constexpr std::uint64_t kEntryBytes = 16;  // more than two coded 32-bit integers ever take

const LasVlr* lazVlr(const std::vector<LasVlr>& vlrs) {
  for (const LasVlr& vlr : vlrs)
    if (!vlr.extended && vlr.user_id == LazParameters::kUserId &&
        vlr.record_id == LazParameters::kRecordId)
      return &vlr;
  return nullptr;
}

}  // namespace

LazRecordReader::LazRecordReader(BinaryReader& reader, const LasHeader& header,
                                 const std::vector<LasVlr>& vlrs)
    : reader_(reader), record_length_(header.point_record_length) {
  const LasVlr* vlr = lazVlr(vlrs);
  if (!vlr)
    throw reader.error("the LAZ compression bit is set but there is no \"laszip encoded\" VLR");
  try {
    parameters_ = parseLazVlr(vlr->payload, header.point_format, header.point_record_length);
  } catch (const Error& e) {
    throw reader.error(e.what());
  }
  const std::uint64_t count = header.pointCount();
  if (count == 0) return;

  reader.seek(header.point_data_offset);
  auto table_offset = reader.read<std::int64_t>("LAZ chunk table offset");
  if (table_offset == -1) {
    // A writer that could not seek back put the offset at the end of the file.
    reader.seek(reader.size() - sizeof(std::int64_t));
    table_offset = reader.read<std::int64_t>("LAZ chunk table offset at the end of the file");
  }
  const std::uint64_t first_chunk = header.point_data_offset + sizeof(std::int64_t);
  if (table_offset < static_cast<std::int64_t>(first_chunk) ||
      static_cast<std::uint64_t>(table_offset) + kTableHeaderSize > reader.size())
    throw reader.error("LAZ chunk table offset " + std::to_string(table_offset) +
                       " lies outside the point data (" + std::to_string(first_chunk) + "-" +
                       std::to_string(reader.size()) + ")");
  reader.seek(static_cast<std::uint64_t>(table_offset));
  const auto version = reader.read<std::uint32_t>("LAZ chunk table version");
  const auto chunk_count = reader.read<std::uint32_t>("LAZ chunk table count");
  if (version != 0)
    throw reader.error("LAZ chunk table version " + std::to_string(version) + " (0 expected)");
  // An entry takes at most a few bytes; whatever follows the table (EVLRs) is never decoded.
  std::vector<std::uint8_t> entries(std::min<std::uint64_t>(
      reader.size() - reader.offset(), kTableHeaderSize + std::uint64_t{chunk_count} * kEntryBytes));
  reader.readBytes(entries.data(), entries.size(), "LAZ chunk table");
  const bool variable = parameters_.chunk_size == LazParameters::kVariableChunkSize;
  // The chunks end where the table starts.
  try {
    chunks_ = decodeLazChunkTable(entries.data(), entries.data() + entries.size(), chunk_count,
                                  variable, parameters_.chunk_size, count, first_chunk,
                                  static_cast<std::uint64_t>(table_offset));
  } catch (const Error& e) {
    throw reader.error(e.what());
  }
  next_point_ = count;  // no chunk started
}

void LazRecordReader::startChunk(std::size_t index) {
  const LazChunk& chunk = chunks_[index];
  chunk_bytes_.resize(chunk.bytes);
  reader_.seek(chunk.offset);
  reader_.readBytes(chunk_bytes_.data(), chunk_bytes_.size(), "LAZ chunk");
  decoder_ = makeLazChunkDecoder(parameters_, chunk_bytes_.data(),
                                 chunk_bytes_.data() + chunk_bytes_.size(), chunk.points);
  chunk_ = index;
  next_point_ = chunk.first_point;
}

void LazRecordReader::read(std::uint64_t first, std::size_t count, std::uint8_t* records) {
  if (count == 0) return;
  if (first != next_point_) {
    // Random access: the chunk holding `first`, decoded from its start.
    const auto holder = std::upper_bound(chunks_.begin(), chunks_.end(), first,
                                         [](std::uint64_t point, const LazChunk& chunk) {
                                           return point < chunk.first_point;
                                         });
    startChunk(static_cast<std::size_t>(holder - chunks_.begin()) - 1);
  }
  std::vector<std::uint8_t> skipped(record_length_);
  while (next_point_ < first) {
    decoder_->next(skipped.data());
    ++next_point_;
  }
  std::size_t done = 0;
  while (done < count) {
    const LazChunk& current = chunks_[chunk_];
    const std::uint64_t chunk_end = current.first_point + current.points;
    if (next_point_ < chunk_end) {
      const std::size_t n = static_cast<std::size_t>(std::min<std::uint64_t>(count - done, chunk_end - next_point_));
      decodeFromCurrent(n, records + done * record_length_);
      done += n;
      continue;
    }
    if (chunk_ + 1 == chunks_.size())
      throw reader_.error("LAZ: point " + std::to_string(next_point_) + " asked for, past the last chunk");
    // The whole chunks the request covers, side by side; the last, partly wanted one as a stream.
    std::size_t whole = 0;
    std::uint64_t points = 0;
    while (chunk_ + 1 + whole < chunks_.size() && points + chunks_[chunk_ + 1 + whole].points <= count - done) {
      points += chunks_[chunk_ + 1 + whole].points;
      ++whole;
    }
    if (whole >= 2) {
      decodeWholeChunks(chunk_ + 1, whole, records + done * record_length_);
      done += points;
      continue;
    }
    startChunk(chunk_ + 1);
  }
}

void LazRecordReader::decodeFromCurrent(std::size_t count, std::uint8_t* records) {
  for (std::size_t i = 0; i < count; ++i) {
    try {
      decoder_->next(records + i * record_length_);
    } catch (const Error& e) {
      throw reader_.error(std::string(e.what()) + " (chunk " + std::to_string(chunk_ + 1) + " of " +
                          std::to_string(chunks_.size()) + ", point " + std::to_string(next_point_) + ")");
    }
    ++next_point_;
  }
}

void LazRecordReader::decodeWholeChunks(std::size_t first, std::size_t count, std::uint8_t* records) {
  std::vector<std::vector<std::uint8_t>> bytes(count);
  std::vector<std::uint8_t*> outputs(count);
  std::uint8_t* out = records;
  for (std::size_t c = 0; c < count; ++c) {
    const LazChunk& chunk = chunks_[first + c];
    bytes[c].resize(chunk.bytes);
    reader_.seek(chunk.offset);
    reader_.readBytes(bytes[c].data(), bytes[c].size(), "LAZ chunk");
    outputs[c] = out;
    out += std::size_t{chunk.points} * record_length_;
  }
  std::vector<std::string> errors(count);
  tbb::parallel_for(std::size_t{0}, count, [&](std::size_t c) {
    const LazChunk& chunk = chunks_[first + c];
    try {
      auto decoder = makeLazChunkDecoder(parameters_, bytes[c].data(), bytes[c].data() + bytes[c].size(), chunk.points);
      for (std::uint32_t i = 0; i < chunk.points; ++i) decoder->next(outputs[c] + std::size_t{i} * record_length_);
    } catch (const Error& e) {
      errors[c] = std::string(e.what()) + " (chunk " + std::to_string(first + c + 1) + " of " +
                  std::to_string(chunks_.size()) + ")";
    }
  });
  for (const std::string& error : errors)
    if (!error.empty()) throw reader_.error(error);
  // Positioned after them, at the start of the next chunk.
  chunk_ = first + count - 1;
  next_point_ = chunks_[chunk_].first_point + chunks_[chunk_].points;
  decoder_.reset();
}

}  // namespace aerial_lift
