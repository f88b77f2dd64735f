#pragma once
// `aerial_lift bench export`: a synthetic labelled city cloud streamed chunk by chunk (never held
// whole), converted ENU → UTM and written as LAS, LAZ, PLY and Draco; points/s of each stage (and
// of reading LAS and LAZ back), file sizes, LAZ's compression ratio and peak memory.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>

namespace aerial_lift {

struct ExportBenchmarkOptions {
  std::uint64_t points = 10'000'000;  // --points N
  std::size_t chunk_points = std::size_t{1} << 20;
  // Draco encodes a whole cloud in memory: its stage takes at most this many of the points.
  std::uint64_t draco_points = 10'000'000;  // --draco-points N
  // Where the files are written (each removed once measured); empty: the system's temp folder.
  std::filesystem::path folder;
  std::uint32_t seed = 1;
};

// The cloud: about 1 km² of a city around 22.5431 N 113.9366 E (UTM zone 49N) in ENU metres —
// gently rolling ground, blocks of box buildings (roofs and walls, one building id each), tree
// crowns, cars and some unlabelled clutter, with class colours and confidences — drawn chunk by
// chunk, the same points in every pass, each chunk in Z-order over 1 m cells as a survey's points
// come in spatial runs. Stages: enu_to_utm (CrsTransform, all threads), las, laz and ply (one
// pass: each chunk converted, then written by each; las and laz also read back whole, raw records,
// and laz's compression ratio against las), pipeline_las (a second pass through
// exportPoints, conversion and LAS writing together, as `export` runs), draco (last, over the first
// draco_points points, so that its whole-cloud memory shows apart). Drawing the points is timed
// apart (generate_points_per_second). The JSON holds per stage seconds, points_per_second, and for
// files bytes, bytes_per_point and peak_rss_mb (getrusage, the peak of the process so far), the
// peak before Draco (peak_rss_mb_streaming) and at the end, plus the load average and the threads
// used, since the figures depend on what else the machine runs.
nlohmann::json runExportBenchmark(const ExportBenchmarkOptions& options);

}  // namespace aerial_lift
