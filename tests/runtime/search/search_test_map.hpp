#pragma once
// A small hand-built CompiledMap for the search tests (episode, session):
// everything the compiler would produce (grid, cell -> node, O_k, FOV sets,
// distance tables, person model) computed here from a grid and a node list,
// so the runtime tests need no CGAL.
//
// The loop: a 12 m x 9 m floor at 0.25 m, walls on the border and two solid
// blocks filling (3, 3)-(9, 6) but for a 1.5 m corridor at x = 6, so a ring
// corridor with a cross corridor. 20 ring nodes every 1.5 m on the ring's
// centre line (y = 1.5, x = 10.5, y = 7.5, x = 1.5), id 0 at (1.5, 1.5) and
// counter-clockwise: bottom 0-6, right 7-9, top 10-16, left 17-19. Cross
// corridor nodes 20 (6, 3), 21 (6, 4.5), 22 (6, 6) join node 3 (6, 1.5) to
// node 13 (6, 7.5); nodes 3 and 13 are junctions (3 robot edges). A 0.5 m
// slit through the left block at y = 4.5 holds node 23 (3.75, 4.5), joined
// to node 18 (1.5, 4.5) and node 21 by human-only edges. Destinations at the
// corners: a = 0, b = 6, c = 10, d = 16. Typical paths between every pair
// both ways round the ring (shorter way weight 2, longer 1), a <-> c also
// through the cross corridor, d <-> b also through the slit.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <utility>
#include <vector>

#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/core/fov_sets.hpp"
#include "foresight/runtime/core/grid_line_of_sight.hpp"
#include "foresight/runtime/search/person_hmm.hpp"
#include "foresight/runtime/search/search_selector.hpp"

namespace foresight::test {

constexpr search::SelectorKind kAllKinds[] = {search::SelectorKind::kGreedy, search::SelectorKind::kOneStep,
                                              search::SelectorKind::kLimited, search::SelectorKind::kFull};

// The loop's node inside the human-only slit.
constexpr std::int32_t kSlitNode = 23;

inline double distance(Point2 a, Point2 b) { return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m); }

inline bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

inline bool same_belief(const search::Belief& a, const search::Belief& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
}

// Fills cell_to_node, O_k, FOV sets and both distance tables from the grid,
// the nodes and the edges (adjacency rebuilt).
inline void derive_tables(CompiledMap& m) {
  const std::size_t n = m.node_count();
  const OccupancyGrid& g = m.grid;
  m.rebuild_adjacency();
  // Cell -> nearest node in line of sight (Euclidean nearest as a fallback).
  m.cell_to_node.assign(g.cell_count(), -1);
  for (int y = 0; y < g.height_cells; ++y) {
    for (int x = 0; x < g.width_cells; ++x) {
      if (!g.is_free(x, y)) continue;
      const Point2 c{g.cell_center_x_m(x), g.cell_center_y_m(y)};
      int best = -1;
      double best_d = std::numeric_limits<double>::infinity();
      for (std::size_t k = 0; k < n; ++k) {
        const double d = distance(c, m.nodes[k].position);
        if (d < best_d && grid_line_of_sight(g, c, m.nodes[k].position)) {
          best_d = d;
          best = static_cast<int>(k);
        }
      }
      m.cell_to_node[g.index(x, y)] = best;
    }
  }
  m.node_component.assign(n, 0);
  m.component_count = 1;
  // O_k: nodes in line of sight within range.
  const double range_m = m.parameters.robot.range_m;
  m.visible_nodes.assign(n, {});
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t j = 0; j < n; ++j) {
      const Point2 a = m.nodes[k].position, b = m.nodes[j].position;
      if (distance(a, b) <= range_m && grid_line_of_sight(g, a, b)) {
        m.visible_nodes[k].push_back(NodeId(static_cast<std::int32_t>(j)));
      }
    }
  }
  m.fov_nodes = fov_sets_from_visibility(m);
  // All-pairs shortest paths (Floyd-Warshall) over robot- and human-passable edges.
  auto table = [&](bool robot) {
    std::vector<double> d(n * n, std::numeric_limits<double>::infinity());
    for (std::size_t k = 0; k < n; ++k) d[k * n + k] = 0.0;
    for (const GraphEdge& e : m.edges) {
      if (robot ? !e.robot_passable : !e.human_passable) continue;
      const std::size_t u = e.u.index(), v = e.v.index();
      d[u * n + v] = d[v * n + u] = std::min(d[u * n + v], e.length_m);
    }
    for (std::size_t k = 0; k < n; ++k) {
      for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = 0; j < n; ++j) d[i * n + j] = std::min(d[i * n + j], d[i * n + k] + d[k * n + j]);
      }
    }
    return std::vector<float>(d.begin(), d.end());
  };
  m.robot_distance_m = table(true);
  m.human_distance_m = table(false);
  m = CompiledMap::from_parts(std::move(m));  // the rules every hand-built map meets
}

inline void add_edge(CompiledMap& m, int u, int v, bool robot = true) {
  GraphEdge e;
  e.u = NodeId(u);
  e.v = NodeId(v);
  e.length_m = distance(m.nodes[static_cast<std::size_t>(u)].position, m.nodes[static_cast<std::size_t>(v)].position);
  e.clearance_m = robot ? 1.0 : 0.22;
  e.robot_passable = robot;
  e.human_passable = true;
  m.edges.push_back(e);
}

inline TypicalPath typical_path(const CompiledMap& m, std::int32_t from, std::int32_t to, std::vector<int> nodes,
                                double weight) {
  TypicalPath p;
  p.from = from;
  p.to = to;
  p.weight = weight;
  for (int i : nodes) {
    p.nodes.emplace_back(i);
    p.points.push_back(m.nodes[static_cast<std::size_t>(i)].position);
  }
  return p;
}

// `range_m` is the robot's view distance (O_k and the FOV sets follow it);
// a short range and a poor detector make searches long.
inline CompiledMap loop_map(double range_m = 10.0, double false_negative_near = 0.05,
                            double false_negative_far = 0.15) {
  CompiledMap m;
  m.format_version = 1;
  m.parameters.robot.range_m = range_m;
  m.parameters.sensor.false_negative_near = false_negative_near;
  m.parameters.sensor.false_negative_far = false_negative_far;
  OccupancyGrid& g = m.grid;
  g.width_cells = 48;
  g.height_cells = 36;
  g.resolution_m = 0.25;
  g.cells.assign(static_cast<std::size_t>(g.width_cells * g.height_cells), CellState::kOccupied);
  for (int y = 1; y < g.height_cells - 1; ++y) {
    for (int x = 1; x < g.width_cells - 1; ++x) {
      const double cx = g.cell_center_x_m(x), cy = g.cell_center_y_m(y);
      const bool block = cx > 3.0 && cx < 9.0 && cy > 3.0 && cy < 6.0;
      const bool cross = cx > 5.25 && cx < 6.75;
      const bool slit = cx < 5.25 && cy > 4.25 && cy < 4.75;
      if (!block || cross || slit) g.cells[g.index(x, y)] = CellState::kFree;
    }
  }
  auto node = [&](double x, double y, NodeKind kind = NodeKind::kCorridor) {
    GraphNode n;
    n.position = {x, y};
    n.kind = kind;
    n.clearance_m = 1.0;
    m.nodes.push_back(n);
  };
  for (int i = 0; i <= 6; ++i) node(1.5 + 1.5 * i, 1.5);   // 0-6
  for (int i = 1; i <= 3; ++i) node(10.5, 1.5 + 1.5 * i);  // 7-9
  for (int i = 0; i <= 6; ++i) node(10.5 - 1.5 * i, 7.5);  // 10-16
  for (int i = 1; i <= 3; ++i) node(1.5, 7.5 - 1.5 * i);   // 17-19
  for (int i = 1; i <= 3; ++i) node(6.0, 1.5 + 1.5 * i);   // 20-22 (cross corridor)
  node(3.75, 4.5);                                         // 23 (slit)
  for (int i = 0; i < 20; ++i) add_edge(m, i, (i + 1) % 20);
  add_edge(m, 3, 20);
  add_edge(m, 20, 21);
  add_edge(m, 21, 22);
  add_edge(m, 22, 13);
  add_edge(m, 18, 23, false);
  add_edge(m, 23, 21, false);
  const char* names[] = {"a", "b", "c", "d"};
  const int dest_nodes[] = {0, 6, 10, 16};
  for (int d = 0; d < 4; ++d) {
    m.destinations.push_back({names[d], NodeId(dest_nodes[d])});
    m.nodes[static_cast<std::size_t>(dest_nodes[d])].kind = NodeKind::kDestination;
    m.nodes[static_cast<std::size_t>(dest_nodes[d])].name = names[d];
  }
  for (int k : {3, 13}) m.nodes[static_cast<std::size_t>(k)].kind = NodeKind::kJunction;
  derive_tables(m);

  PersonModel& person = m.person;
  person.human = m.parameters.human;
  person.transition.assign(4, std::vector<double>(4, 1.0 / 3.0));
  for (int d = 0; d < 4; ++d) person.transition[static_cast<std::size_t>(d)][static_cast<std::size_t>(d)] = 0.0;
  auto ring = [](int from, int to, int dir) {  // ring nodes from -> to, dir +1 ccw, -1 cw
    std::vector<int> out{from};
    for (int k = from; k != to;) {
      k = (k + dir + 20) % 20;
      out.push_back(k);
    }
    return out;
  };
  for (int a = 0; a < 4; ++a) {
    for (int b = 0; b < 4; ++b) {
      if (a == b) continue;
      const std::vector<int> ccw = ring(dest_nodes[a], dest_nodes[b], +1);
      const std::vector<int> cw = ring(dest_nodes[a], dest_nodes[b], -1);
      const bool ccw_shorter = ccw.size() <= cw.size();
      person.paths.push_back(typical_path(m, a, b, ccw, ccw_shorter ? 2.0 : 1.0));
      person.paths.push_back(typical_path(m, a, b, cw, ccw_shorter ? 1.0 : 2.0));
    }
  }
  person.paths.push_back(typical_path(m, 0, 2, {0, 1, 2, 3, 20, 21, 22, 13, 12, 11, 10}, 2.0));
  person.paths.push_back(typical_path(m, 2, 0, {10, 11, 12, 13, 22, 21, 20, 3, 2, 1, 0}, 2.0));
  person.paths.push_back(typical_path(m, 3, 1, {16, 17, 18, 23, 21, 20, 3, 4, 5, 6}, 1.0));
  person.paths.push_back(typical_path(m, 1, 3, {6, 5, 4, 3, 20, 21, 23, 18, 17, 16}, 1.0));
  return m;
}

}  // namespace foresight::test
