// aerial_lift bench <what>: benchmarks that print their figures (they are not tests).

#include <iostream>
#include <memory>

#include "aerial_lift/bench/export_benchmark.h"
#include "aerial_lift/core/json_file.h"
#include "aerial_lift/bench/query_benchmark.h"
#include "aerial_lift/bench/train_benchmark.h"
#include "command.h"

namespace aerial_lift::cli {
namespace {

void printTrainBenchmark(const nlohmann::json& r) {
  std::printf("train benchmark (%s configuration, %s)\n", r["configuration"].get<std::string>().c_str(),
              r["scene"].get<std::string>().c_str());
  std::printf("  iterations              %d in %.1f s (%.3f s/iteration)\n", r["iterations"].get<int>(),
              r["train_seconds"].get<double>(), r["seconds_per_iteration"].get<double>());
  std::printf("  samples/s               %.0f (forward + backward + optimiser)\n", r["samples_per_second"].get<double>());
  std::printf("  rays/s                  %.0f\n", r["rays_per_second"].get<double>());
  std::printf("  samples per ray         %.1f marched, %.1f before termination\n", r["mean_samples_per_ray"].get<double>(),
              r["mean_live_samples_per_ray"].get<double>());
  std::printf("  time split              march %.1f s, forward %.1f s, backward %.1f s, optimiser %.1f s\n",
              r["seconds_march"].get<double>(), r["seconds_forward"].get<double>(), r["seconds_backward"].get<double>(),
              r["seconds_optimiser"].get<double>());
  const nlohmann::json& phases = r["phases"];
  std::printf("  one batch by phase      %llu samples: %.0f samples/s; ms: sampling %.1f, encoding forward %.1f, MLPs forward %.1f,\n"
              "                          compositing %.1f, MLPs backward %.1f, encoding backward %.1f, Adam %.1f\n",
              phases["samples"].get<unsigned long long>(), phases["samples_per_second"].get<double>(),
              1e3 * phases["seconds"]["sampling"].get<double>(), 1e3 * phases["seconds"]["encoding_forward"].get<double>(),
              1e3 * phases["seconds"]["mlp_forward"].get<double>(), 1e3 * phases["seconds"]["compositing"].get<double>(),
              1e3 * phases["seconds"]["mlp_backward"].get<double>(), 1e3 * phases["seconds"]["encoding_backward"].get<double>(),
              1e3 * phases["seconds"]["adam"].get<double>());
  std::printf("  peak RSS                %.0f MB\n", r["peak_rss_mb"].get<double>());
  const double to_target = r["seconds_to_target_psnr"].get<double>();
  if (to_target >= 0)
    std::printf("  time to %.0f dB (test)    %.1f s\n", r["target_psnr"].get<double>(), to_target);
  else
    std::printf("  time to %.0f dB (test)    not reached\n", r["target_psnr"].get<double>());
  std::printf("  final test PSNR         %.2f dB\n", r["final_test_psnr"].get<double>());
}

void printExportBenchmark(const nlohmann::json& r) {
  std::printf("export benchmark (%llu labelled points, %s, %d threads)\n", r["points"].get<unsigned long long>(),
              r["crs"].get<std::string>().c_str(), r["threads"].get<int>());
  if (r.contains("query"))
    std::printf("  %-14s %12.0f points/s  (%llu points of %s, target >= 1 M/s)\n", "query",
                r["query"]["points_per_second"].get<double>(), r["query"]["points"].get<unsigned long long>(),
                r["query"]["run"].get<std::string>().c_str());
  for (const char* stage : {"enu_to_utm", "las", "laz", "ply", "pipeline_las", "draco"}) {
    const auto& s = r["stages"][stage];
    std::printf("  %-14s %12.0f points/s", stage, s["points_per_second"].get<double>());
    if (s.contains("points")) std::printf("  (first %llu points)", s["points"].get<unsigned long long>());
    if (s.contains("bytes_per_point")) std::printf("  %6.1f bytes/point", s["bytes_per_point"].get<double>());
    if (s.contains("target_points_per_second"))
      std::printf("  (target >= %.0f M/s)", s["target_points_per_second"].get<double>() / 1e6);
    if (s.contains("read")) std::printf("  read %.0f points/s", s["read"]["points_per_second"].get<double>());
    if (s.contains("compression_ratio")) std::printf("  %.2fx smaller than LAS", s["compression_ratio"].get<double>());
    std::printf("\n");
  }
  std::printf("  %-14s %12.0f MB before Draco, %.0f MB in all\n", "peak RSS", r["peak_rss_mb_streaming"].get<double>(),
              r["peak_rss_mb"].get<double>());
}

void setupExportBench(CLI::App& bench) {
  auto options = std::make_shared<ExportBenchmarkOptions>();
  auto run = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  CLI::App* command = bench.add_subcommand("export", "Query and LAS/LAZ/PLY/Draco writing speed on a large labelled cloud");
  command->add_option("--points", options->points, "Points of the cloud (default 10 M)");
  command->add_option("--chunk", options->chunk_points, "Points per chunk");
  command->add_option("--draco-points", options->draco_points,
                      "Points of the Draco stage at most (Draco encodes a whole cloud in memory; default 10 M)");
  command->add_option("--folder", options->folder, "Where the files are written (default: the temp folder)");
  command->add_option("--run", *run, "Also time the query of this trained run's fields over as many points");
  command->add_flag("--json", *json, "Print JSON");
  command->callback([options, run, json] {
    nlohmann::json result = runExportBenchmark(*options);
    if (!run->empty()) {
      result["query"] = runQueryBenchmark({*run, options->points});
      result["query"]["run"] = *run;
      result["peak_rss_mb"] = result["query"]["peak_rss_mb"];
    }
    if (*json)
      std::cout << result.dump(2) << "\n";
    else
      printExportBenchmark(result);
  });
}

void setupBench(CLI::App& app, const GlobalOptions&) {
  CLI::App* bench = app.add_subcommand("bench", "Benchmarks (print figures)");
  bench->require_subcommand(1);
  auto train = std::make_shared<TrainBenchmarkOptions>();
  auto json = std::make_shared<bool>(false);
  CLI::App* command = bench->add_subcommand("train", "Radiance-field training speed, its split by phase and time to a test PSNR");
  command->add_option("--scene", train->scene, "Scene folder (e.g. aerial_lift synth --preset small)")->required();
  command->add_option("--iters", train->iterations, "Iterations at most");
  command->add_option("--seconds", train->seconds, "Training seconds at most");
  command->add_option("--eval-every", train->evaluate_every, "Iterations between test-PSNR measurements");
  command->add_option("--target-psnr", train->target_psnr, "Test PSNR (dB) whose training time is reported");
  command->add_flag("!--no-depth-prior", train->depth_prior, "Without the MVS depth prior");
  command->add_flag("--appearance-codes", train->appearance_codes,
                    "The default field of train and demo (the training views' appearance codes; test PSNR with their mean "
                    "code) instead of the reference configuration");
  auto config_file = std::make_shared<std::string>();
  command->add_option("--config", *config_file,
                      "JSON overrides as for train --config (its geometry object: field and training)");
  command->add_flag("--json", *json, "Print JSON");
  command->callback([train, json, config_file] {
    if (!config_file->empty()) train->config = readJsonFile(*config_file);
    const nlohmann::json result = runTrainBenchmark(*train);
    if (*json)
      std::cout << result.dump(2) << "\n";
    else
      printTrainBenchmark(result);
  });
  setupExportBench(*bench);
}

}  // namespace

AERIAL_LIFT_COMMAND(bench, setupBench);

}  // namespace aerial_lift::cli
