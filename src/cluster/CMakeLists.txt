aerial_lift_library(aerial_lift_cluster
  SOURCES centroids.cc cluster_selection.cc condensed_tree.cc hdbscan.cc kd_tree.cc
          linear_assignment.cc mutual_reachability_mst.cc
  DEPENDS aerial_lift_core Eigen3::Eigen TBB::tbb)
