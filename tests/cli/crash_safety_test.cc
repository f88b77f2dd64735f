// kill -9 at random moments through the whole chain: `demo --preset tiny` on one thread (where
// training is deterministic), killed and started again until it finishes. After every kill each
// file under its final name is whole; the finished run's figures (eval.json), inventory, labelled
// points and exports equal those of a run never killed, and no temporary is left anywhere.
// AERIAL_LIFT_KILLS (default 3) is how many kills, AERIAL_LIFT_KILL_SEED (default 1) draws their
// moments; scripts/kill_campaign.sh runs the long campaign.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fcntl.h>
#include <iostream>
#include <map>
#include <random>
#include <thread>

#include "aerial_lift/core/json_file.h"
#include "test_support.h"
#include "whole_files.h"

namespace aerial_lift {
namespace {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

int environmentNumber(const char* name, int fallback) {
  const char* value = std::getenv(name);
  return value && *value ? std::atoi(value) : fallback;
}

std::vector<std::string> demoArguments(const fs::path& out) {
  return {"--threads", "1", "demo", "--preset", "tiny", "--seed", "4", "--iters", "60", "--time-budget", "0",
          "--checkpoint-every", "10", "--out", out.string()};
}

struct Attempt {
  bool killed = false;
  int exit_code = -1;
  double seconds = 0;
  std::string stage;  // the last stage its progress named
};

// The stage of the last "[stage]" progress line in `log`.
std::string lastStage(const fs::path& log) {
  const std::string text = testing::readFile(log);
  const std::size_t open = text.rfind('[');
  const std::size_t close = open == std::string::npos ? open : text.find(']', open);
  return close == std::string::npos ? "start" : text.substr(open + 1, close - open - 1);
}

// Runs aerial_lift with `arguments`, killing it (SIGKILL) after `limit` seconds if it still runs.
Attempt runKilledAfter(const std::vector<std::string>& arguments, double limit, const fs::path& log) {
  const std::string binary = std::getenv("AERIAL_LIFT_BIN");
  std::vector<std::string> argv_strings = {binary};
  argv_strings.insert(argv_strings.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (std::string& argument : argv_strings) argv.push_back(argument.data());
  argv.push_back(nullptr);
  const auto start = Clock::now();
  const pid_t child = fork();
  if (child == 0) {
    const int out = open("/dev/null", O_WRONLY), err = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(out, 1);
    dup2(err, 2);
    execv(binary.c_str(), argv.data());
    _exit(127);
  }
  Attempt attempt;
  int status = 0;
  while (waitpid(child, &status, WNOHANG) == 0) {
    if (std::chrono::duration<double>(Clock::now() - start).count() >= limit) {
      kill(child, SIGKILL);
      waitpid(child, &status, 0);
      attempt.killed = WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  attempt.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  attempt.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  attempt.stage = lastStage(log);
  return attempt;
}

// eval.json without the paths of the run (which differ between the two folders).
nlohmann::json figures(const fs::path& demo) {
  nlohmann::json eval = readJsonFile(demo / "run" / "eval.json");
  eval.erase("scene");
  eval.erase("run");
  return eval;
}

TEST(CrashSafety, KilledAtRandomMomentsTheDemoFinishesWithTheFiguresOfAnUnkilledRun) {
  const int kills_wanted = environmentNumber("AERIAL_LIFT_KILLS", 3);
  std::mt19937 random(environmentNumber("AERIAL_LIFT_KILL_SEED", 1));
  testing::TempDir dir;

  const Attempt reference = runKilledAfter(demoArguments(dir / "reference"), 1e9, dir / "reference.log");
  ASSERT_EQ(reference.exit_code, 0) << testing::readFile(dir / "reference.log");
  std::uniform_real_distribution<double> moment(0.0, reference.seconds);

  std::map<std::string, int> kills_by_stage;
  int kills = 0, attempts = 0, rounds = 0;
  while (kills < kills_wanted) {
    const fs::path demo = dir / ("killed_" + std::to_string(++rounds));
    for (;;) {
      ASSERT_LT(++attempts, 10 * kills_wanted + 20) << "the killed demo makes no progress";
      const Attempt attempt = runKilledAfter(demoArguments(demo), moment(random), dir / "attempt.log");
      if (!attempt.killed) {
        ASSERT_EQ(attempt.exit_code, 0) << testing::readFile(dir / "attempt.log");
        break;
      }
      ++kills;
      ++kills_by_stage[attempt.stage];
      std::cout << "kill " << kills << " after " << attempt.seconds << " s in [" << attempt.stage << "]\n";
      if (fs::exists(demo)) {
        ASSERT_EQ(testing::problemsWithOutputs(demo, true), std::vector<std::string>{})
            << "after kill " << kills << " in [" << attempt.stage << "]";
      }
    }
    EXPECT_EQ(testing::problemsWithOutputs(demo), std::vector<std::string>{}) << demo;
    EXPECT_EQ(figures(demo), figures(dir / "reference")) << demo;
    for (const char* file : {"run/buildings/inventory.json", "run/points/labelled.ply", "export/points.las",
                             "export/buildings.city.json", "export/buildings.csv"})
      EXPECT_EQ(testing::readFile(demo / file), testing::readFile(dir / "reference" / file)) << demo / file;
  }
  std::cout << kills << " kills in " << rounds << " killed demos (" << reference.seconds << " s unkilled):";
  for (const auto& [stage, count] : kills_by_stage) std::cout << " [" << stage << "] " << count;
  std::cout << "\n";
}

}  // namespace
}  // namespace aerial_lift
