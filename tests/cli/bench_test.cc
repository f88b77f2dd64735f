// `bench train` on the tiny synthetic city, a few iterations: the reference and the default field,
// the configuration overrides taking effect, the test-PSNR curve, and a missing --config file;
// `bench export` on a small streamed city. (They check the benchmarks run and report; the figures
// themselves are not tested.)

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "test_support.h"

namespace aerial_lift {
namespace {
using testing::runAerialLift;

nlohmann::json benchTrain(const std::vector<std::string>& extra) {
  std::vector<std::string> arguments = {"--quiet",       "bench", "train", "--scene", testing::tinySyntheticScene(1).string(),
                                        "--iters",       "4",     "--eval-every", "2", "--json"};
  arguments.insert(arguments.end(), extra.begin(), extra.end());
  const testing::CommandResult result = runAerialLift(arguments);
  EXPECT_EQ(result.exit_code, 0) << result.err;
  return result.exit_code == 0 ? nlohmann::json::parse(result.out) : nlohmann::json::object();
}

TEST(BenchTrain, ReportsTheReferenceConfigurationsCurveAndPhases) {
  const nlohmann::json r = benchTrain({});
  ASSERT_FALSE(r.empty());
  EXPECT_EQ(r["configuration"], "reference");
  EXPECT_EQ(r["iterations"], 4);
  ASSERT_EQ(r["curve"].size(), 2u);
  for (const auto& point : r["curve"]) {
    EXPECT_TRUE(std::isfinite(point["test_psnr"].get<double>()));
    EXPECT_GT(point["test_psnr"].get<double>(), 5.0);
  }
  EXPECT_GT(r["phases"]["samples"].get<double>(), 30000.0) << "2^16 samples per batch by default";
}

TEST(BenchTrain, TakesTheDefaultFieldAndTrainConfigOverrides) {
  testing::TempDir dir;
  const auto config = dir / "config.json";
  std::ofstream(config) << R"({"geometry": {"training": {"samples_per_batch": 4096}}})";
  const nlohmann::json r = benchTrain({"--appearance-codes", "--config", config.string()});
  ASSERT_FALSE(r.empty());
  EXPECT_EQ(r["configuration"], "default (appearance codes)");
  EXPECT_LT(r["phases"]["samples"].get<double>(), 16000.0) << "the batch follows samples_per_batch";
  EXPECT_TRUE(std::isfinite(r["final_test_psnr"].get<double>()));
}

TEST(BenchTrain, AMissingConfigFileIsAOneLineError) {
  const testing::CommandResult result =
      runAerialLift({"--quiet", "bench", "train", "--scene", testing::tinySyntheticScene(1).string(), "--config",
                     "/nonexistent/config.json"});
  EXPECT_NE(result.exit_code, 0);
  EXPECT_NE(result.err.find("/nonexistent/config.json"), std::string::npos) << result.err;
  EXPECT_EQ(testing::countLines(result.err), 1) << result.err;
}

TEST(BenchExport, StreamsTheCityThroughEveryWriterAndLeavesNoFiles) {
  testing::TempDir dir;
  const testing::CommandResult result =
      runAerialLift({"--quiet", "bench", "export", "--points", "20000", "--chunk", "3000", "--draco-points", "5000",
                     "--folder", dir.path().string(), "--json"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const nlohmann::json r = nlohmann::json::parse(result.out);
  EXPECT_EQ(r["points"], 20000);
  for (const char* stage : {"enu_to_utm", "las", "laz", "ply", "pipeline_las", "draco"})
    EXPECT_GT(r["stages"][stage]["points_per_second"].get<double>(), 0.0) << stage;
  for (const char* stage : {"las", "laz"}) EXPECT_EQ(r["stages"][stage]["read"]["points_per_second"] > 0, true) << stage;
  // LAZ: smaller than the LAS file by the ratio it reports.
  const double ratio = r["stages"]["laz"]["compression_ratio"].get<double>();
  EXPECT_GT(ratio, 1.5);
  EXPECT_NEAR(r["stages"]["las"]["bytes"].get<double>() / r["stages"]["laz"]["bytes"].get<double>(), ratio, 1e-9);
  // LAS 1.4 format 7 with the two extra bytes fields: 36 + 5 bytes a point, and the header and VLRs.
  const auto las_bytes = r["stages"]["las"]["bytes"].get<std::uint64_t>();
  EXPECT_GT(las_bytes, 41u * 20000u);
  EXPECT_LT(las_bytes, 41u * 20000u + 16384u);
  EXPECT_EQ(r["stages"]["las"]["bytes"], r["stages"]["pipeline_las"]["bytes"]);
  EXPECT_EQ(r["stages"]["draco"]["points"], 5000);
  EXPECT_LE(r["peak_rss_mb_streaming"].get<double>(), r["peak_rss_mb"].get<double>());
  EXPECT_TRUE(std::filesystem::is_empty(dir.path())) << "the benchmark's files are removed";
}

}  // namespace
}  // namespace aerial_lift
