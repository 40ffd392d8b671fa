#pragma once
// Where a tracker expects the followed person to be a few steps ahead and
// where they are heading (the particle filter's answer, docs/following.md).
#include <cstdint>

#include "foresight/runtime/core/ids.hpp"

namespace foresight {

struct PersonPrediction {
  NodeId node;                      // centre of the heaviest cluster after `steps` steps
  double cluster_weight = 0.0;      // weight of that cluster (0..1)
  std::int32_t destination = -1;    // predicted final destination (index into map.destinations)
  NodeId destination_node;          // its graph node
  double destination_weight = 0.0;  // total weight of the particles heading to (or at) it
  int steps = 0;
};

}  // namespace foresight
