#pragma once
// `aerial_lift bench export --run RUN`: the query of a trained run's fields timed over a large
// cloud — the scene's dense points streamed again and again (each pass jittered by a few
// centimetres, so no two points are equal) up to the requested count.

#include <cstdint>
#include <filesystem>

#include <nlohmann/json.hpp>

namespace aerial_lift {

struct QueryBenchmarkOptions {
  std::filesystem::path run;  // semantic and instance stages done
  std::uint64_t points = 10'000'000;
};

// {"points", "seconds", "points_per_second", "labelled", "peak_rss_mb", "threads"}.
nlohmann::json runQueryBenchmark(const QueryBenchmarkOptions& options);

}  // namespace aerial_lift
