#include "foresight/preprocess/compile_map.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "foresight/planning/distance_tables.hpp"
#include "foresight/planning/person_model_builder.hpp"
#include "foresight/planning/route_edges.hpp"
#include "foresight/runtime/clearance_field.hpp"
#include "foresight/preprocess/free_components.hpp"
#include "foresight/runtime/artifact.hpp"
#include "foresight/runtime/checksum.hpp"
#include "foresight/runtime/fov_sets.hpp"
#include "foresight/runtime/grid_line_of_sight.hpp"
#include "foresight/runtime/input_error.hpp"
#include "free_space_geometry.hpp"
#include "graph_builder.hpp"

namespace foresight {
namespace {

constexpr std::uint64_t kEdgeRouteSeed = 1;

class StageTimer {
 public:
  StageTimer(ProgressSink& progress, CompileReport* report) : progress_(progress), report_(report) {}
  void start(const char* stage) {
    stage_ = stage;
    progress_.report(stage_, 0.0);
    t0_ = std::chrono::steady_clock::now();
  }
  void stop() {
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    progress_.report(stage_, 1.0);
    if (report_) report_->stage_seconds.emplace_back(stage_, s);
  }

 private:
  ProgressSink& progress_;
  CompileReport* report_;
  const char* stage_ = "";
  std::chrono::steady_clock::time_point t0_;
};

std::string format_point(Point2 p) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "(%.2f, %.2f)", p.x_m, p.y_m);
  return buf;
}

std::string number(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

// Destinations must sit in free space of a kept component.
std::vector<detail::FixedNode> checked_destinations(const Scenario& scenario, const OccupancyGrid& grid,
                                                    const FreeComponents& components) {
  std::vector<detail::FixedNode> fixed;
  const std::string file = scenario.source_path.empty() ? scenario.map_path : scenario.source_path;
  for (std::size_t i = 0; i < scenario.destinations.size(); ++i) {
    const auto& d = scenario.destinations[i];
    const std::string field = "destinations[" + std::to_string(i) + "] (" + d.name + ")";
    const int x = grid.world_to_cell_x(d.position.x_m), y = grid.world_to_cell_y(d.position.y_m);
    if (!grid.in_bounds(x, y)) {
      throw InputError(file, field, format_point(d.position) + " is outside the map (" + number(grid.origin_x_m) +
                                        ".." + number(grid.origin_x_m + grid.width_m()) + " x " +
                                        number(grid.origin_y_m) + ".." + number(grid.origin_y_m + grid.height_m()) +
                                        " m)");
    }
    if (grid.at(x, y) == CellState::kOccupied) throw InputError(file, field, format_point(d.position) + " is inside a wall");
    if (grid.at(x, y) == CellState::kUnknown) throw InputError(file, field, format_point(d.position) + " is in unknown space");
    if (!components.kept(grid.index(x, y))) {
      throw InputError(file, field, format_point(d.position) + " is in a free pocket smaller than graph.min_component_area_m2");
    }
    fixed.push_back({d.name, d.position});
  }
  return fixed;
}

// Scenario names -> destination indices, then build_person_model (given
// paths mapped onto the graph, missing ones generated).
PersonModel person_model_from_scenario(const CompiledMap& map, const Scenario& scenario) {
  const std::string file = scenario.source_path.empty() ? scenario.map_path : scenario.source_path;
  auto index_of = [&](const std::string& name, const std::string& field) {
    for (std::size_t i = 0; i < map.destinations.size(); ++i) {
      if (map.destinations[i].name == name) return static_cast<std::int32_t>(i);
    }
    throw InputError(file, field, "unknown destination '" + name + "'");
  };
  PersonModelInput input;
  input.human = scenario.parameters.human;
  for (const auto& t : scenario.transitions) {
    input.transitions.push_back({index_of(t.from, "transitions." + t.from), index_of(t.to, "transitions." + t.from + "." + t.to),
                                 t.probability});
  }
  for (std::size_t i = 0; i < scenario.paths.size(); ++i) {
    const auto& p = scenario.paths[i];
    const std::string field = "paths[" + std::to_string(i) + "]";
    input.paths.push_back({index_of(p.from, field + ".from"), index_of(p.to, field + ".to"), p.weight, p.points});
  }
  try {
    return build_person_model(map, input, PathGenerationOptions{});
  } catch (const std::invalid_argument& e) {
    throw InputError(file, "paths", e.what());
  }
}

}  // namespace

CompiledMap compile_map(const LoadedMap& map, const Scenario& scenario, const CompileOptions& options,
                        ProgressSink& progress, CompileReport* report) {
  CompileReport local;
  if (!report) report = &local;
  StageTimer timer(progress, report);
  const OccupancyGrid& grid = map.grid;
  const AgentParameters& params = scenario.parameters;

  timer.start("free space");
  const FreeComponents components = label_free_components(grid, params.graph.min_component_area_m2);
  if (components.count() == 0) {
    throw InputError(map.source_path, "image",
                     "no free-space region of at least graph.min_component_area_m2 = " +
                         number(params.graph.min_component_area_m2) + " m2");
  }
  const auto fixed = checked_destinations(scenario, grid, components);
  const ClearanceField clearance(grid);
  auto traced = detail::trace_free_space_rings(grid, components);
  const detail::FreeSpaceGeometry geometry =
      detail::simplify_free_space(std::move(traced), params.graph.simplify_tolerance_cells * grid.resolution_m);
  report->traced_vertices = geometry.traced_vertex_count;
  report->simplified_vertices = geometry.simplified_vertex_count;
  timer.stop();

  timer.start("skeleton");
  const auto skeleton = detail::medial_axis(geometry, grid, components);
  report->skeleton_segments = skeleton.size();
  timer.stop();

  timer.start("graph");
  detail::BuiltGraph graph = detail::build_graph(grid, components, clearance, skeleton, fixed, params);
  report->skeleton_vertices = graph.skeleton_vertices;
  report->coverage_nodes = graph.coverage_nodes;
  report->bridge_nodes = graph.bridge_nodes;
  report->max_cell_to_node_m = graph.max_cell_to_node_m;
  timer.stop();

  // Robot passability for polygon footprints and every edge's route (OMPL);
  // a fixed seed, recorded in the manifest: the artifact depends on nothing else.
  timer.start("edge routes");
  EdgeRoutingOptions routing;
  routing.threads = options.threads;
  routing.seed = kEdgeRouteSeed;
  EdgeRoutingReport routing_report;
  std::vector<EdgeRoute> edge_routes =
      route_edges(clearance, graph.nodes, graph.edges, params.robot, routing, progress, &routing_report);
  timer.stop();

  CompiledMap out;
  out.format_version = kArtifactFormatVersion;
  out.parameters = params;
  out.grid = grid;
  out.nodes = std::move(graph.nodes);
  out.edges = std::move(graph.edges);
  out.edge_routes = std::move(edge_routes);
  out.cell_to_node = std::move(graph.cell_to_node);
  for (std::size_t i = 0; i < fixed.size(); ++i) out.destinations.push_back({fixed[i].name, NodeId(static_cast<std::int32_t>(i))});
  out.component_count = components.count();
  out.node_component.resize(out.nodes.size());
  for (std::size_t i = 0; i < out.nodes.size(); ++i) {
    const auto& p = out.nodes[i].position;
    out.node_component[i] = components.label[grid.index(grid.world_to_cell_x(p.x_m), grid.world_to_cell_y(p.y_m))];
  }
  out.rebuild_adjacency();

  timer.start("visibility");
  std::vector<Point2> positions;
  for (const auto& n : out.nodes) positions.push_back(n.position);
  auto visibility = detail::compute_visibility(geometry, positions, params.robot.range_m);
  out.visible_nodes.resize(out.nodes.size());
  out.visibility_polygons.resize(out.nodes.size());
  for (std::size_t k = 0; k < out.nodes.size(); ++k) {
    if (visibility[k].polygon.empty()) {
      // Simplification moved the boundary past this node: fall back to grid rays.
      ++report->visibility_fallback_nodes;
      for (std::size_t j = 0; j < out.nodes.size(); ++j) {
        const double d = std::hypot(positions[j].x_m - positions[k].x_m, positions[j].y_m - positions[k].y_m);
        if (j == k || (d <= params.robot.range_m && grid_line_of_sight(grid, positions[k], positions[j]))) {
          out.visible_nodes[k].push_back(NodeId(static_cast<std::int32_t>(j)));
        }
      }
    } else {
      for (auto j : visibility[k].visible) out.visible_nodes[k].push_back(NodeId(j));
    }
    out.visibility_polygons[k] = std::move(visibility[k].polygon);
  }
  out.fov_nodes = fov_sets_from_visibility(out);
  timer.stop();

  timer.start("distances");
  out.robot_distance_m = all_pairs_distances(out.nodes, out.edges, Traveller::kRobot, options.threads);
  out.human_distance_m = all_pairs_distances(out.nodes, out.edges, Traveller::kHuman, options.threads);
  timer.stop();

  timer.start("person model");
  out.person = person_model_from_scenario(out, scenario);
  timer.stop();

  for (const auto& ring : geometry.rings) out.free_space_rings.push_back(ring);
  out.source_hash = fnv1a64(scenario.text, map.content_hash);
  out.manifest = {
      {"tool", std::string("foresight ") + FORESIGHT_VERSION},
      {"map", map.source_path},
      {"scenario", scenario.source_path},
      {"max_cell_to_node_m", number(report->max_cell_to_node_m)},
      {"traced_vertices", std::to_string(report->traced_vertices)},
      {"simplified_vertices", std::to_string(report->simplified_vertices)},
      {"skeleton_segments", std::to_string(report->skeleton_segments)},
      {"coverage_nodes", std::to_string(report->coverage_nodes)},
      {"bridge_nodes", std::to_string(report->bridge_nodes)},
      {"visibility_fallback_nodes", std::to_string(report->visibility_fallback_nodes)},
      {"footprint", params.robot.footprint.empty() ? "circle" : "polygon"},
      {"edge_route_seed", std::to_string(routing.seed)},
      {"edge_route_max_iterations", std::to_string(routing.planning.max_iterations)},
      {"edge_routes_straight", std::to_string(routing_report.straight)},
      {"edge_routes_planned", std::to_string(routing_report.planned)},
      {"edges_footprint_blocked", std::to_string(routing_report.footprint_blocked)},
      {"edge_routes_time_capped", std::to_string(routing_report.time_capped)},
  };
  return out;
}

CompiledMap compile_file(const std::string& path, const CompileOptions& options, ProgressSink& progress,
                         CompileReport* report) {
  const std::string ext = std::filesystem::path(path).extension().string();
  const bool yaml = ext == ".yaml" || ext == ".yml";
  Scenario scenario = yaml && is_scenario_file(path) ? load_scenario(path) : default_scenario(path);
  OctomapProjection projection;
  projection.z_min_m = scenario.octomap_z_min_m;
  projection.z_max_m = scenario.octomap_z_max_m;
  if (options.z_min_m) projection.z_min_m = *options.z_min_m;
  if (options.z_max_m) projection.z_max_m = *options.z_max_m;
  const LoadedMap map = load_map(scenario.map_path, projection);
  return compile_map(map, scenario, options, progress, report);
}

}  // namespace foresight
