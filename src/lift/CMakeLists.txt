aerial_lift_library(aerial_lift_lift
  SOURCES building_point_subset.cc labelled_points.cc point_query.cc run_footprints.cc run_frame.cc run_query.cc run_survey_edge.cc raw_point_labels.cc
  DEPENDS aerial_lift_analytics aerial_lift_densify aerial_lift_ingest aerial_lift_field aerial_lift_fusion aerial_lift_scene aerial_lift_pointcloud aerial_lift_core
          aerial_lift_pcl TBB::tbb)
