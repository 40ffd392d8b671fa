#pragma once
// Checks of a compiled graph against its grid, written apart from the
// compiler (only the shared distance transform is reused): walkable cells
// and regions are recomputed here, edge paths sampled densely, coverage
// measured by an own Dijkstra. Used on every shipped and real map
// (graph_invariants_test.cpp) and on generated noisy maps (noisy_maps_test.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <numeric>
#include <queue>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "foresight/runtime/core/clearance_field.hpp"
#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/core/robot_footprint.hpp"

namespace foresight::test {

// 4-connected regions of the cells where a body of `radius_m` fits,
// restricted to cells with within[c] >= 0 when given; regions smaller than
// min_area_m2 get -1. The conventions of docs/map-compiler.md: a person
// (exact = false) fits where the cell centre is radius_m from every
// non-free cell's centre of the map; the robot (exact = true) where it is
// radius_m from every non-free cell's square, the map border included.
inline std::vector<std::int32_t> fitting_regions(const CompiledMap& m, double radius_m, double min_area_m2, bool exact,
                                                 const std::vector<std::int32_t>* within = nullptr) {
  const OccupancyGrid& g = m.grid;
  const ClearanceField field(g, /*border_is_obstacle=*/exact);
  std::vector<char> fits(g.cell_count(), 0);
  for (int y = 0; y < g.height_cells; ++y) {
    for (int x = 0; x < g.width_cells; ++x) {
      const std::size_t c = g.index(x, y);
      const double slack = exact ? 0.0 : 0.5 * g.resolution_m;
      fits[c] =
          g.is_free(x, y) && field.cell_clearance_m(x, y) + slack >= radius_m - 1e-6 && (!within || (*within)[c] >= 0);
    }
  }
  std::vector<std::int32_t> label(g.cell_count(), -1);
  std::int32_t next = 0;
  const double cell_area = g.resolution_m * g.resolution_m;
  for (std::size_t start = 0; start < fits.size(); ++start) {
    if (!fits[start] || label[start] != -1) continue;
    std::vector<std::size_t> members{start};
    label[start] = -2;
    for (std::size_t i = 0; i < members.size(); ++i) {
      const int x = static_cast<int>(members[i] % g.width_cells), y = static_cast<int>(members[i] / g.width_cells);
      const int nx[4] = {x + 1, x - 1, x, x}, ny[4] = {y, y, y + 1, y - 1};
      for (int k = 0; k < 4; ++k) {
        if (!g.in_bounds(nx[k], ny[k])) continue;
        const std::size_t n = g.index(nx[k], ny[k]);
        if (fits[n] && label[n] == -1) {
          label[n] = -2;
          members.push_back(n);
        }
      }
    }
    const bool keep = static_cast<double>(members.size()) * cell_area >= min_area_m2 - 1e-9;
    for (std::size_t c : members) label[c] = keep ? next : -3;
    next += keep ? 1 : 0;
  }
  for (auto& l : label) l = l < 0 ? -1 : l;
  return label;
}

inline std::vector<std::int32_t> walkable_regions_of(const CompiledMap& m) {
  return fitting_regions(m, m.parameters.human.radius_m, m.parameters.cleanup.min_region_area_m2, /*exact=*/false);
}

inline double robot_radius_of(const CompiledMap& m) { return inscribed_robot_radius_m(m.parameters.robot); }

inline std::size_t cell_of(const CompiledMap& m, Point2 p) {
  return m.grid.index(m.grid.world_to_cell_x(p.x_m), m.grid.world_to_cell_y(p.y_m));
}

// Every node on a walkable cell of a kept region.
inline testing::AssertionResult nodes_on_walkable_cells(const CompiledMap& m) {
  const auto regions = walkable_regions_of(m);
  for (std::size_t k = 0; k < m.nodes.size(); ++k) {
    const Point2 p = m.nodes[k].position;
    const int x = m.grid.world_to_cell_x(p.x_m), y = m.grid.world_to_cell_y(p.y_m);
    if (!m.grid.in_bounds(x, y) || regions[m.grid.index(x, y)] < 0) {
      return testing::AssertionFailure() << "node " << k << " at (" << p.x_m << ", " << p.y_m
                                         << ") is outside every walkable region";
    }
  }
  return testing::AssertionSuccess();
}

// Every edge has a path from u to v of its length; sampled every 1/8 cell
// it stays on free cells where the person fits; a robot-passable edge's
// samples also lie on cells where the robot fits, and closer to an obstacle
// than the robot's radius (exact distance) by at most the dip of a step
// between neighbouring cell centres (docs/map-compiler.md); no edge is too
// narrow for both.
inline testing::AssertionResult edge_paths_follow_free_space(const CompiledMap& m) {
  const OccupancyGrid& g = m.grid;
  const ClearanceField field(g, /*border_is_obstacle=*/false), exact(g);
  const double human = m.parameters.human.radius_m, robot = robot_radius_of(m);
  auto person_fits = [&](double x_m, double y_m) {
    const int x = g.world_to_cell_x(x_m), y = g.world_to_cell_y(y_m);
    return g.is_free(x, y) && field.cell_clearance_m(x, y) + 0.5 * g.resolution_m >= human - 1e-6;
  };
  auto robot_fits = [&](double x_m, double y_m) {
    const int x = g.world_to_cell_x(x_m), y = g.world_to_cell_y(y_m);
    const double dip = robot - std::sqrt(std::max(0.0, robot * robot - std::pow(0.8 * g.resolution_m, 2)));
    return g.is_free(x, y) && exact.cell_clearance_m(x, y) >= robot - 1e-6 &&
           exact.point_clearance_m({x_m, y_m}, robot) >= robot - dip - 1e-9;
  };
  for (std::size_t i = 0; i < m.edges.size(); ++i) {
    const GraphEdge& e = m.edges[i];
    if (!e.human_passable && !e.robot_passable) return testing::AssertionFailure() << "edge " << i << " is impassable";
    if (e.path.size() < 2) return testing::AssertionFailure() << "edge " << i << " has no path";
    const Point2 u = m.nodes[e.u.index()].position, v = m.nodes[e.v.index()].position;
    if (e.path.front().x_m != u.x_m || e.path.front().y_m != u.y_m || e.path.back().x_m != v.x_m ||
        e.path.back().y_m != v.y_m) {
      return testing::AssertionFailure() << "edge " << i << "'s path does not run from u to v";
    }
    double length = 0.0;
    for (std::size_t k = 1; k < e.path.size(); ++k) {
      const Point2 a = e.path[k - 1], b = e.path[k];
      const double d = std::hypot(b.x_m - a.x_m, b.y_m - a.y_m);
      length += d;
      const int samples = std::max(1, static_cast<int>(std::ceil(d / (g.resolution_m / 8.0))));
      for (int s = 0; s <= samples; ++s) {
        const double t = static_cast<double>(s) / samples;
        // The end point exactly (a + (b - a) rounds, and a node may sit on a cell corner).
        const double x = s == samples ? b.x_m : a.x_m + t * (b.x_m - a.x_m);
        const double y = s == samples ? b.y_m : a.y_m + t * (b.y_m - a.y_m);
        if (!person_fits(x, y) || (e.robot_passable && !robot_fits(x, y))) {
          const int cx = g.world_to_cell_x(x), cy = g.world_to_cell_y(y);
          return testing::AssertionFailure()
                 << "edge " << i << (e.robot_passable ? " (robot)" : " (human-only)")
                 << " leaves the cells where it fits at (" << x << ", " << y << "), cell (" << cx << ", " << cy << ")"
                 << (g.is_free(cx, cy) ? " free, exact clearance " : " not free")
                 << (g.is_free(cx, cy) ? std::to_string(exact.point_clearance_m({x, y}, 1.0)) : "");
        }
      }
    }
    if (std::abs(length - e.length_m) > 1e-6 * std::max(1.0, length)) {
      return testing::AssertionFailure() << "edge " << i << " length " << e.length_m << " != path " << length;
    }
  }
  return testing::AssertionSuccess();
}

// Components of the graph over edges with `passable(e)`.
template <typename Passable>
std::vector<std::size_t> graph_components(const CompiledMap& m, Passable&& passable) {
  std::vector<std::size_t> parent(m.nodes.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](std::size_t v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  for (const GraphEdge& e : m.edges) {
    if (passable(e)) parent[find(e.u.index())] = find(e.v.index());
  }
  for (std::size_t k = 0; k < parent.size(); ++k) parent[k] = find(k);
  return parent;
}

// Each region (labels >= 0) holds at least one node, and its nodes form one
// component of the graph over `passable` edges.
template <typename Passable>
testing::AssertionResult one_component_per_region(const CompiledMap& m, const std::vector<std::int32_t>& regions,
                                                  Passable&& passable, const char* what) {
  const auto component = graph_components(m, passable);
  std::map<std::int32_t, std::set<std::size_t>> per_region;
  for (std::size_t k = 0; k < m.nodes.size(); ++k) {
    const std::int32_t r = regions[cell_of(m, m.nodes[k].position)];
    if (r >= 0) per_region[r].insert(component[k]);
  }
  std::int32_t count = 0;
  for (std::int32_t r : regions) count = std::max(count, r + 1);
  for (std::int32_t r = 0; r < count; ++r) {
    auto it = per_region.find(r);
    if (it == per_region.end()) return testing::AssertionFailure() << what << " region " << r << " holds no node";
    if (it->second.size() != 1) {
      return testing::AssertionFailure() << what << " region " << r << " splits into " << it->second.size()
                                         << " graph components";
    }
  }
  return testing::AssertionSuccess();
}

inline testing::AssertionResult one_human_component_per_walkable_region(const CompiledMap& m) {
  return one_component_per_region(
      m, walkable_regions_of(m), [](const GraphEdge& e) { return e.human_passable; }, "walkable");
}

inline testing::AssertionResult one_robot_component_per_robot_region(const CompiledMap& m) {
  const auto walkable = walkable_regions_of(m);
  const auto robot =
      fitting_regions(m, robot_radius_of(m), m.parameters.cleanup.min_region_area_m2, /*exact=*/true, &walkable);
  return one_component_per_region(
      m, robot, [](const GraphEdge& e) { return e.robot_passable; }, "robot");
}

// Every walkable cell lies within 1.5 node spacings (geodesic, through its
// own region) of a node of that region, and cell_to_node gives it a node of
// its own region.
inline testing::AssertionResult walkable_cells_near_own_nodes(const CompiledMap& m, double* worst_m = nullptr) {
  const OccupancyGrid& g = m.grid;
  const auto regions = walkable_regions_of(m);
  std::vector<double> dist(g.cell_count(), INFINITY);
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
  for (const auto& n : m.nodes) {
    const std::size_t c = cell_of(m, n.position);
    if (regions[c] < 0) continue;
    dist[c] = 0.0;
    q.push({0.0, c});
  }
  auto in_region = [&](int x, int y, std::int32_t r) { return g.in_bounds(x, y) && regions[g.index(x, y)] == r; };
  while (!q.empty()) {
    const auto [d, c] = q.top();
    q.pop();
    if (d > dist[c]) continue;
    const int x = static_cast<int>(c % g.width_cells), y = static_cast<int>(c / g.width_cells);
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if ((!dx && !dy) || !in_region(x + dx, y + dy, regions[c])) continue;
        if (dx && dy && (!in_region(x + dx, y, regions[c]) || !in_region(x, y + dy, regions[c]))) continue;
        const double nd = d + g.resolution_m * ((dx && dy) ? std::sqrt(2.0) : 1.0);
        const std::size_t n = g.index(x + dx, y + dy);
        if (nd < dist[n]) {
          dist[n] = nd;
          q.push({nd, n});
        }
      }
    }
  }
  double worst = 0.0;
  for (std::size_t c = 0; c < g.cell_count(); ++c) {
    if (regions[c] < 0) continue;
    const std::int32_t node = m.cell_to_node[c];
    if (node < 0) return testing::AssertionFailure() << "walkable cell " << c << " maps to no node";
    if (regions[cell_of(m, m.nodes[static_cast<std::size_t>(node)].position)] != regions[c]) {
      return testing::AssertionFailure() << "walkable cell " << c << " maps to node " << node << " of another region";
    }
    worst = std::max(worst, dist[c]);
  }
  if (worst_m) *worst_m = worst;
  if (worst > 1.5 * m.parameters.graph.node_spacing_m + 1e-9) {
    return testing::AssertionFailure() << "a walkable cell is " << worst << " m from the nearest node of its region";
  }
  return testing::AssertionSuccess();
}

// No two nodes joined by an edge shorter than half a node spacing, unless
// both are destinations (the compiler merges such clusters).
inline testing::AssertionResult no_clustered_nodes(const CompiledMap& m) {
  for (std::size_t i = 0; i < m.edges.size(); ++i) {
    const GraphEdge& e = m.edges[i];
    const bool both_fixed =
        m.nodes[e.u.index()].kind == NodeKind::kDestination && m.nodes[e.v.index()].kind == NodeKind::kDestination;
    if (!both_fixed && e.length_m < 0.5 * m.parameters.graph.node_spacing_m) {
      return testing::AssertionFailure() << "edge " << i << " joins nodes " << e.u.value << " and " << e.v.value
                                         << " only " << e.length_m << " m apart";
    }
  }
  return testing::AssertionSuccess();
}

}  // namespace foresight::test
