#pragma once
// `aerial_lift bench export`: a synthetic labelled city cloud built in memory, converted ENU → UTM
// and written as LAS, PLY and Draco; points/s of each stage, file sizes and peak memory.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>

namespace aerial_lift {

struct ExportBenchmarkOptions {
  std::uint64_t points = 10'000'000;  // --points N
  std::size_t chunk_points = std::size_t{1} << 20;
  // Where the files are written (each removed once measured); empty: the system's temp folder.
  std::filesystem::path folder;
  std::uint32_t seed = 1;
};

// The cloud: about 1 km² of a city around 22.5431 N 113.9366 E (UTM zone 49N) in ENU metres —
// gently rolling ground, blocks of box buildings (roofs and walls, one building id each), tree
// crowns, cars and some unlabelled clutter, with class colours and confidences. Stages, in this
// order: enu_to_utm (CrsTransform, all threads), las, ply, pipeline_las (exportPoints from the ENU
// chunks: conversion and LAS writing together), draco (last, so that its memory peak shows alone).
// The JSON holds per stage seconds, points_per_second, and for files bytes, bytes_per_point and
// peak_rss_mb (getrusage, the peak of the process so far), plus the load average and the threads
// used, since the figures depend on what else the machine runs.
nlohmann::json runExportBenchmark(const ExportBenchmarkOptions& options);

}  // namespace aerial_lift
