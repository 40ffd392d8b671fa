#include "foresight/preprocess/compile_map.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "foresight/planning/routes/distance_tables.hpp"
#include "foresight/planning/routes/person_model_builder.hpp"
#include "foresight/planning/routes/route_edges.hpp"
#include "foresight/preprocess/free_components.hpp"
#include "foresight/preprocess/graph_quality.hpp"
#include "foresight/preprocess/map_cleanup.hpp"
#include "foresight/preprocess/walkable_regions.hpp"
#include "foresight/runtime/core/artifact.hpp"
#include "foresight/runtime/core/checksum.hpp"
#include "foresight/runtime/core/clearance_field.hpp"
#include "foresight/runtime/core/fov_sets.hpp"
#include "foresight/runtime/core/grid_line_of_sight.hpp"
#include "foresight/runtime/core/input_error.hpp"
#include "foresight/runtime/core/robot_footprint.hpp"
#include "free_space_geometry.hpp"
#include "graph_builder.hpp"
#include "map_frame.hpp"
#include "number_text.hpp"

namespace foresight {
namespace {

using detail::number_text;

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

std::string map_extent(const OccupancyGrid& grid) {
  if (grid.rotated()) {
    return number_text(grid.width_m()) + " x " + number_text(grid.height_m()) + " m from (" +
           number_text(grid.origin_x_m) + ", " + number_text(grid.origin_y_m) + "), turned by " +
           number_text(grid.origin_yaw_rad) + " rad";
  }
  return number_text(grid.origin_x_m) + ".." + number_text(grid.origin_x_m + grid.width_m()) + " x " +
         number_text(grid.origin_y_m) + ".." + number_text(grid.origin_y_m + grid.height_m()) + " m";
}

// Destinations must sit in free space of a kept component. One where a
// person does not quite fit (against a wall, in a niche) moves to the
// nearest walkable cell in sight within kDestinationSnapM. The scenario's
// positions are world positions; `grid` is in its own frame (yaw 0), turned
// in the world as `world_frame` says; the fixed nodes come back in the grid
// frame, where the graph is built, and messages name the world positions.
constexpr double kDestinationSnapM = 1.0;

std::vector<detail::FixedNode> checked_destinations(const Scenario& scenario, const OccupancyGrid& grid,
                                                    const OccupancyGrid& world_frame, const FreeComponents& components,
                                                    const WalkableRegions& regions, std::size_t* moved) {
  std::vector<detail::FixedNode> fixed;
  const std::string file = scenario.source_path.empty() ? scenario.map_path : scenario.source_path;
  const double human_radius_m = scenario.parameters.human.radius_m;
  for (std::size_t i = 0; i < scenario.destinations.size(); ++i) {
    const auto& d = scenario.destinations[i];
    const std::string field = "destinations[" + std::to_string(i) + "] (" + d.name + ")";
    const Point2 at = detail::grid_frame_position(world_frame, d.position);
    const CellCoord cell = grid.cell_of(at);
    const int x = cell.x, y = cell.y;
    if (!grid.in_bounds(x, y)) {
      throw InputError(file, field, format_point(d.position) + " is outside the map (" + map_extent(world_frame) + ")");
    }
    if (grid.at(x, y) == CellState::kOccupied)
      throw InputError(file, field, format_point(d.position) + " is inside a wall");
    if (grid.at(x, y) == CellState::kUnknown)
      throw InputError(file, field, format_point(d.position) + " is in unknown space");
    if (!components.kept(grid.index(x, y))) {
      throw InputError(file, field,
                       format_point(d.position) + " is in a free pocket smaller than graph.min_component_area_m2");
    }
    if (regions.walkable(grid.index(x, y))) {
      fixed.push_back({d.name, at});
      continue;
    }
    const int r = static_cast<int>(std::ceil(kDestinationSnapM / grid.resolution_m));
    double best_m = INFINITY;
    Point2 best{};
    for (int cy = y - r; cy <= y + r; ++cy) {
      for (int cx = x - r; cx <= x + r; ++cx) {
        if (!grid.in_bounds(cx, cy) || !regions.walkable(grid.index(cx, cy))) continue;
        const Point2 c = grid.cell_center(cx, cy);
        const double m = distance_m(c, at);
        if (m < best_m && m <= kDestinationSnapM && grid_line_of_sight(grid, at, c)) {
          best_m = m;
          best = c;
        }
      }
    }
    if (!std::isfinite(best_m)) {
      const bool fits = body_fits_cell(ClearanceField(grid, /*border_is_obstacle=*/false), x, y, human_radius_m);
      throw InputError(
          file, field,
          format_point(d.position) + (fits ? " is in a walkable pocket smaller than cleanup.min_region_area_m2 = " +
                                                 number_text(scenario.parameters.cleanup.min_region_area_m2) + " m2"
                                           : " is where a person (human.radius_m = " + number_text(human_radius_m) +
                                                 ") does not fit, and no walkable cell is within " +
                                                 number_text(kDestinationSnapM) + " m in sight"));
    }
    ++*moved;
    fixed.push_back({d.name, best});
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
    input.transitions.push_back({index_of(t.from, "transitions." + t.from),
                                 index_of(t.to, "transitions." + t.from + "." + t.to), t.probability});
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

// Refuses a graph whose distance tables would not fit the limits, before
// they are allocated (8 N^2 bytes).
void check_graph_size(std::size_t node_count, std::int64_t cells, const Scenario& scenario,
                      const CompileOptions& options) {
  const ResourceLimits& limits = options.limits;
  const auto n = static_cast<std::int64_t>(node_count);
  const std::string file = scenario.source_path.empty() ? scenario.map_path : scenario.source_path;
  const std::string hint = " (raise graph.node_spacing_m, compile a coarser map, or raise the limit)";
  if (n > limits.max_graph_nodes) {
    throw InputError(file, "graph",
                     "the graph would have " + std::to_string(n) + " nodes, more than the limit of " +
                         std::to_string(limits.max_graph_nodes) + hint);
  }
  const bool dense = stores_dense_distances(node_count, options);
  const std::int64_t bytes = distance_table_bytes(n);
  if (dense && bytes > limits.max_distance_table_bytes) {
    throw InputError(file, "graph",
                     "the distance tables of " + std::to_string(n) + " nodes would take " +
                         std::to_string(bytes >> 20) + " MiB, more than the limit of " +
                         std::to_string(limits.max_distance_table_bytes >> 20) + " MiB" + hint);
  }
  const std::int64_t need = compile_memory_estimate_bytes(cells, dense ? n : 0);
  if (need > limits.max_compile_memory_bytes) {
    throw InputError(file, "graph",
                     "compiling " + std::to_string(n) + " nodes" + (dense ? " with dense distance tables" : "") +
                         " needs about " + std::to_string(need >> 20) + " MiB, more than the memory budget of " +
                         std::to_string(limits.max_compile_memory_bytes >> 20) + " MiB" +
                         (dense ? " (compile with --distance-tables on-demand, or raise --max-memory-mib)"
                                : " (raise --max-memory-mib)"));
  }
}

}  // namespace

bool stores_dense_distances(std::size_t node_count, const CompileOptions& options) {
  switch (options.distance_tables) {
    case DistanceStorage::kDense:
      return true;
    case DistanceStorage::kOnDemand:
      return false;
    case DistanceStorage::kAuto:
      break;
  }
  return static_cast<std::int64_t>(node_count) <= options.dense_distance_max_nodes;
}

CompiledMap compile_map(const LoadedMap& map, const Scenario& scenario, const CompileOptions& options,
                        ProgressSink& progress, CompileReport* report) {
  CompileReport local;
  if (!report) report = &local;
  for (const std::string& file : {scenario.source_path, map.source_path, map.image_path}) {
    if (!file.empty() &&
        std::find(report->input_files.begin(), report->input_files.end(), file) == report->input_files.end()) {
      report->input_files.push_back(file);
    }
  }
  StageTimer timer(progress, report);
  const AgentParameters& params = scenario.parameters;

  {
    // The memory budget, before the grid stages allocate their per-cell fields.
    const auto cells = static_cast<std::int64_t>(map.grid.cells.size());
    const std::int64_t need = compile_memory_estimate_bytes(cells, 0);
    if (need > options.limits.max_compile_memory_bytes) {
      throw InputError(map.source_path, "image",
                       std::to_string(map.grid.width_cells) + " x " + std::to_string(map.grid.height_cells) +
                           " cells need about " + std::to_string(need >> 20) +
                           " MiB to compile, more than the memory budget of " +
                           std::to_string(options.limits.max_compile_memory_bytes >> 20) +
                           " MiB (raise --max-memory-mib, or use a coarser map)");
    }
  }
  timer.start("free space");
  // A rotated map compiles in its grid's own frame, where the grid is
  // axis-aligned, and turns into the world at the end (map_frame.hpp).
  OccupancyGrid grid = map.grid;
  grid.origin_yaw_rad = 0.0;
  GraphQuality quality;
  const UnknownCleanup unknown = apply_unknown_policy(grid, params.cleanup);
  quality.unknown_specks_filled = unknown.specks;
  quality.unknown_cells_read_as_free = unknown.cells_made_free;
  const FreeComponents components = label_free_components(grid, params.graph.min_component_area_m2);
  if (components.count() == 0) {
    throw InputError(map.source_path, "image",
                     "no free-space region of at least graph.min_component_area_m2 = " +
                         number_text(params.graph.min_component_area_m2) + " m2");
  }
  const ClearanceField clearance(grid);
  const WalkableRegions regions = label_walkable_regions(
      grid, params.human.radius_m, inscribed_robot_radius_m(params.robot), params.cleanup.min_region_area_m2);
  if (regions.count() == 0) {
    throw InputError(map.source_path, "image",
                     "no region where a person (human.radius_m = " + number_text(params.human.radius_m) +
                         ") fits of at least cleanup.min_region_area_m2 = " +
                         number_text(params.cleanup.min_region_area_m2) + " m2");
  }
  const double cell_area_m2 = grid.resolution_m * grid.resolution_m;
  quality.pockets_dropped = regions.dropped_regions;
  quality.pocket_area_m2 = static_cast<double>(regions.dropped_region_cells) * cell_area_m2;
  quality.narrow_free_area_m2 = static_cast<double>(regions.narrow_free_cells) * cell_area_m2;
  const auto fixed = checked_destinations(scenario, grid, map.grid, components, regions, &quality.destinations_moved);
  auto traced = detail::trace_free_space_rings(grid, components);
  const detail::FreeSpaceGeometry geometry =
      detail::simplify_free_space(std::move(traced), params.graph.simplify_tolerance_cells * grid.resolution_m);
  report->traced_vertices = geometry.traced_vertex_count;
  report->simplified_vertices = geometry.simplified_vertex_count;
  timer.stop();

  timer.start("skeleton");
  // The skeleton runs on the map without its specks (map_cleanup.hpp).
  const SpeckCleanup specks = remove_specks(grid, params.cleanup.speck_area_m2);
  quality.specks_ignored = specks.specks;
  quality.speck_area_m2 = static_cast<double>(specks.speck_cells) * cell_area_m2;
  std::vector<detail::SkeletonSegment> skeleton;
  if (specks.specks == 0) {
    skeleton = detail::medial_axis(geometry, grid, components);
  } else {
    const FreeComponents clean_components =
        label_free_components(specks.skeleton_grid, params.graph.min_component_area_m2);
    const detail::FreeSpaceGeometry clean_geometry =
        detail::simplify_free_space(detail::trace_free_space_rings(specks.skeleton_grid, clean_components),
                                    params.graph.simplify_tolerance_cells * grid.resolution_m);
    skeleton = detail::medial_axis(clean_geometry, specks.skeleton_grid, clean_components);
  }
  report->skeleton_segments = skeleton.size();
  timer.stop();

  timer.start("graph");
  detail::BuiltGraph graph = detail::build_graph(grid, regions, clearance, skeleton, fixed, params);
  check_graph_size(graph.nodes.size(), static_cast<std::int64_t>(grid.cells.size()), scenario, options);
  report->skeleton_vertices = graph.skeleton_vertices;
  report->coverage_nodes = graph.coverage_nodes;
  report->robot_region_nodes = graph.robot_region_nodes;
  report->merged_nodes = graph.merged_nodes;
  report->robot_detours = graph.robot_detours;
  report->robot_links = graph.robot_links;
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
  for (std::size_t i = 0; i < fixed.size(); ++i)
    out.destinations.push_back({fixed[i].name, NodeId(static_cast<std::int32_t>(i))});
  out.component_count = regions.count();
  out.node_component = std::move(graph.node_region);
  out.rebuild_adjacency();

  timer.start("visibility");
  std::vector<Point2> positions;
  for (const auto& n : out.nodes) positions.push_back(n.position);
  // Nodes deep inside free space skip point location: the simplified rings
  // lie within the simplification tolerance of the traced cell boundary, and
  // a node's clearance is its distance to the nearest non-free cell; two
  // cells of margin cover the half cell between a cell's centre and its edge.
  const double interior_m = (params.graph.simplify_tolerance_cells + 2.0) * grid.resolution_m;
  std::vector<char> interior(out.nodes.size(), 0);
  for (std::size_t k = 0; k < out.nodes.size(); ++k) interior[k] = out.nodes[k].clearance_m > interior_m ? 1 : 0;
  auto visibility = detail::compute_visibility(geometry, positions, params.robot.range_m, &interior);
  out.visible_nodes.resize(out.nodes.size());
  out.visibility_polygons.resize(out.nodes.size());
  for (std::size_t k = 0; k < out.nodes.size(); ++k) {
    if (visibility[k].polygon.empty()) {
      // Simplification moved the boundary past this node: fall back to grid rays.
      ++report->visibility_fallback_nodes;
      for (const std::int32_t j : visibility[k].in_range) {
        const auto jj = static_cast<std::size_t>(j);
        const double d = std::hypot(positions[jj].x_m - positions[k].x_m, positions[jj].y_m - positions[k].y_m);
        if (jj == k || (d <= params.robot.range_m && grid_line_of_sight(grid, positions[k], positions[jj]))) {
          out.visible_nodes[k].push_back(NodeId(j));
        }
      }
    } else {
      for (auto j : visibility[k].visible) out.visible_nodes[k].push_back(NodeId(j));
    }
    out.visibility_polygons[k] = std::move(visibility[k].polygon);
  }
  out.fov_nodes = fov_sets_from_visibility(out);
  timer.stop();

  const bool dense = stores_dense_distances(out.nodes.size(), options);
  if (dense) {
    timer.start("distances");
    out.robot_distance_m = all_pairs_distances(out.nodes, out.edges, Traveller::kRobot, options.threads);
    out.human_distance_m = all_pairs_distances(out.nodes, out.edges, Traveller::kHuman, options.threads);
    timer.stop();
  }

  timer.start("person model");
  out.person = person_model_from_scenario(out, detail::scenario_in_grid_frame(scenario, map.grid));
  timer.stop();

  for (const auto& ring : geometry.rings) out.free_space_rings.push_back(ring);
  out.source_hash = fnv1a64(scenario.text, map.content_hash);
  out.manifest = {
      {"tool", std::string("foresight ") + FORESIGHT_VERSION},
      {"map", map.source_path},
      {"scenario", scenario.source_path},
      {"max_cell_to_node_m", number_text(report->max_cell_to_node_m)},
      {"traced_vertices", std::to_string(report->traced_vertices)},
      {"simplified_vertices", std::to_string(report->simplified_vertices)},
      {"skeleton_segments", std::to_string(report->skeleton_segments)},
      {"coverage_nodes", std::to_string(report->coverage_nodes)},
      {"robot_region_nodes", std::to_string(report->robot_region_nodes)},
      {"merged_nodes", std::to_string(report->merged_nodes)},
      {"robot_detours", std::to_string(report->robot_detours)},
      {"robot_links", std::to_string(report->robot_links)},
      {"visibility_fallback_nodes", std::to_string(report->visibility_fallback_nodes)},
      {"footprint", params.robot.footprint.empty() ? "circle" : "polygon"},
      {"edge_route_seed", std::to_string(routing.seed)},
      {"edge_route_max_iterations", std::to_string(routing.planning.max_iterations)},
      {"edge_routes_straight", std::to_string(routing_report.straight)},
      {"edge_routes_planned", std::to_string(routing_report.planned)},
      {"edges_footprint_blocked", std::to_string(routing_report.footprint_blocked)},
      {"edge_routes_time_capped", std::to_string(routing_report.time_capped)},
      {"distance_tables", dense ? "dense" : "on-demand"},
  };
  const GraphQuality measured = measure_graph_quality(out, regions, graph.max_cell_to_node_m);
  quality = [&] {
    GraphQuality q = measured;
    q.specks_ignored = quality.specks_ignored;
    q.speck_area_m2 = quality.speck_area_m2;
    q.pockets_dropped = quality.pockets_dropped;
    q.pocket_area_m2 = quality.pocket_area_m2;
    q.narrow_free_area_m2 = quality.narrow_free_area_m2;
    q.unknown_specks_filled = quality.unknown_specks_filled;
    q.unknown_cells_read_as_free = quality.unknown_cells_read_as_free;
    q.destinations_moved = quality.destinations_moved;
    return q;
  }();
  report->quality = quality;
  for (auto& entry : quality_manifest(quality)) out.manifest.push_back(std::move(entry));
  if (map.grid.rotated()) detail::place_in_world(out, map.grid);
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
