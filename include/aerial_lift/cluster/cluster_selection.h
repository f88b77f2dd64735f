#pragma once
// HDBSCAN's last step: cluster stabilities, excess-of-mass selection, labels and membership
// probabilities from the condensed tree (epsilon and allow_single_cluster as in McInnes' hdbscan).

#include "aerial_lift/cluster/condensed_tree.h"
#include "aerial_lift/cluster/hdbscan.h"

namespace aerial_lift {

HdbscanResult selectClusters(const CondensedTree& tree, bool allow_single_cluster,
                             double cluster_selection_epsilon);

}  // namespace aerial_lift
