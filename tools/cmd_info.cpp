// foresight info OUT [--json]
#include <boost/program_options.hpp>
#include <chrono>
#include <nlohmann/json.hpp>
#include <ostream>

#include "cli_common.hpp"
#include "foresight/runtime/core/map_summary.hpp"
#include "map_info_json.hpp"
#include "peak_memory.hpp"

namespace po = boost::program_options;

namespace foresight::cli {

int run_info(const Args& args, std::ostream& out, std::ostream& err) {
  return guarded("info", err, [&] {
    po::options_description visible("foresight info COMPILED [--json]");
    visible.add_options()("help,h", "show this help")("json", "machine-readable output on stdout")(
        "max-memory-mib", po::value<std::int64_t>()->default_value(ResourceLimits{}.max_load_memory_bytes >> 20),
        "refuse (exit 2) a map whose loading would need more memory than this (estimated before decoding)");
    const po::variables_map vm = parse_with_input(args, visible);
    if (vm.count("help")) {
      out << visible;
      return kExitOk;
    }
    if (!vm.count("input")) throw UsageError("missing compiled map");
    const std::int64_t memory_mib = vm["max-memory-mib"].as<std::int64_t>();
    if (memory_mib < 1 || memory_mib > (std::int64_t{1} << 40))
      throw UsageError("--max-memory-mib must lie in [1, 2^40]");
    ResourceLimits limits;
    limits.max_load_memory_bytes = memory_mib << 20;
    const auto started = std::chrono::steady_clock::now();
    const CompiledMap map = load_compiled(vm["input"].as<std::string>(), limits);
    const double load_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    const MapSummary s = summarize(map);
    if (vm.count("json")) {
      nlohmann::ordered_json j = map_info_json(map);
      // Machine dependent: how long this load took and the process's peak memory after it.
      j["load"] = {{"seconds", load_s}, {"peak_memory_mib", static_cast<double>(peak_resident_bytes()) / (1 << 20)}};
      out << j.dump(2) << "\n";
      return kExitOk;
    }
    out << "format version   " << s.format_version << "\n"
        << "grid             " << s.width_cells << " x " << s.height_cells << " cells at " << s.resolution_m << " m\n"
        << "nodes            " << s.nodes << " (" << s.destinations << " destinations)\n"
        << "edges            " << s.edges << ": " << s.robot_edges << " robot-passable, " << s.human_only_edges
        << " human-only, " << s.impassable_edges << " too narrow for both\n"
        << "free cells       " << s.free_cells << " mapped to nodes; " << s.components << " walkable region(s)\n"
        << "cell to node     at most " << s.max_cell_to_node_m << " m (geodesic)\n"
        << "visible nodes    " << s.mean_visible_nodes << " per node (360 deg), " << s.mean_fov_nodes
        << " per FOV set\n";
    const nlohmann::ordered_json q = graph_quality_json(map);
    if (!q.empty()) {
      const auto& c = q["cleanup"];
      out << "graph quality    " << q["walkable_regions"] << " walkable region(s), " << q["human_components"]
          << " human-graph component(s) (" << q["regions_with_split_graph"] << " region(s) split), "
          << q["robot_regions"] << " robot region(s), " << q["robot_components"] << " robot component(s) ("
          << q["robot_regions_with_split_graph"] << " split); largest component holds "
          << 100.0 * q["largest_component_node_share"].get<double>() << " % of the nodes\n"
          << "cleanup          " << c["specks_ignored"] << " speck(s) left out of the skeleton (" << c["speck_area_m2"]
          << " m2), " << c["pockets_dropped"] << " walkable pocket(s) dropped (" << c["pocket_area_m2"] << " m2), "
          << c["narrow_free_area_m2"] << " m2 of free cells too close to an obstacle for a person's centre, "
          << c["unknown_specks_filled"] << " unknown hole(s) read as free, " << c["destinations_moved"]
          << " destination(s) moved onto a walkable cell\n";
    }
    for (const auto& d : map.destinations) {
      const auto& p = map.nodes[d.node.index()].position;
      out << "destination      " << d.name << " at (" << p.x_m << ", " << p.y_m << "), node " << d.node.value << "\n";
    }
    return kExitOk;
  });
}

}  // namespace foresight::cli
