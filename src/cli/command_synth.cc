// aerial_lift synth --preset tiny|small|medium|large --seed N --out SCENE [--origin LAT,LON,H]
// [--noise FILE] [--sam-style STYLE]: generates a synthetic aerial city scene with its ground truth.

#include <cmath>
#include <cstdio>
#include <sstream>

#include "aerial_lift/core/error.h"
#include "aerial_lift/core/progress.h"
#include "aerial_lift/synth/label_noise.h"
#include "aerial_lift/synth/preset.h"
#include "aerial_lift/synth/synth_scene.h"
#include "command.h"

namespace aerial_lift::cli {
namespace {

struct SynthCommandOptions {
  std::string preset = "small";
  std::uint64_t seed = 1;
  std::string out;
  std::string origin;
  std::string noise;
  std::string sam_style;
};

// "LAT,LON,H" (H optional, metres above the WGS 84 ellipsoid).
GeodeticPoint parseOrigin(const std::string& text) {
  std::vector<double> values;
  std::stringstream stream(text);
  std::string field;
  while (std::getline(stream, field, ',')) {
    std::size_t used = 0;
    double value = 0;
    try {
      value = std::stod(field, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != field.size() || !std::isfinite(value))
      throw Error("--origin \"" + text + "\": expected LAT,LON,H in degrees and metres");
    values.push_back(value);
  }
  if (values.size() < 2 || values.size() > 3)
    throw Error("--origin \"" + text + "\": expected LAT,LON,H in degrees and metres");
  if (std::abs(values[0]) > 90 || std::abs(values[1]) > 180)
    throw Error("--origin \"" + text + "\": latitude must lie in [-90, 90] and longitude in [-180, 180]");
  return {values[0], values[1], values.size() == 3 ? values[2] : 0.0};
}

void setupSynthCommand(CLI::App& app, const GlobalOptions&) {
  auto options = std::make_shared<SynthCommandOptions>();
  CLI::App* command = app.add_subcommand("synth", "Generate a synthetic aerial city scene with ground truth");
  command->add_option("--preset", options->preset, "Scene size: tiny (10 images), small (60), medium (200), large (990)")
      ->check(CLI::IsMember(synthPresetNames()));
  command->add_option("--seed", options->seed, "Random seed (the output is identical for a seed)");
  command->add_option("--out", options->out, "Scene folder to write")->required();
  command->add_option("--origin", options->origin,
                      "Georeference origin LAT,LON,H (default 22.5431,113.9366,0)");
  command->add_option("--noise", options->noise, "Label-noise parameters (JSON, the schema of gt/noise.json)");
  command->add_option("--sam-style", options->sam_style,
                      "How the SAM masks cut buildings: default, pieces (many pieces per roof), ridges (along facets and "
                      "height steps), merged (touching buildings in one mask), partial (parts of roofs in no mask), "
                      "heavy (all of them); over --noise, it sets the building masks' parameters")
      ->check(CLI::IsMember(samStyleNames()));
  command->callback([options] {
    SynthOptions synth;
    synth.preset = options->preset;
    synth.seed = options->seed;
    synth.out = options->out;
    if (!options->origin.empty()) synth.origin = parseOrigin(options->origin);
    synth.noise_file = options->noise;
    synth.sam_style = options->sam_style;
    const SynthSummary s = generateSyntheticScene(synth);
    char line[256];
    std::snprintf(line, sizeof line, "%d images of %dx%d, %zu buildings, %zu sparse points, %zu dense points in %s",
                  s.images, s.width, s.height, s.buildings, s.sparse_points, s.dense_points,
                  formatDuration(s.seconds).c_str());
    Progress::message("synth", "wrote " + options->out + ": " + line);
  });
}

}  // namespace

AERIAL_LIFT_COMMAND(synth, setupSynthCommand);

}  // namespace aerial_lift::cli
