// Instance labels from a grouping output on the tiny city: ids are compared across the whole
// batch only where the grouping recorded them as the same in every view (plan grouping) or they
// are the true ids; a per-view grouping's ids stay local to their view.

#include "aerial_lift/field/label_sources.h"

#include <gtest/gtest.h>

#include "aerial_lift/core/image_io.h"
#include "aerial_lift/field/run.h"
#include "aerial_lift/scene/scene.h"
#include "test_support.h"

namespace aerial_lift {
namespace {

TEST(InstanceLabels, AreConsistentAcrossViewsWhereTheGroupingSaysSo) {
  const Scene scene = Scene::open(testing::tinySyntheticScene(1), {false});
  const testing::TempDir dir;
  aerial_lift::Run run = aerial_lift::Run::openOrCreate(dir / "run", scene, 1);
  const std::vector<const View*> views = scene.trainViews();
  for (const char* output : {"in_plan", "per_view"}) {
    std::filesystem::create_directories(run.labelsFolder(output));
    for (const View* view : views) {
      cv::Mat1w ids(view->height(), view->width(), static_cast<unsigned short>(3));
      writeImage(run.labelsFolder(output) / (view->stem + ".png"), ids);
    }
    run.stage(std::string("group:") + output) = {{"status", "done"}, {"consistent_ids", std::string(output) == "in_plan"}};
  }
  const SemanticSource semantic = semanticSource(scene, run, "gt");
  const InstanceLabels plan = instanceLabels(scene, run, "in_plan", semantic, views);
  EXPECT_TRUE(plan.consistent_across_views);
  EXPECT_FALSE(instanceLabels(scene, run, "per_view", semantic, views).consistent_across_views);
  EXPECT_TRUE(instanceLabels(scene, run, "gt", semantic, views).consistent_across_views);
  EXPECT_FALSE(instanceLabels(scene, run, "sam", semantic, views).consistent_across_views);
  // The group ids are kept on building pixels only.
  ASSERT_EQ(plan.ids.size(), views.size());
  const cv::Mat1b classes = semantic(*views.front());
  for (int r = 0; r < classes.rows; ++r)
    for (int c = 0; c < classes.cols; ++c)
      ASSERT_EQ(plan.ids.front()(r, c), classes(r, c) == scene.classes().building() ? 3 : 0);
}

}  // namespace
}  // namespace aerial_lift
