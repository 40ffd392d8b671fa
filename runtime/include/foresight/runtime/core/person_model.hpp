#pragma once
// What the robot knows of the person's habits (dissertation 6.2): the
// destinations, the probability of walking from one to another, the typical
// paths between them on the graph, and the person's speed and waiting times.
// Built at compile time from the scenario; read by the HMM, the particle
// filter and the world simulator.
#include <cstdint>
#include <vector>

#include "foresight/runtime/core/agent_parameters.hpp"
#include "foresight/runtime/core/ids.hpp"
#include "foresight/runtime/core/point2.hpp"

namespace foresight {

struct TypicalPath {
  std::int32_t from = -1;  // index into CompiledMap::destinations
  std::int32_t to = -1;
  double weight = 1.0;         // relative preference among the paths of one (from, to) pair
  std::vector<Point2> points;  // metric polyline the person walks, from `from` to `to`
  // The polyline on the graph: consecutive nodes joined by human-passable
  // edges, first the `from` destination node, last the `to` node.
  std::vector<NodeId> nodes;
};

struct PersonModel {
  // D x D, row `from` gives the probability of walking to each other
  // destination next; rows sum to 1, the diagonal is 0.
  std::vector<std::vector<double>> transition;
  std::vector<TypicalPath> paths;
  HumanParameters human;

  std::size_t destination_count() const { return transition.size(); }
  // Indices into `paths` of the paths from `from` to `to`.
  std::vector<std::size_t> paths_between(std::int32_t from, std::int32_t to) const {
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < paths.size(); ++i) {
      if (paths[i].from == from && paths[i].to == to) out.push_back(i);
    }
    return out;
  }
};

// One simulation / HMM step lasts node_spacing_m / robot.speed_mps seconds
// (docs/design.md, "Clock"): the robot moves about one graph edge per step.
inline double step_seconds(const AgentParameters& p) { return p.graph.node_spacing_m / p.robot.speed_mps; }

}  // namespace foresight
