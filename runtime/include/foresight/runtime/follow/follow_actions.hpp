#pragma once
// The chapter-5 MDP's state and action sets (dissertation 5.4.1, 5.4.2).
//
// State (Eq. 30): s = (robot node x^r_t, predicted person node x^h_{t+i}),
// encoded densely as robot * N + predicted for N graph nodes.
// Actions in a state depend on the robot node only: index 0 = wait,
// 1 = observe (a 360° rotation, or until the person is seen), 2 + j = move to
// the j-th robot-passable neighbour (ascending node id). Moves over edges the
// robot cannot pass are never in the set, so no policy can choose one.
//
// Waits become observations (5.4.2): a wait that follows a wait (or an
// observation) while the person is out of view is executed as an observation
// (effective_action()).
//
// A target the robot cannot reach (a node inside a human-only passage, or in
// another robot component) is replaced by its robot proxy: the nearest node
// (Euclidean, lowest id on ties) of the largest robot component.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/core/ids.hpp"

namespace foresight::follow {

enum class FollowActionKind : std::uint8_t { kWait = 0, kObserve = 1, kMove = 2 };
const char* to_string(FollowActionKind kind);

struct FollowAction {
  FollowActionKind kind = FollowActionKind::kWait;
  NodeId target;  // kMove: the neighbour driven to
  EdgeId edge;    // kMove: the robot-passable edge driven

  static FollowAction wait() { return {}; }
  static FollowAction observe() { return {FollowActionKind::kObserve, NodeId(), EdgeId()}; }
};

class FollowActionSpace {
 public:
  static constexpr int kWaitIndex = 0;
  static constexpr int kObserveIndex = 1;
  static constexpr int kFirstMoveIndex = 2;

  // Requires map.adjacency and map.robot_distance_m (compiled maps have both).
  explicit FollowActionSpace(const CompiledMap& map);

  int node_count() const { return node_count_; }
  int state_count() const { return node_count_ * node_count_; }
  int state(NodeId robot, NodeId predicted) const { return robot.value * node_count_ + predicted.value; }
  NodeId robot_of(int state) const { return NodeId(state / node_count_); }
  NodeId predicted_of(int state) const { return NodeId(state % node_count_); }

  int action_count(NodeId robot) const { return kFirstMoveIndex + static_cast<int>(moves_[robot.index()].size()); }
  // One entry per state, for laying out a QTable.
  std::vector<int> action_counts() const;
  FollowAction action(NodeId robot, int index) const;
  // Index of `action` at `robot`, or -1 when it is not in the set.
  int index_of(NodeId robot, const FollowAction& action) const;
  // Robot-passable neighbours of `robot`, ascending by node id.
  const std::vector<Neighbor>& moves(NodeId robot) const { return moves_[robot.index()]; }

  // `node` itself when the robot can reach it from the largest robot component, else its proxy.
  NodeId robot_proxy(NodeId node) const { return proxy_[node.index()]; }
  bool robot_reachable(NodeId node) const { return proxy_[node.index()] == node; }
  // Robot shortest-path length from `robot` to robot_proxy(target) (metres;
  // +inf if none), from the target's row: cheap for the few targets asked
  // often (destinations) on a map without dense tables, whose rows are cached.
  double robot_distance_to_m(NodeId robot, NodeId target) const;
  // The same between two places that change every step (the robot and the
  // person): on a map without dense tables an A* search (Euclidean
  // heuristic: an edge is never shorter than the straight line between its
  // nodes), which visits the nodes near the two instead of the whole graph.
  double robot_distance_between_m(NodeId robot, NodeId target) const;
  // The person's shortest walk from `from` to `destination` (metres; +inf if
  // none), from the destination's row (cached on a map without dense tables).
  double human_distance_to_m(NodeId from, NodeId destination) const;
  // First node after `robot` on the robot's shortest route to `target` (no
  // proxy), or an invalid id when robot == target or target is unreachable;
  // on a map without dense tables found by the same A* search, except toward
  // a destination (or its robot proxy), whose cached row is cheaper.
  FollowAction step_toward(NodeId robot, NodeId target) const;

 private:
  // A* from `from` to `to` over the robot's moves: the length (+inf when
  // unreachable) and, when `first` is given, the first move of the route.
  double astar(NodeId from, NodeId to, FollowAction* first) const;
  void mark_destinations();

  const CompiledMap* map_;
  int node_count_ = 0;
  bool dense_ = false;                          // the map has a dense robot distance table
  std::vector<std::uint8_t> destination_node_;  // per node: a destination or a destination's robot proxy
  std::vector<std::vector<Neighbor>> moves_;
  std::vector<NodeId> proxy_;
};

// Identity of the graph a Q-table was trained on: FNV-1a over the node
// positions and the edges with their robot passability, as 16 hex digits.
// Stored in the Q-table manifest as "graph_fingerprint" and checked on load.
std::string follow_graph_fingerprint(const CompiledMap& map);
// std::invalid_argument when `manifest` names another graph's fingerprint
// (a manifest without one is accepted).
void check_follow_graph_fingerprint(const std::map<std::string, std::string>& manifest, const CompiledMap& map);

// 5.4.2: the action actually executed. `requested` is what the policy chose,
// `previous` the last executed action, `person_visible` whether the person is
// in view now.
FollowAction effective_action(const FollowAction& requested, const FollowAction& previous, bool person_visible);

}  // namespace foresight::follow
