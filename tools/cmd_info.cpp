// foresight info OUT [--json]
#include <boost/program_options.hpp>
#include <nlohmann/json.hpp>
#include <ostream>

#include "cli_common.hpp"
#include "foresight/runtime/map_summary.hpp"

namespace po = boost::program_options;

namespace foresight::cli {

int run_info(const Args& args, std::ostream& out, std::ostream& err) {
  return guarded("info", err, [&] {
    po::options_description visible("foresight info COMPILED [--json]");
    visible.add_options()("help,h", "show this help")("json", "machine-readable output on stdout");
    const po::variables_map vm = parse_with_input(args, visible);
    if (vm.count("help")) {
      out << visible;
      return kExitOk;
    }
    if (!vm.count("input")) throw UsageError("missing compiled map");
    const CompiledMap map = load_compiled(vm["input"].as<std::string>());
    const MapSummary s = summarize(map);
    if (vm.count("json")) {
      nlohmann::ordered_json j;
      j["format_version"] = s.format_version;
      j["nodes"] = s.nodes;
      j["edges"] = s.edges;
      j["robot_edges"] = s.robot_edges;
      j["human_only_edges"] = s.human_only_edges;
      j["impassable_edges"] = s.impassable_edges;
      j["destinations"] = s.destinations;
      j["free_cells"] = s.free_cells;
      j["components"] = s.components;
      j["max_cell_to_node_m"] = s.max_cell_to_node_m;
      j["mean_visible_nodes"] = s.mean_visible_nodes;
      j["mean_fov_nodes"] = s.mean_fov_nodes;
      j["grid"] = {{"width_cells", s.width_cells}, {"height_cells", s.height_cells}, {"resolution_m", s.resolution_m}};
      nlohmann::ordered_json manifest;
      for (const auto& [k, v] : map.manifest) manifest[k] = v;
      j["manifest"] = manifest;
      out << j.dump(2) << "\n";
      return kExitOk;
    }
    out << "format version   " << s.format_version << "\n"
        << "grid             " << s.width_cells << " x " << s.height_cells << " cells at " << s.resolution_m << " m\n"
        << "nodes            " << s.nodes << " (" << s.destinations << " destinations)\n"
        << "edges            " << s.edges << ": " << s.robot_edges << " robot-passable, " << s.human_only_edges
        << " human-only, " << s.impassable_edges << " too narrow for both\n"
        << "free cells       " << s.free_cells << " in " << s.components << " component(s)\n"
        << "cell to node     at most " << s.max_cell_to_node_m << " m (geodesic)\n"
        << "visible nodes    " << s.mean_visible_nodes << " per node (360 deg), " << s.mean_fov_nodes
        << " per FOV set\n";
    for (const auto& d : map.destinations) {
      const auto& p = map.nodes[d.node.index()].position;
      out << "destination      " << d.name << " at (" << p.x_m << ", " << p.y_m << "), node " << d.node.value << "\n";
    }
    return kExitOk;
  });
}

}  // namespace foresight::cli
