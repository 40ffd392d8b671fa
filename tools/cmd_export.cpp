// foresight export COMPILED --format json|graphml -o FILE
#include <boost/program_options.hpp>
#include <ostream>

#include "cli_common.hpp"
#include "foresight/runtime/core/artifact.hpp"
#include "map_export.hpp"

namespace po = boost::program_options;

namespace foresight::cli {

int run_export(const Args& args, std::ostream& out, std::ostream& err) {
  return guarded("export", err, [&] {
    po::options_description visible("foresight export COMPILED --format json|graphml -o FILE");
    visible.add_options()("help,h", "show this help")(
        "format,f", po::value<std::string>(),
        "json (nodes, edges, visibility and FOV sets) or graphml (networkx, yEd)")(
        "output,o", po::value<std::string>(), "file to write (written atomically)")("quiet,q", "no summary on stderr");
    const po::variables_map vm = parse_with_input(args, visible);
    if (vm.count("help")) {
      out << visible
          << "\nJSON: {format_version, resolution_m, nodes: [{id, x, y, kind, name, clearance_m}],\n"
             "edges: [{id, u, v, length_m, clearance_m, robot, human}], visibility: {\"k\": O_k},\n"
             "fov: [{edge, from, to, nodes}], destinations: [{name, node}]}; metres, world frame.\n"
             "GraphML: undirected, the same attributes; networkx.read_graphml(FILE, node_type=int).\n";
      return kExitOk;
    }
    if (!vm.count("input")) throw UsageError("missing compiled map");
    if (!vm.count("format")) throw UsageError("missing --format json|graphml");
    if (!vm.count("output")) throw UsageError("missing -o FILE");
    const std::string format = vm["format"].as<std::string>();
    if (format != "json" && format != "graphml") {
      throw UsageError("--format: '" + format + "' is not one of json, graphml");
    }
    const CompiledMap map = load_compiled(vm["input"].as<std::string>());
    const std::string output = vm["output"].as<std::string>();
    write_file_atomically(output, format == "json" ? export_json(map) : export_graphml(map));
    if (!vm.count("quiet")) {
      err << "[export] wrote " << output << " (" << format << "): " << map.nodes.size() << " nodes, "
          << map.edges.size() << " edges\n";
    }
    return kExitOk;
  });
}

}  // namespace foresight::cli
