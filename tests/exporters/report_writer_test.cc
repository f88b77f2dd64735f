// writeReport: a self-contained page (nothing fetched) that headless Chromium renders: after its
// script ran, the DOM holds a table row and a map path per building, histograms, legend, metrics,
// and clicking a column header sorts the rows; the screenshot is a non-blank 1280 x 1600 image.
#include "aerial_lift/exporters/report_writer.h"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <regex>

#include "aerial_lift/core/atomic_file.h"
#include "aerial_lift/core/image_io.h"
#include "building_test_inventory.h"
#include "test_support.h"
#include "validator_tools.h"

namespace aerial_lift {
namespace {

using testing::shellQuote;
using testing::TempDir;

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// Headless Chromium with everything that could reach the network turned off.
testing::CommandResult chromium(const TempDir& profile, const std::string& arguments) {
  testing::requireTool("/usr/bin/chromium", "apt-get install chromium");
  return testing::runCommand(
      "timeout 90 /usr/bin/chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run "
      "--disable-background-networking --disable-component-update --disable-sync --hide-scrollbars "
      "--user-data-dir=" + shellQuote(profile.path().string()) + " " + arguments);
}

std::string dumpDom(const TempDir& profile, const std::filesystem::path& page) {
  const testing::CommandResult result =
      chromium(profile, "--dump-dom " + shellQuote("file://" + std::filesystem::absolute(page).string()));
  EXPECT_EQ(result.exit_code, 0) << result.err;
  return result.out;
}

BuildingExportContext shenzhenContext(const BuildingInventory& inventory, const Georeference& georeference) {
  return BuildingExportContext{inventory,
                               georeference,
                               utmCrs(49, true),
                               "run-7",
                               {{"psnr", 27.31}, {"miou", 0.812}, {"pq", {{"scene", 0.645}}},
                                {"footprint_iou", 0.9}, {"height_error_m", 0.42}},
                               "aerial_lift test"};
}

TEST(ReportWriter, SelfContainedPageRenderedByChromium) {
  const Georeference georeference = testing::shenzhenGeoreference();
  BuildingInventory inventory = testing::testInventory(georeference);
  inventory.skipped.push_back({"0503100000018600", 9, "9 building points inside, fewer than 10"});
  TempDir dir, profile;
  const auto page = dir / "report.html";
  writeReport(page, shenzhenContext(inventory, georeference));

  const std::string html = testing::readFile(page);
  EXPECT_EQ(count(html, "<link"), 0);
  EXPECT_EQ(count(html, " src="), 0);
  EXPECT_EQ(count(html, "url(http"), 0);
  EXPECT_EQ(count(html, "@import"), 0);
  EXPECT_EQ(count(html, "https://"), 0);

  const std::string dom = dumpDom(profile, page);
  EXPECT_EQ(count(dom, "<tr data-building-id="), 3) << dom.substr(0, 2000);
  for (const char* id : {"1", "2", "3"}) {
    EXPECT_EQ(count(dom, std::string("<tr data-building-id=\"") + id + "\""), 1) << id;
    EXPECT_TRUE(std::regex_search(dom, std::regex(std::string("<path class=\"footprint\" d=\"M[^\"]+Z\"[^>]*data-building-id=\"") + id + "\"")))
        << id;
  }
  EXPECT_EQ(count(dom, "class=\"footprint\""), 3);
  EXPECT_EQ(count(dom, "<svg id=\"footprint-map\""), 1);
  EXPECT_EQ(count(dom, "<svg id=\"height-legend\""), 1);
  EXPECT_EQ(count(dom, "class=\"histogram\""), 2);
  EXPECT_EQ(count(dom, "<th data-column="), 18);
  // Official footprints that gave no building are listed with why.
  EXPECT_EQ(count(dom, "<tr data-footprint-id=\"0503100000018600\""), 1);
  EXPECT_NE(dom.find("9 building points inside, fewer than 10"), std::string::npos);
  EXPECT_NE(dom.find(">miou<"), std::string::npos);
  EXPECT_NE(dom.find(">0.8120<"), std::string::npos);
  EXPECT_NE(dom.find(">pq.scene<"), std::string::npos);
  EXPECT_NE(dom.find("EPSG:32649"), std::string::npos);
  // The L's two rings (outer and courtyard) are in one path.
  std::smatch path;
  ASSERT_TRUE(std::regex_search(dom, path, std::regex("<path class=\"footprint\" d=\"([^\"]+)\"[^>]*data-building-id=\"2\"")));
  EXPECT_EQ(count(path[1].str(), "M"), 2);

  // Click the height header once (ascending), then again (descending); record the row order.
  std::string clicked = html;
  const std::string probe =
      "<script>const th = document.querySelector('th[data-column=\"height\"]');"
      "const order = () => [...document.querySelectorAll('#inventory-table tbody tr')]"
      ".map((r) => r.dataset.buildingId).join(',');"
      "th.click(); document.body.dataset.ascending = order();"
      "th.click(); document.body.dataset.descending = order();</script></body>";
  clicked.replace(clicked.rfind("</body>"), 7, probe);
  writeTextFileAtomically(dir / "clicked.html", clicked);
  const std::string sorted = dumpDom(profile, dir / "clicked.html");
  EXPECT_NE(sorted.find("data-ascending=\"3,1,2\""), std::string::npos) << sorted.substr(0, 400);
  EXPECT_NE(sorted.find("data-descending=\"2,1,3\""), std::string::npos);

  const auto screenshot = dir / "report.png";
  const testing::CommandResult shot =
      chromium(profile, "--screenshot=" + shellQuote(screenshot.string()) + " --window-size=1280,1600 " +
                            shellQuote("file://" + std::filesystem::absolute(page).string()));
  ASSERT_EQ(shot.exit_code, 0) << shot.err;
  const cv::Mat3b image = readRgbImage(screenshot);
  EXPECT_EQ(image.cols, 1280);
  EXPECT_EQ(image.rows, 1600);
  cv::Scalar mean, deviation;
  cv::meanStdDev(image, mean, deviation);
  EXPECT_GT(deviation[0] + deviation[1] + deviation[2], 30.0) << "blank screenshot";
  // Viridis' yellow end (the tallest building, the L) is on the map.
  int yellow = 0;
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x) {
      const cv::Vec3b& p = image(y, x);
      yellow += p[0] > 230 && p[1] > 210 && p[2] < 80;
    }
  EXPECT_GT(yellow, 500);
}

TEST(ReportWriter, EmptyInventorySaysSo) {
  const Georeference georeference = testing::shenzhenGeoreference();
  const BuildingInventory empty;
  TempDir dir, profile;
  const auto page = dir / "empty.html";
  writeReport(page, BuildingExportContext{empty, georeference, utmCrs(49, true), "", {}, ""});
  const std::string dom = dumpDom(profile, page);
  EXPECT_EQ(count(dom, "<tr data-building-id="), 0);
  EXPECT_GE(count(dom, "No buildings."), 2);
  EXPECT_NE(dom.find("id=\"metrics-card\" hidden"), std::string::npos);
}

}  // namespace
}  // namespace aerial_lift
