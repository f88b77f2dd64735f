#include "aerial_lift/pointcloud/laz/laz_record_writer.h"

#include <tbb/parallel_for.h>

#include "aerial_lift/core/error.h"
#include "aerial_lift/pointcloud/las_format.h"
#include "aerial_lift/pointcloud/laz/chunk_codec.h"

namespace aerial_lift {
namespace {

// Whole chunks gathered before they are compressed side by side.
constexpr std::size_t kChunksInFlight = 8;

bool variableChunks(const LazParameters& parameters) {
  return parameters.chunk_size == LazParameters::kVariableChunkSize;
}

}  // namespace

LazRecordWriter::LazRecordWriter(std::ostream& out, const LazParameters& parameters)
    : out_(out), parameters_(parameters) {
  if (parameters_.chunk_size == 0) throw Error("LazRecordWriter: chunk size 0");
  for (const LazItem& item : parameters_.items) record_length_ += item.size;
  table_offset_position_ = static_cast<std::uint64_t>(out_.tellp());
  const std::int64_t placeholder = -1;
  out_.write(reinterpret_cast<const char*>(&placeholder), sizeof(placeholder));
}

void LazRecordWriter::write(const std::uint8_t* records, std::size_t count) {
  if (variableChunks(parameters_)) throw Error("LazRecordWriter::write: chunks of variable size are written whole");
  const std::size_t in_flight = kChunksInFlight * parameters_.chunk_size * record_length_;
  const std::uint8_t* end = records + count * record_length_;
  while (records < end) {
    const std::size_t take =
        std::min<std::size_t>(static_cast<std::size_t>(end - records), in_flight - pending_.size());
    pending_.insert(pending_.end(), records, records + take);
    records += take;
    if (pending_.size() == in_flight) compressPending();
  }
}

void LazRecordWriter::writeChunks(const std::vector<std::vector<std::uint8_t>>& chunks) {
  if (!variableChunks(parameters_))
    throw Error("LazRecordWriter::writeChunks: the chunk size is fixed");
  std::vector<const std::uint8_t*> begins, ends;
  for (const auto& chunk : chunks) {
    if (chunk.empty() || chunk.size() % record_length_ != 0)
      throw Error("LazRecordWriter::writeChunks: a chunk of " + std::to_string(chunk.size()) +
                  " bytes is not whole records of " + std::to_string(record_length_));
    begins.push_back(chunk.data());
    ends.push_back(chunk.data() + chunk.size());
  }
  compressAndAppend(begins, ends);
}

void LazRecordWriter::compressPending() {
  const std::size_t chunk_bytes = parameters_.chunk_size * record_length_;
  std::vector<const std::uint8_t*> begins, ends;
  for (std::size_t begin = 0; begin < pending_.size(); begin += chunk_bytes) {
    begins.push_back(pending_.data() + begin);
    ends.push_back(pending_.data() + std::min(pending_.size(), begin + chunk_bytes));
  }
  compressAndAppend(begins, ends);
  pending_.clear();
}

void LazRecordWriter::compressAndAppend(const std::vector<const std::uint8_t*>& begins,
                                        const std::vector<const std::uint8_t*>& ends) {
  std::vector<std::vector<std::uint8_t>> compressed(begins.size());
  tbb::parallel_for(std::size_t{0}, begins.size(), [&](std::size_t c) {
    auto encoder = makeLazChunkEncoder(parameters_);
    for (const std::uint8_t* at = begins[c]; at < ends[c]; at += record_length_) encoder->add(at);
    compressed[c] = encoder->finish();
  });
  for (std::size_t c = 0; c < begins.size(); ++c) {
    LazChunk chunk;
    chunk.offset = static_cast<std::uint64_t>(out_.tellp());
    chunk.bytes = compressed[c].size();
    chunk.points = static_cast<std::uint32_t>((ends[c] - begins[c]) / record_length_);
    chunk.first_point = written_points_;
    written_points_ += chunk.points;
    out_.write(reinterpret_cast<const char*>(compressed[c].data()),
               static_cast<std::streamsize>(compressed[c].size()));
    chunks_.push_back(chunk);
  }
}

void LazRecordWriter::finish() {
  if (!pending_.empty()) compressPending();
  const auto table_offset = static_cast<std::int64_t>(out_.tellp());
  const std::vector<std::uint8_t> table = encodeLazChunkTable(chunks_, variableChunks(parameters_));
  out_.write(reinterpret_cast<const char*>(table.data()), static_cast<std::streamsize>(table.size()));
  const std::streampos end = out_.tellp();
  out_.seekp(static_cast<std::streamoff>(table_offset_position_));
  out_.write(reinterpret_cast<const char*>(&table_offset), sizeof(table_offset));
  out_.seekp(end);
}

}  // namespace aerial_lift
