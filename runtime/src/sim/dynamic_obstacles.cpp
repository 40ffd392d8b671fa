#include "foresight/runtime/sim/dynamic_obstacles.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace foresight::sim {
namespace {
Point2 lerp(Point2 a, Point2 b, double t) { return {a.x_m + t * (b.x_m - a.x_m), a.y_m + t * (b.y_m - a.y_m)}; }

bool has_human_edge(const CompiledMap& map, std::size_t node) {
  for (const Neighbor& n : map.adjacency[node]) {
    if (map.edges[n.edge.index()].human_passable) return true;
  }
  return false;
}

}  // namespace

DynamicObstacles::DynamicObstacles(const CompiledMap& map, Rng rng) : map_(&map), rng_(rng) {
  const DynamicObstacleParameters& p = map.parameters.dynamic_obstacles;
  if (map.node_count() == 0 || map.adjacency.size() != map.node_count()) return;
  const int count_min = std::max(0, p.count_min);
  const int count_max = std::max(count_min, p.count_max);
  const auto count = static_cast<int>(rng_.uniform_int(count_min, count_max));

  std::vector<double> start_weight(map.node_count(), 0.0);
  bool any_mobile = false;
  for (std::size_t k = 0; k < map.node_count(); ++k) {
    if (has_human_edge(map, k)) {
      start_weight[k] = 1.0;
      any_mobile = true;
    }
  }
  if (!any_mobile) std::fill(start_weight.begin(), start_weight.end(), 1.0);

  obstacles_.reserve(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    DynamicObstacle o;
    o.speed_mps = rng_.uniform(p.speed_min_mps, std::max(p.speed_min_mps, p.speed_max_mps));
    o.from = NodeId(static_cast<std::int32_t>(rng_.discrete(start_weight)));
    o.to = pick_next(o.from, NodeId());
    o.disc = {map.nodes[o.from.index()].position, p.radius_m};
    obstacles_.push_back(o);
  }
  discs_.reserve(obstacles_.size());
  for (const DynamicObstacle& o : obstacles_) discs_.push_back(o.disc);
}

NodeId DynamicObstacles::pick_next(NodeId at, NodeId came_from) {
  std::vector<NodeId> forward;
  bool can_turn_back = false;
  for (const Neighbor& n : map_->adjacency[at.index()]) {
    if (!map_->edges[n.edge.index()].human_passable || n.node == at) continue;
    if (n.node == came_from) {
      can_turn_back = true;
    } else if (std::find(forward.begin(), forward.end(), n.node) == forward.end()) {
      forward.push_back(n.node);  // parallel edges count once
    }
  }
  if (forward.empty()) return can_turn_back ? came_from : at;
  return forward[static_cast<std::size_t>(rng_.uniform_int(0, static_cast<std::int64_t>(forward.size()) - 1))];
}

void DynamicObstacles::step(double dt_s) {
  for (std::size_t i = 0; i < obstacles_.size(); ++i) {
    DynamicObstacle& o = obstacles_[i];
    double remaining_m = o.speed_mps * dt_s;
    // Bounded: zero-length edges cannot make this spin.
    for (int hop = 0; hop < 64 && remaining_m > 0.0 && o.to != o.from; ++hop) {
      const Point2 a = map_->nodes[o.from.index()].position;
      const Point2 b = map_->nodes[o.to.index()].position;
      const double length_m = distance_m(a, b);
      if (o.along_m + remaining_m < length_m) {
        o.along_m += remaining_m;
        remaining_m = 0.0;
        break;
      }
      remaining_m -= length_m - o.along_m;
      const NodeId previous = o.from;
      o.from = o.to;
      o.to = pick_next(o.from, previous);
      o.along_m = 0.0;
    }
    const Point2 a = map_->nodes[o.from.index()].position;
    const Point2 b = map_->nodes[o.to.index()].position;
    const double length_m = distance_m(a, b);
    o.disc.center = length_m > 0.0 ? lerp(a, b, o.along_m / length_m) : a;
    discs_[i] = o.disc;
  }
}

}  // namespace foresight::sim
