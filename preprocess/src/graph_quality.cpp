#include "foresight/preprocess/graph_quality.hpp"

#include <algorithm>
#include <map>
#include <numeric>
#include <set>

#include "number_text.hpp"

namespace foresight {
namespace {

using detail::number_text;

std::size_t find(std::vector<std::size_t>& parent, std::size_t v) {
  while (parent[v] != v) v = parent[v] = parent[parent[v]];
  return v;
}

}  // namespace

GraphQuality measure_graph_quality(const CompiledMap& map, const WalkableRegions& regions, double max_cell_to_node_m) {
  GraphQuality q;
  const OccupancyGrid& g = map.grid;
  const std::size_t n = map.nodes.size();
  q.walkable_regions = regions.count();
  q.robot_regions = regions.robot_region_count;
  q.max_cell_to_node_m = max_cell_to_node_m;
  std::vector<std::size_t> human(n), robot(n);
  std::iota(human.begin(), human.end(), 0);
  std::iota(robot.begin(), robot.end(), 0);
  for (const GraphEdge& e : map.edges) {
    if (e.human_passable) human[find(human, e.u.index())] = find(human, e.v.index());
    if (e.robot_passable) robot[find(robot, e.u.index())] = find(robot, e.v.index());
    if (!e.human_passable && !e.robot_passable) ++q.impassable_edges;
  }
  std::map<std::size_t, std::size_t> human_sizes;
  std::map<std::int32_t, std::set<std::size_t>> region_components, robot_region_components;
  std::set<std::size_t> robot_roots;
  for (std::size_t k = 0; k < n; ++k) {
    ++human_sizes[find(human, k)];
    const Point2 p = map.nodes[k].position;
    const int x = g.world_to_cell_x(p.x_m), y = g.world_to_cell_y(p.y_m);
    const std::size_t c = g.in_bounds(x, y) ? g.index(x, y) : 0;
    const std::int32_t region = g.in_bounds(x, y) ? regions.region[c] : -1;
    if (region < 0) {
      ++q.nodes_outside_walkable;
      continue;
    }
    region_components[region].insert(find(human, k));
    const std::int32_t robot_region = regions.robot_region[c];
    if (robot_region >= 0) {
      robot_region_components[robot_region].insert(find(robot, k));
      robot_roots.insert(find(robot, k));
    }
  }
  q.human_components = static_cast<std::int32_t>(human_sizes.size());
  q.robot_components = static_cast<std::int32_t>(robot_roots.size());
  for (const auto& [region, roots] : region_components) q.regions_with_split_graph += roots.size() > 1 ? 1 : 0;
  for (const auto& [region, roots] : robot_region_components)
    q.robot_regions_with_split_graph += roots.size() > 1 ? 1 : 0;
  std::size_t largest = 0;
  for (const auto& [root, size] : human_sizes) largest = std::max(largest, size);
  q.largest_component_node_share = n ? static_cast<double>(largest) / static_cast<double>(n) : 0.0;
  return q;
}

std::vector<std::pair<std::string, std::string>> quality_manifest(const GraphQuality& q) {
  return {
      {"quality.walkable_regions", std::to_string(q.walkable_regions)},
      {"quality.robot_regions", std::to_string(q.robot_regions)},
      {"quality.human_components", std::to_string(q.human_components)},
      {"quality.robot_components", std::to_string(q.robot_components)},
      {"quality.regions_with_split_graph", std::to_string(q.regions_with_split_graph)},
      {"quality.robot_regions_with_split_graph", std::to_string(q.robot_regions_with_split_graph)},
      {"quality.largest_component_node_share", number_text(q.largest_component_node_share)},
      {"quality.impassable_edges", std::to_string(q.impassable_edges)},
      {"quality.nodes_outside_walkable", std::to_string(q.nodes_outside_walkable)},
      {"quality.max_cell_to_node_m", number_text(q.max_cell_to_node_m)},
      {"quality.cleanup.specks_ignored", std::to_string(q.specks_ignored)},
      {"quality.cleanup.speck_area_m2", number_text(q.speck_area_m2)},
      {"quality.cleanup.pockets_dropped", std::to_string(q.pockets_dropped)},
      {"quality.cleanup.pocket_area_m2", number_text(q.pocket_area_m2)},
      {"quality.cleanup.narrow_free_area_m2", number_text(q.narrow_free_area_m2)},
      {"quality.cleanup.unknown_specks_filled", std::to_string(q.unknown_specks_filled)},
      {"quality.cleanup.unknown_cells_read_as_free", std::to_string(q.unknown_cells_read_as_free)},
      {"quality.cleanup.destinations_moved", std::to_string(q.destinations_moved)},
  };
}

}  // namespace foresight
