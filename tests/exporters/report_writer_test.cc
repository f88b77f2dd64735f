// writeReport: a self-contained page (nothing fetched) that headless Chromium renders: after its
// script ran, the DOM holds a table row and a map path per building, histograms, legend, the
// evaluation as tables whose cells all fit their text, grades and the survey edge in the summary,
// mesh links; clicking a column header sorts the rows and the quality toggle recolours the map; the
// screenshot is a non-blank 1280 x 1600 image, kept as build/test-artefacts/report.png.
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

// Figures laid out as eval.json lays them out, with long keys and one the tables do not know.
nlohmann::json evaluationFigures() {
  const auto semantic = [](double building, double car, double miou) {
    return nlohmann::json{{"accuracy", 93.4}, {"building_iou", building}, {"miou", miou},
                          {"class_iou", {{"building", building}, {"car", car}, {"ground", 90.4}, {"tree", 55.3}}}};
  };
  const auto pq = [](double value, int tp) {
    return nlohmann::json{{"pq", value}, {"sq", 81.1}, {"rq", 79.4}, {"true_positives", tp}, {"false_positives", 11},
                          {"false_negatives", 18}};
  };
  return {{"raw_labels", {{"semantic_test_views", semantic(76.2, 40.6, 62.7)}, {"sam_pq_test_views", pq(8.5, 41)}}},
          {"fused_labels", {{"semantic_test_views", semantic(91.7, 40.4, 69.4)}}},
          {"grouped_labels", {{"groups", pq(9.4, 34)}}},
          {"fields", {{"psnr", 27.31}, {"ssim", 0.898}, {"semantic", semantic(94.0, 48.7, 74.7)}, {"instance_pq", pq(64.4, 56)},
                      {"instance_pq_all_pixels", pq(64.4, 56)}, {"labelled_pixels_outside_box_pct", 0.0}}},
          {"points", {{"semantic", semantic(88.6, 50.6, 70.5)}, {"building_pq", pq(63.3, 76)},
                      {"seams", {{"split_building_ids", nlohmann::json::array({421, 426, 482})}}}}},
          {"buildings", {{"true_buildings_in_survey_area", 15}, {"true_buildings_present", 15}, {"matched", 13},
                         {"inventory_buildings", 18}, {"median_footprint_iou", 0.849}}},
          {"scene", "small1"}};
}

BuildingExportContext shenzhenContext(const BuildingInventory& inventory, const Georeference& georeference) {
  return BuildingExportContext{inventory, georeference, utmCrs(49, true), "run-7", evaluationFigures(), "aerial_lift test"};
}

// The survey area (around the box and the house, not the court) and the box's mesh beside the report.
BuildingInventory surveyedInventory(const Georeference& georeference) {
  BuildingInventory inventory = testing::testInventory(georeference);
  Polygon area;
  area.outer.points = {{-60, 0}, {30, 0}, {30, 30}, {-60, 30}};
  inventory.survey = {{area}, "photos", "survey", 4};
  return inventory;
}

TEST(ReportWriter, SelfContainedPageRenderedByChromium) {
  const Georeference georeference = testing::shenzhenGeoreference();
  BuildingInventory inventory = surveyedInventory(georeference);
  inventory.skipped.push_back({"0503100000018600", 9, "9 building points inside, fewer than 10"});
  TempDir dir, profile;
  const auto page = dir / "report.html";
  std::filesystem::create_directories(dir / "meshes");
  writeTextFileAtomically(dir / "meshes" / "building_1.obj", "o building_1\n");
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
  EXPECT_EQ(count(dom, "<th data-column="), 29);
  // The summary counts the grades and the buildings left out at the survey edge; the map draws the area.
  EXPECT_TRUE(std::regex_search(dom, std::regex("<div class=\"value\">1</div><div class=\"label\">Complete</div>")));
  EXPECT_TRUE(std::regex_search(dom, std::regex("<div class=\"value\">2</div><div class=\"label\">Partial</div>")));
  EXPECT_TRUE(std::regex_search(dom, std::regex("<div class=\"value\">4</div><div class=\"label\">Left out at the survey edge</div>")));
  EXPECT_EQ(count(dom, "<path class=\"survey-area\""), 1);
  // The box's id links to its mesh; the others have none beside the report.
  EXPECT_EQ(count(dom, "<a href=\"meshes/building_1.obj\""), 1);
  EXPECT_EQ(count(dom, "<a href=\"meshes/"), 1);
  // Official footprints that gave no building are listed with why.
  EXPECT_EQ(count(dom, "<tr data-footprint-id=\"0503100000018600\""), 1);
  EXPECT_NE(dom.find("9 building points inside, fewer than 10"), std::string::npos);
  // The evaluation as tables: IoU per class and mIoU per labelling, PQ with its parts; the figures
  // the tables do not show in the folded list; no cell's text overruns its box.
  EXPECT_NE(dom.find("<td class=\"label\">Fused labels (test views)</td><td class=\"\">91.7</td><td class=\"\">90.4</td>"
                     "<td class=\"\">55.3</td><td class=\"\">40.4</td><td class=\"\">69.4</td><td class=\"\">93.4</td>"),
            std::string::npos) << dom;
  EXPECT_NE(dom.find("<td class=\"label\">Dense points, buildings (3-D)</td><td class=\"\">63.3</td><td class=\"\">81.1</td>"
                     "<td class=\"\">79.4</td><td class=\"\">76</td><td class=\"\">11</td><td class=\"\">18</td>"),
            std::string::npos);
  EXPECT_NE(dom.find("<td class=\"label\">True buildings in the survey area</td><td class=\"\">15</td>"), std::string::npos);
  EXPECT_NE(dom.find("<td class=\"label\">points.seams.split_building_ids</td><td>421, 426, 482</td>"), std::string::npos);
  EXPECT_NE(dom.find("<td class=\"label\">fields.labelled_pixels_outside_box_pct</td>"), std::string::npos);
  EXPECT_EQ(dom.find("<td class=\"label\">fields.psnr</td>"), std::string::npos) << "shown in the field table";
  EXPECT_NE(dom.find("data-metrics-overflow=\"0\""), std::string::npos);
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

  // Colour by quality: the map's fills become the grades' colours and the legend names them.
  std::string by_quality = html;
  by_quality.replace(by_quality.rfind("</body>"), 7,
                     "<script>document.querySelector('button[data-colour-by=\"quality\"]').click();</script></body>");
  writeTextFileAtomically(dir / "quality.html", by_quality);
  const std::string coloured = dumpDom(profile, dir / "quality.html");
  EXPECT_TRUE(std::regex_search(coloured, std::regex("<path class=\"footprint\" d=\"[^\"]+\" fill=\"#2e9e5b\" data-building-id=\"3\"")))
      << "the complete house is green";
  EXPECT_TRUE(std::regex_search(coloured, std::regex("<path class=\"footprint\" d=\"[^\"]+\" fill=\"#f0a030\" data-building-id=\"2\"")));
  EXPECT_EQ(count(coloured, "<svg id=\"quality-legend\""), 1);
  EXPECT_EQ(count(coloured, "<svg id=\"height-legend\""), 0);
  EXPECT_NE(coloured.find("Footprints by quality"), std::string::npos);

  const auto screenshot = dir / "report.png";
  const testing::CommandResult shot =
      chromium(profile, "--screenshot=" + shellQuote(screenshot.string()) + " --window-size=1280,1600 " +
                            shellQuote("file://" + std::filesystem::absolute(page).string()));
  ASSERT_EQ(shot.exit_code, 0) << shot.err;
  testing::keepArtefact(screenshot, "report.png");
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
