// A survey in blocks end to end on the tiny city (few iterations; one thread per process, so that
// runs are identical to the bit): `process --block-size` trains, labels and joins 2 x 2 blocks; the
// same survey on `mpirun -np 2` (both ranks working) and as per-block commands followed by the join
// gives the same labelled cloud; a one-block plan gives the whole-scene run's cloud; a re-run does
// no finished block again; a block that does not exist is a one-line error; failed blocks are named
// in one line, shown as failed, and a re-run keeps what they had finished.

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>

#include "aerial_lift/core/json_file.h"
#include "test_support.h"

namespace aerial_lift {
namespace {
namespace fs = std::filesystem;

const std::vector<std::string> kTraining = {"--iters", "20"};

std::vector<std::string> processArguments(const fs::path& run, const std::vector<std::string>& extra) {
  std::vector<std::string> arguments = {"--quiet", "--threads", "1", "process", testing::tinySyntheticScene(2).string(),
                                        "--run", run.string()};
  arguments.insert(arguments.end(), kTraining.begin(), kTraining.end());
  arguments.insert(arguments.end(), extra.begin(), extra.end());
  return arguments;
}

testing::CommandResult process(const fs::path& run, const std::vector<std::string>& extra) {
  return testing::runAerialLift(processArguments(run, extra));
}

std::string labelledCloud(const fs::path& run) { return testing::readFile(run / "points" / "labelled.ply"); }

TEST(BlocksProcess, MpiRanksAndPerBlockCommandsGiveTheOneProcessResult) {
  testing::TempDir dir;
  // One process, every block in turn.
  const testing::CommandResult one = process(dir / "one", {"--out", (dir / "one_out").string(), "--block-size", "230"});
  ASSERT_EQ(one.exit_code, 0) << one.err;
  const nlohmann::json report = readJsonFile(dir / "one_out" / "process.json");
  ASSERT_EQ(report["blocks"]["per_block"].size(), 4u);
  const nlohmann::json run = readJsonFile(dir / "one" / "run.json");
  EXPECT_EQ(run["stages"]["query"]["blocks"], 4);
  EXPECT_GT(run["stages"]["query"]["labelled"].get<int>(), 0);
  EXPECT_TRUE(fs::exists(dir / "one_out" / "buildings.gpkg"));
  const std::string cloud = labelledCloud(dir / "one");
  const testing::CommandResult eval =
      testing::runAerialLift({"--quiet", "eval", testing::tinySyntheticScene(2).string(), "--run", (dir / "one").string(), "--json"});
  ASSERT_EQ(eval.exit_code, 0) << eval.err;
  const nlohmann::json seams = nlohmann::json::parse(eval.out)["points"]["seams"];
  EXPECT_GT(seams["true_buildings_across_seams"].get<int>() + seams["true_buildings_elsewhere"].get<int>(), 0) << seams.dump();

  // The same on two MPI ranks.
  std::string mpirun = "mpirun --allow-run-as-root --oversubscribe -np 2 " + testing::shellQuote(std::getenv("AERIAL_LIFT_BIN"));
  for (const std::string& a : processArguments(dir / "mpi", {"--out", (dir / "mpi_out").string(), "--block-size", "230"}))
    mpirun += " " + testing::shellQuote(a);
  const testing::CommandResult mpi = testing::runCommand(mpirun);
  ASSERT_EQ(mpi.exit_code, 0) << mpi.err;
  std::set<int> ranks;
  const nlohmann::json mpi_report = readJsonFile(dir / "mpi_out" / "process.json");
  for (const auto& block : mpi_report["blocks"]["per_block"]) ranks.insert(block["rank"].get<int>());
  EXPECT_EQ(ranks, (std::set<int>{0, 1})) << "both ranks worked on blocks";
  EXPECT_EQ(labelledCloud(dir / "mpi"), cloud) << "the MPI run equals the one-process run";

  // A scheduler's way: the plan, blocks as separate commands in any order, then the join (which
  // also does the block no command did).
  ASSERT_EQ(testing::runAerialLift({"--quiet", "blocks", testing::tinySyntheticScene(2).string(), "--run",
                                    (dir / "jobs").string(), "--block-size", "230"}).exit_code, 0);
  for (const std::string block : {"3", "0", "1"}) {
    const testing::CommandResult job = process(dir / "jobs", {"--block", block});
    ASSERT_EQ(job.exit_code, 0) << job.err;
  }
  EXPECT_FALSE(fs::exists(dir / "jobs" / "points" / "labelled.ply")) << "--block does not join";
  const testing::CommandResult join = testing::runAerialLift(
      {"--threads", "1", "process", testing::tinySyntheticScene(2).string(), "--run", (dir / "jobs").string(), "--out",
       (dir / "jobs_out").string(), "--iters", "20"});
  ASSERT_EQ(join.exit_code, 0) << join.err;
  for (const std::string block : {"0", "1", "3"})
    EXPECT_NE(join.err.find("block " + block + ": already done"), std::string::npos) << join.err;
  EXPECT_NE(join.err.find("[block 2] on rank 0"), std::string::npos) << join.err;
  EXPECT_EQ(labelledCloud(dir / "jobs"), cloud) << "the per-block commands equal the one-process run";

  const testing::CommandResult missing = process(dir / "jobs", {"--block", "4"});
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_EQ(testing::countLines(missing.err), 1) << missing.err;
  EXPECT_NE(missing.err.find("has no block 4"), std::string::npos) << missing.err;
}

TEST(BlocksProcess, OneBlockIsTheWholeSceneRun) {
  testing::TempDir dir;
  const testing::CommandResult whole = process(dir / "whole", {"--out", (dir / "whole_out").string()});
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  const testing::CommandResult block = process(dir / "block", {"--out", (dir / "block_out").string(), "--block-size", "0"});
  ASSERT_EQ(block.exit_code, 0) << block.err;
  EXPECT_EQ(readJsonFile(dir / "block_out" / "process.json")["blocks"]["per_block"].size(), 1u);
  EXPECT_EQ(labelledCloud(dir / "block"), labelledCloud(dir / "whole"));
  for (const char* run : {"whole", "block"})
    EXPECT_FALSE(fs::exists(dir / run / "points" / "labelled.unclean.ply")) << run << ": the query's scratch file is left";
}

TEST(BlocksProcess, FailedBlocksAreNamedAndTheReRunKeepsTheirFinishedStages) {
  testing::TempDir dir;
  const testing::CommandResult failed =
      process(dir / "run", {"--out", (dir / "out").string(), "--block-size", "230", "--segmenter", "false {in} {out}"});
  EXPECT_EQ(failed.exit_code, 1);
  EXPECT_EQ(testing::countLines(failed.err), 1) << failed.err;
  EXPECT_NE(failed.err.find("4 of 4 blocks failed (block 0: "), std::string::npos) << failed.err;
  EXPECT_FALSE(fs::exists(dir / "run" / "points" / "labelled.ply"));
  const testing::CommandResult shown =
      testing::runAerialLift({"blocks", testing::tinySyntheticScene(2).string(), "--run", (dir / "run").string()});
  ASSERT_EQ(shown.exit_code, 0) << shown.err;
  EXPECT_NE(shown.out.find("failed: "), std::string::npos) << shown.out;

  // Without the failing segmenter the blocks keep their geometry and finish.
  const testing::CommandResult again = testing::runAerialLift(
      {"--threads", "1", "process", testing::tinySyntheticScene(2).string(), "--run", (dir / "run").string(), "--out",
       (dir / "out").string(), "--iters", "20"});
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.err.find("failed: "), std::string::npos) << "each block says how it was left: " << again.err;
  EXPECT_NE(again.err.find("train geometry: already done"), std::string::npos) << again.err;
  EXPECT_TRUE(fs::exists(dir / "run" / "points" / "labelled.ply"));
}

}  // namespace
}  // namespace aerial_lift
