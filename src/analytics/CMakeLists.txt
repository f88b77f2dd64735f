aerial_lift_library(aerial_lift_analytics
  SOURCES alpha_shape_outline.cc building_analysis.cc continuous_roofs.cc building_heights.cc building_quality.cc building_id_cleanup.cc
          footprint.cc footprint_assignment.cc
          footprint_subdivision.cc inventory_io.cc isolated_points.cc lod_meshes.cc mesh_validation.cc
          outline_refinement.cc outline_regularisation.cc outline_simplification.cc photo_coverage.cc point_index.cc polygon_distance.cc
          roof_parts.cc roof_pieces.cc roof_planes.cc roof_raster.cc roof_type.cc snapped_segments.cc step_lines.cc survey_area.cc triangle_tree.cc
  DEPENDS aerial_lift_core aerial_lift_geometry aerial_lift_geo aerial_lift_scene aerial_lift_pointcloud
          CGAL::CGAL OpenMeshCore aerial_lift_pcl TBB::tbb Eigen3::Eigen nanoflann::nanoflann nlohmann_json::nlohmann_json)
