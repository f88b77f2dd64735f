// `view` and the demo's viewer and 3D Tiles on the tiny synthetic city: the page served by `view`
// loads in headless Chromium (playwright-core), draws every point, shows a building's id and height
// from the inventory when its roof is clicked and changes colour when the colouring does
// (tests/js/check_viewer.mjs; screenshots kept in build/test-artefacts); the server stops on
// SIGTERM; an address other than loopback is announced; the demo's tileset passes the 3D Tiles
// checks with the run's buildings at their GeoJSON position; a run without query is a one-line error.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "aerial_lift/analytics/inventory_io.h"
#include "aerial_lift/core/json_file.h"
#include "aerial_lift/pointcloud/ply_reader.h"
#include "js_check.h"
#include "test_support.h"

namespace aerial_lift {
namespace {
namespace fs = std::filesystem;
using testing::runAerialLift;
using testing::shellQuote;

// One demo run for the checks below (ctest runs every TEST in its own process).
struct Demo {
  testing::TempDir dir;
  fs::path root = dir / "demo";
  fs::path run = root / "run";
};

// Starts `aerial_lift view RUN --port 0 extra`, waits for the address it prints, runs `client`
// with $URL set, then sends SIGTERM. Returns the client's result; the server's exit code and
// stderr in the last two arguments.
testing::CommandResult withServer(const Demo& d, const std::string& extra, const std::string& client, int& server_exit,
                                  std::string& server_err) {
  const fs::path out = d.dir / "view.out", err = d.dir / "view.err", code = d.dir / "view.code", pid = d.dir / "view.pid";
  const char* binary = std::getenv("AERIAL_LIFT_BIN");
  const std::string script =
      "(" + shellQuote(binary ? binary : "aerial_lift") + " view " + shellQuote(d.run.string()) + " --port 0 " + extra +
      " > " + shellQuote(out.string()) + " 2> " + shellQuote(err.string()) + " & echo $! > " + shellQuote(pid.string()) +
      "; wait $!; echo $? > " + shellQuote(code.string()) + ") & waiter=$!; "
      "for i in $(seq 1200); do grep -q http " + shellQuote(out.string()) + " 2>/dev/null && break; sleep 0.1; done; "
      "export URL=$(head -n 1 " + shellQuote(out.string()) + "); " + client + "; rc=$?; "
      "kill -TERM $(cat " + shellQuote(pid.string()) + "); wait $waiter; exit $rc";
  const testing::CommandResult result = testing::runCommand("bash -c " + shellQuote(script));
  server_err = testing::readFile(err);
  server_exit = std::stoi(testing::readFile(code));
  return result;
}

void expectThePageDrawsAndAnswersClicks(const Demo& d) {
  const std::size_t points = PlyReader(d.run / "points" / "labelled.ply").count();
  const BuildingInventory inventory = readInventory(d.run / "buildings" / "inventory.json");
  ASSERT_FALSE(inventory.buildings.empty());
  const fs::path shots = d.dir / "shots";
  int server_exit = -1;
  std::string server_err;
  const testing::CommandResult client =
      withServer(d, "", "node tests/js/check_viewer.mjs \"$URL\" " + shellQuote(shots.string()), server_exit, server_err);
  ASSERT_EQ(client.exit_code, 0) << client.err;
  EXPECT_EQ(server_exit, 0) << server_err;
  EXPECT_NE(server_err.find("serving http://127.0.0.1:"), std::string::npos) << server_err;
  const nlohmann::json page = nlohmann::json::parse(client.out);
  EXPECT_TRUE(page["error"].is_null()) << page.dump();
  EXPECT_TRUE(page["console_errors"].empty()) << page.dump();
  EXPECT_EQ(page["points_total"].get<std::size_t>(), points);
  EXPECT_EQ(page["points_drawn"].get<std::size_t>(), points);  // under the default budget: all of them
  EXPECT_EQ(page["buildings"].get<std::size_t>(), inventory.buildings.size());
  EXPECT_GT(page["class_view"]["drawn_fraction"].get<double>(), 0.02) << "a blank screenshot";

  // The panel shows the clicked building's id and its inventory height.
  const std::uint32_t id = page["clicked_building"].get<std::uint32_t>();
  const auto building = std::find_if(inventory.buildings.begin(), inventory.buildings.end(),
                                     [&](const Building& b) { return b.id == id; });
  ASSERT_NE(building, inventory.buildings.end()) << page.dump();
  EXPECT_EQ(page["panel_title"], "Building " + std::to_string(id)) << page.dump();
  char height[32];
  std::snprintf(height, sizeof(height), "%.2f", building->height);
  EXPECT_EQ(page["panel_height"], height) << page.dump();

  // Class colouring -> height colouring changes the picture; the raw labels can be shown.
  EXPECT_EQ(page["height_mode"], "height");
  double change = 0.0;
  for (int k = 0; k < 3; ++k)
    change += std::abs(page["class_view"]["mean_color"][k].get<double>() - page["height_view"]["mean_color"][k].get<double>());
  EXPECT_GT(change, 20.0) << page.dump();
  EXPECT_GT(page["base_view"]["drawn_fraction"].get<double>(), 0.05) << "no base layer";
  EXPECT_TRUE(page["raw_available"].get<bool>());
  EXPECT_GT(page["raw_view"]["drawn_fraction"].get<double>(), 0.02);
  for (const char* shot : {"viewer-class.png", "viewer-building.png", "viewer-base.png", "viewer-height.png", "viewer-raw.png"})
    testing::keepArtefact(shots / shot, shot);
}

void expectAWiderAddressToBeAnnounced(const Demo& d) {
  int server_exit = -1;
  std::string server_err;
  const testing::CommandResult client = withServer(
      d, "--host 0.0.0.0", "node -e 'fetch(process.env.URL + \"index.html\").then((r) => r.text()).then(console.log)'",
      server_exit, server_err);
  EXPECT_EQ(client.exit_code, 0) << client.err;
  EXPECT_NE(client.out.find("aerial_lift viewer"), std::string::npos);
  EXPECT_EQ(server_exit, 0) << server_err;
  EXPECT_NE(server_err.find("every machine that can reach this address can see the run"), std::string::npos) << server_err;
}

void expectTheDemoTilesetAtTheBuildings(const Demo& d) {
  const fs::path exports = d.root / "export";
  const nlohmann::json check = testing::runJsCheck(
      "check_3dtiles.mjs", {(testing::sharedDir() / "schemas" / "3dtiles").string(), (exports / "tiles3d").string(),
                            (exports / "buildings.geojson").string()});
  EXPECT_TRUE(check["schema_errors"].empty()) << check.dump();
  for (const auto& gltf : check["gltf"]) EXPECT_EQ(gltf["errors"], 0) << gltf.dump();
  ASSERT_FALSE(check["placement"].empty());
  for (const auto& building : check["placement"]) {
    EXPECT_LT(building["worst_footprint_vertex_m"].get<double>(), 0.01) << building.dump();
    EXPECT_TRUE(building["centroid_in_root_region"].get<bool>()) << building.dump();
  }
  const nlohmann::json glb = testing::runJsCheck("check_gltf.mjs", {(exports / "buildings.glb").string()});
  EXPECT_EQ(glb["errors"], 0) << glb.dump();
  EXPECT_EQ(glb["nodes"].size(), check["placement"].size());
}

void expectARunWithoutQueryToBeAOneLineError(const Demo& d) {
  const fs::path labelled = d.run / "points" / "labelled.ply", aside = d.dir / "labelled.ply";
  fs::rename(labelled, aside);
  const auto result = runAerialLift({"export", d.run.string(), "--format", "viewer", "--out", (d.dir / "v").string()});
  fs::rename(aside, labelled);
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_EQ(testing::countLines(result.err), 1) << result.err;
  EXPECT_NE(result.err.find("labelled.ply"), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists(d.dir / "v"));
}

TEST(Viewer, ServedPageTilesetAndErrorsOnTheTinyCity) {
  Demo d;
  const auto demo = runAerialLift({"--quiet", "demo", "--preset", "tiny", "--iters", "40", "--out", d.root.string()});
  ASSERT_EQ(demo.exit_code, 0) << demo.err;
  EXPECT_NE(demo.out.find("aerial_lift view"), std::string::npos) << demo.out;
  expectThePageDrawsAndAnswersClicks(d);
  expectAWiderAddressToBeAnnounced(d);
  expectTheDemoTilesetAtTheBuildings(d);
  expectARunWithoutQueryToBeAOneLineError(d);
}

}  // namespace
}  // namespace aerial_lift
