// foresight compile <scenario.yaml | map.yaml | map.bt | map.ot> -o OUT
#include <boost/program_options.hpp>
#include <iomanip>
#include <ostream>

#include "cli_common.hpp"
#include "foresight/preprocess/compile_map.hpp"
#include "foresight/runtime/core/artifact.hpp"

namespace po = boost::program_options;

namespace foresight::cli {

int run_compile(const Args& args, std::ostream& out, std::ostream& err) {
  return guarded("compile", err, [&] {
    po::options_description visible("foresight compile <scenario.yaml | map.yaml | map.bt | map.ot> -o OUT");
    visible.add_options()
        ("help,h", "show this help")
        ("output,o", po::value<std::string>(), "compiled map to write (written atomically)")
        ("z-min", po::value<double>(), "OctoMap: lowest height of the band projected to 2D (m)")
        ("z-max", po::value<double>(), "OctoMap: highest height of the band (m)")
        ("threads", po::value<int>()->default_value(2), "threads for the distance tables")
        ("max-nodes", po::value<std::int64_t>()->default_value(ResourceLimits{}.max_graph_nodes),
         "refuse (exit 2) a graph with more nodes, before its distance tables are allocated")
        ("max-table-mib", po::value<std::int64_t>()->default_value(ResourceLimits{}.max_distance_table_bytes >> 20),
         "refuse (exit 2) a graph whose two distance tables (8 N^2 bytes) exceed this many MiB")
        ("strict", "exit 1 (and write nothing) when a walkable region's graph splits into several components")
        ("quiet,q", "no progress on stderr");
    const po::variables_map vm = parse_with_input(args, visible);
    if (vm.count("help")) {
      out << visible << "\nA scenario.yaml names its map and the robot, person and graph parameters\n"
                        "(docs/scenario.md); a bare map uses the defaults.\n";
      return kExitOk;
    }
    if (!vm.count("input")) throw UsageError("missing input file");
    if (!vm.count("output")) throw UsageError("missing -o OUT");
    CompileOptions options;
    options.threads = vm["threads"].as<int>();
    if (options.threads < 1) throw UsageError("--threads must be >= 1");
    options.limits.max_graph_nodes = vm["max-nodes"].as<std::int64_t>();
    options.limits.max_distance_table_bytes = vm["max-table-mib"].as<std::int64_t>() << 20;
    if (options.limits.max_graph_nodes < 1) throw UsageError("--max-nodes must be >= 1");
    if (vm["max-table-mib"].as<std::int64_t>() < 1 || vm["max-table-mib"].as<std::int64_t>() > (std::int64_t{1} << 40)) {
      throw UsageError("--max-table-mib must lie in [1, 2^40]");
    }
    if (vm.count("z-min")) options.z_min_m = vm["z-min"].as<double>();
    if (vm.count("z-max")) options.z_max_m = vm["z-max"].as<double>();
    StderrProgress progress(err, "compile", vm.count("quiet") > 0);
    CompileReport report;
    const CompiledMap map = compile_file(vm["input"].as<std::string>(), options, progress, &report);
    const std::string output = vm["output"].as<std::string>();
    const GraphQuality& q = report.quality;
    if (q.regions_with_split_graph > 0) {
      err << "[compile] warning: " << q.regions_with_split_graph
          << " walkable region(s) split into several human-graph components (see graph_quality in `foresight info "
             "--json`)\n";
      if (vm.count("strict")) return kExitFailure;
    }
    if (q.robot_regions_with_split_graph > 0) {
      err << "[compile] warning: " << q.robot_regions_with_split_graph
          << " robot region(s) split into several robot-graph components (the footprint's shape blocks edges there)\n";
    }
    save_artifact(map, output);
    if (!vm.count("quiet")) {
      std::size_t robot = 0, human_only = 0;
      for (const auto& e : map.edges) {
        robot += e.robot_passable;
        human_only += e.human_passable && !e.robot_passable;
      }
      err << "[compile] wrote " << output << ": " << map.nodes.size() << " nodes, " << map.edges.size()
          << " edges (" << robot << " robot, " << human_only << " human-only), " << map.component_count
          << " walkable region(s), " << q.human_components << " human-graph component(s); boundary " << report.traced_vertices << " -> " << report.simplified_vertices
          << " vertices\n";
    }
    return kExitOk;
  });
}

}  // namespace foresight::cli
