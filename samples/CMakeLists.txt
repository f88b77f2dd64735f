# samples/: the synthetic aerial city generator (library aerial_lift_synth): city layout, meshes,
# Embree ray tracing, appearance, survey cameras, simulated MVS data, the label-noise model, and
# the scene writer and synthetic segmenter behind `aerial_lift synth` and `synth-segment`.
aerial_lift_library(aerial_lift_synth
  SOURCES src/hash_random.cc src/procedural_noise.cc src/city.cc src/preset.cc src/city_generator.cc
          src/city_json.cc src/city_mesh.cc src/ray_tracer.cc src/appearance.cc src/renderer.cc
          src/model_frame.cc src/survey.cc src/label_noise.cc src/mvs_simulation.cc
          src/buildings_geojson.cc src/synth_scene.cc src/synth_segmenter.cc
  INCLUDE ${CMAKE_CURRENT_SOURCE_DIR}/include
  DEPENDS aerial_lift_scene aerial_lift_geo aerial_lift_pointcloud aerial_lift_core embree TBB::tbb
          Eigen3::Eigen nlohmann_json::nlohmann_json opencv_core opencv_imgproc)
