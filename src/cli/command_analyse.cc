// aerial_lift analyse RUN: the building inventory (footprints, heights, areas, volume, roof planes,
// LoD1.2/2.2 meshes) from the labelled points of query, RUN/buildings/inventory.json.

#include <memory>

#include "aerial_lift/field/run.h"
#include "aerial_lift/scene/scene.h"
#include "command.h"
#include "run_inventory.h"

namespace aerial_lift::cli {
namespace {

struct AnalyseOptions {
  std::string run;
  BuildingAnalysisOptions analysis;
};

void setupAnalyse(CLI::App& app, const GlobalOptions&) {
  auto o = std::make_shared<AnalyseOptions>();
  CLI::App* command = app.add_subcommand("analyse", "Building inventory from the labelled points (footprints, heights, meshes)");
  command->add_option("run", o->run, "Run folder where query has labelled the points")->required();
  command->add_option("--min-points", o->analysis.min_points, "Buildings with fewer points are left out");
  command->add_option("--ground-buffer", o->analysis.heights.ground_buffer_m,
                      "Metres around the footprint whose ground points give ground_z");
  command->add_option("--raster-cell", o->analysis.raster.cell_m, "Roof raster cell (m) for volume and roof area");
  command->callback([o] {
    Run run = Run::open(o->run);
    const Scene scene = Scene::open(run.sceneFolder(), {false});
    analyseRun(run, scene, o->analysis);
  });
}

}  // namespace

AERIAL_LIFT_COMMAND(analyse, setupAnalyse);

}  // namespace aerial_lift::cli
