#include "aerial_lift/core/progress.h"

#include <gtest/gtest.h>

namespace aerial_lift {
namespace {

TEST(Progress, ReportsOnStderrWithRateAndEta) {
  Progress::setQuiet(false);
  ::testing::internal::CaptureStderr();
  {
    Progress progress("train", 100, "rays");
    for (int i = 0; i < 100; ++i) progress.advance();
    progress.setNote("psnr 20.0");
  }
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("[train]"), std::string::npos) << err;
  EXPECT_NE(err.find("done: 100 rays"), std::string::npos) << err;
  EXPECT_NE(err.find("rays/s"), std::string::npos) << err;
  EXPECT_NE(err.find("psnr 20.0"), std::string::npos) << err;
}

TEST(Progress, QuietSilencesEverything) {
  Progress::setQuiet(true);
  ::testing::internal::CaptureStderr();
  {
    Progress progress("train", 10);
    progress.advance(10);
    Progress::message("train", "hello");
  }
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
  Progress::setQuiet(false);
}

TEST(FormatDuration, PicksReadableUnits) {
  EXPECT_EQ(formatDuration(12.34), "12.3s");
  EXPECT_EQ(formatDuration(187), "3m07s");
  EXPECT_EQ(formatDuration(3720), "1h02m");
}

}  // namespace
}  // namespace aerial_lift
