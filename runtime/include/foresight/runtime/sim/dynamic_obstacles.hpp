#pragma once
// Dynamic obstacles (dissertation 6.5.1): other people that wander through
// the environment and block the robot's view. Each is a disc of
// dynamic_obstacles.radius_m; their number is drawn uniformly from
// [count_min, count_max] and each one's speed uniformly from
// [speed_min_mps, speed_max_mps] (the person's interval in the dissertation).
//
// Motion: a random walk on the graph. An obstacle starts at a node drawn
// uniformly among the nodes with a human-passable edge, walks the straight
// segment to a neighbour over a human-passable edge at its speed, and at each
// node picks the next neighbour uniformly, not turning back unless it is at a
// dead end. Distance left over at a node carries on to the next edge, so the
// motion is continuous. Edge segments join mutually visible nodes with the
// person's clearance, so a disc centre is always in free space. Obstacles do
// not avoid each other, the person or the robot.
#include <cstdint>
#include <vector>

#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/sim/disc.hpp"
#include "foresight/runtime/sim/rng.hpp"

namespace foresight::sim {

struct DynamicObstacle {
  Disc disc;
  double speed_mps = 0.0;
  NodeId from;           // node of the edge being walked (also the node it stands at when stuck)
  NodeId to;             // next node; equals `from` for an obstacle with nowhere to go
  double along_m = 0.0;  // distance already walked from `from` toward `to`
};

class DynamicObstacles {
 public:
  // No obstacles.
  DynamicObstacles() = default;
  // Draws count, speeds and start nodes from `rng` and map.parameters;
  // `map` must outlive this object and carry its adjacency (loaded maps do;
  // hand-built ones call rebuild_adjacency()). A map without nodes or
  // adjacency gives no obstacles.
  DynamicObstacles(const CompiledMap& map, Rng rng);

  // Advances every obstacle by speed * dt_s.
  void step(double dt_s);

  std::size_t size() const { return obstacles_.size(); }
  const std::vector<DynamicObstacle>& obstacles() const { return obstacles_; }
  // The discs in the same order, for the sensor.
  const std::vector<Disc>& discs() const { return discs_; }

 private:
  NodeId pick_next(NodeId at, NodeId came_from);

  const CompiledMap* map_ = nullptr;
  Rng rng_{0};
  std::vector<DynamicObstacle> obstacles_;
  std::vector<Disc> discs_;
};

}  // namespace foresight::sim
