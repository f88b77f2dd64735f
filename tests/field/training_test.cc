// The training stages end to end on the tiny synthetic scene: the loss goes down, checkpoints are
// atomic and a killed run resumes from its last checkpoint without repeating finished stages.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "aerial_lift/core/json_file.h"
#include "aerial_lift/field/checkpoint.h"
#include "aerial_lift/field/field_training.h"
#include "aerial_lift/field/geometry_trainer.h"
#include "aerial_lift/field/trained_fields.h"
#include "aerial_lift/scene/scene.h"
#include "test_support.h"

namespace aerial_lift {
namespace {
namespace fs = std::filesystem;
using testing::runAerialLift;

// One tiny scene for the whole suite (each test gets its own run folders).
const fs::path& tinyScene() { return testing::tinySyntheticScene(2); }

// Iterations follow the scene's training pixels: the small preset's count for it and anything
// larger, proportionally fewer below it, never fewer than the floor.
TEST(Train, IterationsFollowTheScenesSize) {
  EXPECT_EQ(scaledIterations(kReferenceTrainingPixels, 6000, 600), 6000);
  EXPECT_EQ(scaledIterations(10 * kReferenceTrainingPixels, 6000, 600), 6000);
  EXPECT_EQ(scaledIterations(kReferenceTrainingPixels / 4, 6000, 600), 1500);
  EXPECT_EQ(scaledIterations(8 * 160 * 120, 6000, 600), 600);
  EXPECT_EQ(scaledIterations(8 * 160 * 120, 400, 600), 400);  // a floor above the count is the count
}

TEST(GeometryTraining, ColourLossDecreases) {
  const Scene scene = Scene::open(tinyScene(), {false});
  const SceneBox box = SceneBox::fromScene(scene);
  RadianceFieldConfig field_config;
  field_config.grid.log2_table_size = 16;
  RadianceField field(field_config, box, 3);
  GeometryTrainingConfig config;
  config.iterations = 80;
  config.samples_per_batch = 1 << 14;
  OccupancyGrid occupancy(config.occupancy, box.extent(), config.marching.min_step);
  const TrainingPixels pixels(scene, scene.trainViews(), {});
  GeometryTrainer trainer(pixels, box, field, occupancy, config, 3);
  double first = 0, last = 0;
  for (int i = 0; i < config.iterations; ++i) {
    const StepStatistics s = trainer.step();
    if (i < 5) first += s.colour_mse / 5;
    if (i >= config.iterations - 5) last += s.colour_mse / 5;
    ASSERT_GT(s.samples, 0u);
  }
  EXPECT_LT(last, 0.6 * first) << "colour MSE " << first << " -> " << last;
}

TEST(Train, KilledRunResumesFromItsLastCheckpointAndNeverRepeatsAStage) {
  testing::TempDir dir;
  const fs::path run = dir / "run";
  const fs::path scene = tinyScene();  // generated here, not in the child
  const std::string binary = std::getenv("AERIAL_LIFT_BIN");
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    freopen("/dev/null", "w", stderr);
    execl(binary.c_str(), binary.c_str(), "train", scene.c_str(), "--run", run.c_str(), "--stage", "geometry",
          "--iters", "120", "--checkpoint-every", "5", static_cast<char*>(nullptr));
    _exit(127);
  }
  // Kill -9 once a checkpoint exists.
  const fs::path checkpoint = run / "checkpoints" / "geometry.ckpt";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!fs::exists(checkpoint) && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(fs::exists(checkpoint)) << "no checkpoint was written";
  const int saved = Checkpoint::read(checkpoint).meta().at("iteration").get<int>();
  EXPECT_GT(saved, 0);
  EXPECT_LT(saved, 120);
  EXPECT_EQ(readJsonFile(run / "run.json")["stages"]["geometry"]["status"], "running");

  // Resuming finishes the stage from there (fewer iterations left to run).
  const auto resumed = runAerialLift({"train", tinyScene().string(), "--run", run.string(), "--stage", "geometry",
                                      "--checkpoint-every", "100"});
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("resuming from iteration " + std::to_string(saved)), std::string::npos) << resumed.err;
  EXPECT_EQ(Checkpoint::read(checkpoint).meta().at("iteration").get<int>(), 120);
  EXPECT_EQ(readJsonFile(run / "run.json")["stages"]["geometry"]["status"], "done");

  // A finished stage is not trained again.
  const auto mtime = fs::last_write_time(checkpoint);
  const auto again = runAerialLift({"train", tinyScene().string(), "--run", run.string(), "--stage", "geometry"});
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.err.find("already done"), std::string::npos) << again.err;
  EXPECT_EQ(fs::last_write_time(checkpoint), mtime);
  EXPECT_NO_THROW(TrainedFields::load(Run::open(run)));
}

// A stage keeps the inputs it was trained on: other ones are refused with the option named (not
// "already done" with the old field), and left out they are the run's.
TEST(Train, AStageAskedForOtherInputsIsRefusedNamingTheOption) {
  testing::TempDir dir;
  const std::string run = (dir / "run").string(), scene = tinyScene().string();
  ASSERT_EQ(runAerialLift({"--quiet", "train", scene, "--run", run, "--stage", "geometry", "--iters", "20"}).exit_code, 0);
  const auto semantic = runAerialLift({"--quiet", "train", scene, "--run", run, "--stage", "semantic", "--iters", "10",
                                       "--semantic-labels", "raw"});
  ASSERT_EQ(semantic.exit_code, 0) << semantic.err;
  const std::string before = testing::readFile(dir / "run" / "run.json");

  const auto fused = runAerialLift({"train", scene, "--run", run, "--stage", "semantic", "--semantic-labels", "fused"});
  EXPECT_EQ(fused.exit_code, 1);
  EXPECT_EQ(testing::countLines(fused.err), 1) << fused.err;
  EXPECT_NE(fused.err.find("run.json: the semantic stage was trained with --semantic-labels raw, not fused"), std::string::npos)
      << fused.err;
  EXPECT_NE(fused.err.find("--geometry-from"), std::string::npos);
  EXPECT_EQ(testing::readFile(dir / "run" / "run.json"), before);

  const auto no_prior = runAerialLift({"train", scene, "--run", run, "--stage", "geometry", "--no-depth-prior"});
  EXPECT_EQ(no_prior.exit_code, 1);
  EXPECT_NE(no_prior.err.find("the geometry stage was trained with the depth prior (--no-depth-prior) on, not off"),
            std::string::npos) << no_prior.err;

  // Without the option the stage keeps its own labels: done.
  const auto again = runAerialLift({"train", scene, "--run", run, "--stage", "semantic"});
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.err.find("already done"), std::string::npos) << again.err;
}

// The query compares a linear-assignment output on its slot probabilities, so the prototypes must
// be mean probabilities too — also when the ids are consistent across views (true ids, ground-plan
// groups), where each id is its own prototype (they were once mean logits there).
TEST(Train, LinearAssignmentPrototypesAreSlotProbabilitiesForConsistentIds) {
  testing::TempDir dir;
  const std::string run = (dir / "run").string(), scene = tinyScene().string();
  ASSERT_EQ(runAerialLift({"--quiet", "train", scene, "--run", run, "--stage", "geometry", "--iters", "20"}).exit_code, 0);
  const auto instance = runAerialLift({"--quiet", "train", scene, "--run", run, "--stage", "instance", "--iters", "20",
                                       "--instance-method", "assignment", "--instance-labels", "gt",
                                       "--cluster-min-size", "5", "--cluster-samples", "4000"});
  ASSERT_EQ(instance.exit_code, 0) << instance.err;
  const nlohmann::json prototypes = Checkpoint::read(dir / "run" / "checkpoints" / "instance.ckpt").meta().at("prototypes");
  ASSERT_GT(prototypes.size(), 0u);
  for (const nlohmann::json& prototype : prototypes) {
    const std::vector<float> centroid = prototype.at("centroid").get<std::vector<float>>();
    ASSERT_EQ(centroid.size(), 128u);
    double sum = 0;
    for (float p : centroid) {
      ASSERT_GE(p, 0.0f);
      sum += p;
    }
    EXPECT_NEAR(sum, 1.0, 1e-4);
  }
}

}  // namespace
}  // namespace aerial_lift
