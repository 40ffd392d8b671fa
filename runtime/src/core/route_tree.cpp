// The robot's route tree (route_tree.hpp).
//
// Why a node with one way in all along its tree route P gets the same route
// from robot_route(): that walk, at a node x of P toward the end k, takes a
// neighbour y over an edge e with |len(e) + d(y, k) - d(x, k)| <= tol, tol =
// 1e-3 + 1e-6 d(x, k) <= 1e-3 + 1e-6 d(root, k) (graph_route.cpp). P's next
// node passes that test (float rounding of the rows is ~1e-7 of a distance);
// any other (y, e) passing it starts a route A from x to k at most tol (plus
// rounding) longer than the shortest. A cannot go back to P's earlier nodes
// (that costs more than an edge), so it meets P again at some node z after x,
// coming from a node w over an edge that P does not use into z, and then
// d(root, w) + len(w, z) <= d(root, z) + tol: a second way into z within the
// margin (twice the largest tol). So with one way in at every node of P the
// walk has a single choice at every step, P's; the edge being longer than
// the margin keeps its strict-decrease test true.
#include "foresight/runtime/core/route_tree.hpp"

#include <algorithm>
#include <cmath>

#include "foresight/runtime/core/graph_route.hpp"

namespace foresight {
namespace {

double tolerance_m(double distance_m) { return 1e-3 + 1e-6 * distance_m; }  // graph_route.cpp's

// The margin within which a second way into a node makes its route ambiguous,
// for routes no longer than `longest_m`.
double tie_margin_m(double longest_m) { return 2.0 * tolerance_m(longest_m); }

struct WayIn {
  NodeId parent;         // the tree's parent, invalid when none fits the row
  EdgeId edge;           // the edge from it
  bool one_way = false;  // see RouteTree::one_way_in
};

// The tree's rule at node k (reached, not the root): the smallest-id
// robot-passable neighbour p with d(p) < d(k) and len + d(p) == d(k) within
// tol, the shorter edge between equals; and whether it is the only way in
// within `margin_m`. Arcs in adjacency order (the first of equals wins).
WayIn way_in(const RobotArcs& arcs, const DistanceRow& from_root, std::size_t k, double margin_m) {
  const double here = from_root[k];
  const double tol = tolerance_m(here);
  WayIn w;
  double parent_length_m = 0.0;
  int near = 0;
  bool short_edge = false;
  for (std::uint32_t a = arcs.start[k]; a < arcs.start[k + 1]; ++a) {
    const NodeId nb = arcs.node[a];
    const double length_m = arcs.length_m[a];
    const double there = from_root[nb];
    const double gap = std::abs(length_m + there - here);
    if (gap <= margin_m) {
      ++near;
      short_edge = short_edge || length_m <= margin_m;
    }
    if (!(there < here) || !(gap <= tol)) continue;
    if (!w.parent.valid() || nb < w.parent || (nb == w.parent && length_m < parent_length_m)) {
      w.parent = nb;
      w.edge = arcs.edge[a];
      parent_length_m = length_m;
    }
  }
  w.one_way = near == 1 && !short_edge && w.parent.valid();
  return w;
}

}  // namespace

std::vector<NodeId> RouteTree::route_to(NodeId to) const {
  std::vector<NodeId> route;
  route_to(to, route);
  return route;
}

bool RouteTree::route_to(NodeId to, std::vector<NodeId>& route) const {
  route.clear();
  if (!to.valid() || to.index() >= parent.size() || !reached(to)) return false;
  std::size_t length = 1;  // counted first: one allocation at most
  for (NodeId n = to; n != root; n = parent[n.index()]) ++length;
  route.resize(length);
  for (NodeId n = to; length > 0; n = n == root ? n : parent[n.index()]) route[--length] = n;
  return true;
}

bool RouteTree::sole_route(NodeId to) const {
  if (!to.valid() || to.index() >= parent.size() || to == root || !reached(to)) return false;
  for (NodeId n = to; n != root; n = parent[n.index()]) {
    if (!one_way_in[n.index()]) return false;
  }
  return true;
}

RobotArcs robot_arcs(const CompiledMap& map) {
  RobotArcs arcs;
  const std::size_t n = map.adjacency.size();
  arcs.start.assign(n + 1, 0);
  for (std::size_t k = 0; k < n; ++k) {
    for (const Neighbor& nb : map.adjacency[k]) {
      const GraphEdge& e = map.edges[nb.edge.index()];
      if (!e.robot_passable) continue;
      arcs.node.push_back(nb.node);
      arcs.edge.push_back(nb.edge);
      arcs.length_m.push_back(e.length_m);
    }
    arcs.start[k + 1] = static_cast<std::uint32_t>(arcs.node.size());
  }
  return arcs;
}

RouteTree robot_route_tree(const CompiledMap& map, NodeId root) {
  RouteTree t;
  robot_route_tree_into(map, robot_arcs(map), root, t);
  return t;
}

void robot_route_tree_into(const CompiledMap& map, const RobotArcs& arcs, NodeId root, RouteTree& t) {
  const std::size_t n = map.node_count();
  t.root = root;
  t.parent.assign(n, NodeId());
  t.parent_edge.assign(n, EdgeId());
  t.one_way_in.assign(n, 0);
  t.child_offset.assign(n + 1, 0);
  t.children.clear();
  if (!root.valid() || root.index() >= n || map.adjacency.size() != n || arcs.start.size() != n + 1) return;
  const DistanceRow from_root = map.robot_distances_from(root);
  double longest_m = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    if (std::isfinite(from_root[k])) longest_m = std::max(longest_m, static_cast<double>(from_root[k]));
  }
  const double margin_m = tie_margin_m(longest_m);
  for (std::size_t k = 0; k < n; ++k) {
    if (k == root.index() || !std::isfinite(from_root[k])) continue;
    const WayIn w = way_in(arcs, from_root, k, margin_m);
    t.parent[k] = w.parent;
    t.parent_edge[k] = w.edge;
    t.one_way_in[k] = w.one_way ? 1 : 0;
  }
  // A node whose parent chain does not reach the root (a row that does not
  // belong to these edges) is not reached: cut it and what hangs below it.
  // Parents are strictly nearer, so chains end. child_offset holds the
  // verdicts meanwhile: 0 unknown, 1 reaches the root, 2 does not.
  std::vector<std::size_t>& state = t.child_offset;
  state[root.index()] = 1;
  for (std::size_t k = 0; k < n; ++k) {
    std::size_t x = k;
    while (state[x] == 0 && t.parent[x].valid()) x = t.parent[x].index();
    const std::size_t verdict = state[x] == 1 ? 1 : 2;
    for (x = k; state[x] == 0; x = t.parent[x].index()) {
      state[x] = verdict;
      if (!t.parent[x].valid()) break;
    }
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (state[k] != 1 && k != root.index()) {
      t.parent[k] = NodeId();
      t.parent_edge[k] = EdgeId();
      t.one_way_in[k] = 0;
    }
  }
  std::fill(t.child_offset.begin(), t.child_offset.end(), 0);
  for (std::size_t k = 0; k < n; ++k) {
    if (t.parent[k].valid()) ++t.child_offset[t.parent[k].index() + 1];
  }
  for (std::size_t k = 0; k < n; ++k) t.child_offset[k + 1] += t.child_offset[k];
  t.children.resize(t.child_offset[n]);
  // Fill with a running offset per parent, borrowed from the next parent's
  // start: after the pass, child_offset[p] has moved to child_offset[p + 1]
  // and one shift restores it. Ascending k: children come out sorted.
  for (std::size_t k = 0; k < n; ++k) {
    if (t.parent[k].valid()) t.children[t.child_offset[t.parent[k].index()]++] = NodeId(static_cast<std::int32_t>(k));
  }
  for (std::size_t k = n; k > 0; --k) t.child_offset[k] = t.child_offset[k - 1];
  t.child_offset[0] = 0;
}

RobotRouteSteps robot_route_steps(const CompiledMap& map, const RobotArcs& arcs) {
  RobotRouteSteps steps;
  const std::size_t n = map.node_count();
  if (!map.has_dense_distances() || map.adjacency.size() != n || arcs.start.size() != n + 1) return steps;
  for (std::size_t x = 0; x < n; ++x) {
    if (arcs.start[x + 1] - arcs.start[x] >= RobotRouteSteps::kNone) return steps;
  }
  steps.node_count = n;
  steps.slot.assign(n * n, RobotRouteSteps::kNone);
  for (std::size_t k = 0; k < n; ++k) {
    const DistanceRow to_k = map.robot_distances_from(NodeId(static_cast<std::int32_t>(k)));
    std::uint8_t* row = steps.slot.data() + k * n;
    for (std::size_t x = 0; x < n; ++x) {
      if (x == k) continue;
      const Neighbor next = robot_route_step(map, to_k, NodeId(static_cast<std::int32_t>(x)));
      if (!next.node.valid()) continue;
      // robot_route_step picks a (neighbour, edge) pair; its arc among x's
      // (the robot-passable adjacency in order, so the pair is unique there).
      for (std::uint32_t a = arcs.start[x]; a < arcs.start[x + 1]; ++a) {
        if (arcs.node[a] == next.node && arcs.edge[a] == next.edge) {
          row[x] = static_cast<std::uint8_t>(a - arcs.start[x]);
          break;
        }
      }
    }
  }
  return steps;
}

bool RobotRouteSteps::gives_tree_route(const RobotArcs& arcs, const RouteTree& tree, NodeId k) const {
  if (!k.valid() || k.index() >= node_count || k == tree.root || !tree.reached(k)) return false;
  // robot_route() walks from the root; the tree is read from k up: every
  // tree edge (p, z) on the way must be robot_route()'s step at p toward k.
  const std::uint8_t* row = slot.data() + k.index() * node_count;
  for (NodeId z = k; z != tree.root;) {
    const NodeId p = tree.parent[z.index()];
    const std::uint8_t at = row[p.index()];
    if (at == kNone) return false;
    const std::uint32_t a = arcs.start[p.index()] + at;
    if (arcs.node[a] != z || arcs.edge[a] != tree.parent_edge[z.index()]) return false;
    z = p;
  }
  return true;
}

bool RobotRouteSteps::route(const RobotArcs& arcs, NodeId from, NodeId to, std::vector<NodeId>& nodes,
                            std::vector<EdgeId>& edges) const {
  nodes.clear();
  edges.clear();
  if (!from.valid() || !to.valid() || from.index() >= node_count || to.index() >= node_count) return false;
  const std::uint8_t* row = slot.data() + to.index() * node_count;
  nodes.push_back(from);
  for (NodeId x = from; x != to;) {
    const std::uint8_t at = row[x.index()];
    if (at == kNone || nodes.size() >= node_count) {  // robot_route()'s first try fails here too
      nodes.clear();
      edges.clear();
      return false;
    }
    const std::uint32_t a = arcs.start[x.index()] + at;
    x = arcs.node[a];
    nodes.push_back(x);
    edges.push_back(arcs.edge[a]);
  }
  return true;
}

double RobotRouteForest::bytes_for(std::size_t node_count) {
  // Per tree and node: parent, parent edge, child offset, child, one-way flag; the verdicts.
  const double per_pair = sizeof(NodeId) + sizeof(EdgeId) + sizeof(std::size_t) + sizeof(NodeId) + 2.0;
  return per_pair * static_cast<double>(node_count) * static_cast<double>(node_count);
}

RobotRouteForest robot_route_forest(const CompiledMap& map, const RobotArcs& arcs, const RobotRouteSteps& steps) {
  RobotRouteForest forest;
  const std::size_t n = map.node_count();
  if (steps.node_count != n) return forest;
  forest.node_count = n;
  forest.tree.resize(n);
  forest.plan_is_tree.assign(n * n, 0);
  for (std::size_t r = 0; r < n; ++r) {
    RouteTree& tree = forest.tree[r];
    robot_route_tree_into(map, arcs, NodeId(static_cast<std::int32_t>(r)), tree);
    char* verdict = forest.plan_is_tree.data() + r * n;
    for (std::size_t k = 0; k < n; ++k) {
      verdict[k] = steps.gives_tree_route(arcs, tree, NodeId(static_cast<std::int32_t>(k))) ? 1 : 0;
    }
  }
  return forest;
}

bool sole_tree_route(const CompiledMap& map, const RobotArcs& arcs, const DistanceRow& from_root, NodeId root,
                     NodeId to, std::vector<NodeId>& route) {
  route.clear();
  const std::size_t n = map.node_count();
  if (!root.valid() || !to.valid() || root.index() >= n || to.index() >= n || to == root ||
      arcs.start.size() != n + 1 || !std::isfinite(from_root[to])) {
    return false;
  }
  // Every route's end is `to`, so the margin of the longest route is d(root, to)'s.
  const double margin_m = tie_margin_m(from_root[to]);
  route.push_back(to);
  for (NodeId x = to; x != root;) {
    const WayIn w = way_in(arcs, from_root, x.index(), margin_m);
    if (!w.one_way || route.size() > n) {
      route.clear();
      return false;
    }
    x = w.parent;
    route.push_back(x);
  }
  std::reverse(route.begin(), route.end());
  return true;
}

}  // namespace foresight
