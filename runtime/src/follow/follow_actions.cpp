#include "foresight/runtime/follow/follow_actions.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <queue>
#include <stdexcept>
#include <unordered_map>

#include "foresight/runtime/core/checksum.hpp"
#include "foresight/runtime/core/graph_route.hpp"

namespace foresight::follow {

const char* to_string(FollowActionKind kind) {
  switch (kind) {
    case FollowActionKind::kWait:
      return "wait";
    case FollowActionKind::kObserve:
      return "observe";
    case FollowActionKind::kMove:
      return "move";
  }
  return "?";
}

FollowActionSpace::FollowActionSpace(const CompiledMap& map)
    : map_(&map), node_count_(static_cast<int>(map.node_count())), dense_(!map.robot_distance_m.empty()) {
  if (map.adjacency.size() != map.node_count())
    throw std::invalid_argument("follow action space: the map has no adjacency (rebuild_adjacency())");
  moves_.resize(map.node_count());
  for (std::size_t k = 0; k < map.node_count(); ++k) {
    for (const Neighbor& n : map.adjacency[k])
      if (map.edges[n.edge.index()].robot_passable) moves_[k].push_back(n);
    std::sort(moves_[k].begin(), moves_[k].end(), [&](const Neighbor& a, const Neighbor& b) {
      if (a.node != b.node) return a.node < b.node;
      return map.edges[a.edge.index()].length_m < map.edges[b.edge.index()].length_m;
    });
    // Parallel edges to one neighbour: keep the shortest (one action per neighbour).
    moves_[k].erase(std::unique(moves_[k].begin(), moves_[k].end(),
                                [](const Neighbor& a, const Neighbor& b) { return a.node == b.node; }),
                    moves_[k].end());
  }
  const std::vector<NodeId> component = largest_robot_component(map);
  std::vector<std::uint8_t> in_component(map.node_count(), 0);
  for (NodeId k : component) in_component[k.index()] = 1;
  proxy_.resize(map.node_count());
  for (std::size_t k = 0; k < map.node_count(); ++k) {
    if (in_component[k] != 0 || component.empty()) {
      proxy_[k] = NodeId(static_cast<std::int32_t>(k));
      continue;
    }
    double best = std::numeric_limits<double>::infinity();
    for (NodeId c : component) {
      const double d = distance_m(map.nodes[k].position, map.nodes[c.index()].position);
      if (d < best) {  // ascending ids: the lowest id wins ties
        best = d;
        proxy_[k] = c;
      }
    }
  }
  mark_destinations();
}

void FollowActionSpace::mark_destinations() {
  destination_node_.assign(map_->node_count(), 0);
  for (const Destination& d : map_->destinations) {
    if (!d.node.valid() || d.node.index() >= map_->node_count()) continue;
    destination_node_[d.node.index()] = 1;
    destination_node_[proxy_[d.node.index()].index()] = 1;
  }
}

std::vector<int> FollowActionSpace::action_counts() const {
  std::vector<int> counts(static_cast<std::size_t>(state_count()));
  for (int s = 0; s < state_count(); ++s) counts[static_cast<std::size_t>(s)] = action_count(robot_of(s));
  return counts;
}

FollowAction FollowActionSpace::action(NodeId robot, int index) const {
  if (index == kWaitIndex) return FollowAction::wait();
  if (index == kObserveIndex) return FollowAction::observe();
  const auto& m = moves_[robot.index()];
  const auto j = static_cast<std::size_t>(index - kFirstMoveIndex);
  if (index < kFirstMoveIndex || j >= m.size()) throw std::out_of_range("follow action index out of range");
  return {FollowActionKind::kMove, m[j].node, m[j].edge};
}

int FollowActionSpace::index_of(NodeId robot, const FollowAction& action) const {
  switch (action.kind) {
    case FollowActionKind::kWait:
      return kWaitIndex;
    case FollowActionKind::kObserve:
      return kObserveIndex;
    case FollowActionKind::kMove:
      break;
  }
  const auto& m = moves_[robot.index()];
  for (std::size_t j = 0; j < m.size(); ++j)
    if (m[j].node == action.target) return kFirstMoveIndex + static_cast<int>(j);
  return -1;
}

double FollowActionSpace::robot_distance_to_m(NodeId robot, NodeId target) const {
  return map_->robot_distance(robot_proxy(target), robot);  // the target's row (symmetric)
}

double FollowActionSpace::human_distance_to_m(NodeId from, NodeId destination) const {
  return map_->human_distance(destination, from);  // the destination's row (symmetric)
}

double FollowActionSpace::robot_distance_between_m(NodeId robot, NodeId target) const {
  const NodeId to = robot_proxy(target);
  return dense_ ? map_->robot_distance(robot, to) : astar(robot, to, nullptr);
}

double FollowActionSpace::astar(NodeId from, NodeId to, FollowAction* first) const {
  if (from == to) return 0.0;
  const Point2 goal = map_->nodes[to.index()].position;
  auto h = [&](NodeId n) { return distance_m(map_->nodes[n.index()].position, goal); };
  struct Entry {
    double f;
    std::int32_t node;
    bool operator>(const Entry& o) const { return f != o.f ? f > o.f : node > o.node; }
  };
  struct Visit {
    double g = std::numeric_limits<double>::infinity();
    std::int32_t parent = -1;
    EdgeId edge;
    bool closed = false;
  };
  std::unordered_map<std::int32_t, Visit> visits;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  visits[from.value].g = 0.0;
  open.push({h(from), from.value});
  while (!open.empty()) {
    const Entry e = open.top();
    open.pop();
    Visit& here = visits[e.node];
    if (here.closed) continue;
    here.closed = true;
    if (e.node == to.value) {
      if (first != nullptr) {  // walk back to the node after `from`
        std::int32_t k = e.node;
        while (visits[k].parent != from.value) k = visits[k].parent;
        *first = {FollowActionKind::kMove, NodeId(k), visits[k].edge};
      }
      return here.g;
    }
    const double g = here.g;
    for (const Neighbor& n : moves_[static_cast<std::size_t>(e.node)]) {
      Visit& next = visits[n.node.value];
      const double through = g + map_->edges[n.edge.index()].length_m;
      if (next.closed || !(through < next.g)) continue;
      next.g = through;
      next.parent = e.node;
      next.edge = n.edge;
      open.push({through + h(n.node), n.node.value});
    }
  }
  return std::numeric_limits<double>::infinity();
}

FollowAction FollowActionSpace::step_toward(NodeId robot, NodeId target) const {
  if (robot == target) return FollowAction::wait();
  if (!dense_ && destination_node_[target.index()] == 0) {
    FollowAction first = FollowAction::wait();
    astar(robot, target, &first);
    return first;
  }
  // The first hop of graph_route.hpp's route, so every caller drives the same way.
  std::vector<NodeId> nodes;
  std::vector<EdgeId> edges;
  if (!robot_route(*map_, robot, target, nodes, edges) || edges.empty()) return FollowAction::wait();
  return {FollowActionKind::kMove, nodes[1], edges[0]};
}

std::string follow_graph_fingerprint(const CompiledMap& map) {
  std::uint64_t h = fnv1a64("follow-graph-v1");
  for (const GraphNode& n : map.nodes) {
    h = fnv1a64(&n.position.x_m, sizeof(double), h);
    h = fnv1a64(&n.position.y_m, sizeof(double), h);
  }
  for (const GraphEdge& e : map.edges) {
    const std::int32_t fields[3] = {e.u.value, e.v.value, e.robot_passable ? 1 : 0};
    h = fnv1a64(fields, sizeof fields, h);
  }
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}

void check_follow_graph_fingerprint(const std::map<std::string, std::string>& manifest, const CompiledMap& map) {
  const auto it = manifest.find("graph_fingerprint");
  if (it == manifest.end()) return;
  const std::string expected = follow_graph_fingerprint(map);
  if (it->second != expected)
    throw std::invalid_argument("the Q-tables were trained on another graph (fingerprint " + it->second +
                                ", this map " + expected + "); retrain with follow-train");
}

FollowAction effective_action(const FollowAction& requested, const FollowAction& previous, bool person_visible) {
  if (requested.kind == FollowActionKind::kWait && previous.kind != FollowActionKind::kMove && !person_visible)
    return FollowAction::observe();
  return requested;
}

}  // namespace foresight::follow
