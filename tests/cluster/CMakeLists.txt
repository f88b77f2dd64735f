aerial_lift_test(cluster_tests
  SOURCES centroids_test.cc cluster_test_data.cc condensed_tree_test.cc hdbscan_test.cc
          linear_assignment_test.cc mutual_reachability_mst_test.cc
  DEPENDS aerial_lift_cluster)
