// foresight render COMPILED -o FILE.png|FILE.svg [--node K] [--scale PX_PER_M] [--no-labels]
#include <boost/program_options.hpp>
#include <filesystem>
#include <ostream>

#include "cli_common.hpp"
#include "map_render.hpp"

namespace po = boost::program_options;

namespace foresight::cli {

int run_render(const Args& args, std::ostream& out, std::ostream& err) {
  return guarded("render", err, [&] {
    po::options_description visible("foresight render COMPILED -o FILE.png|FILE.svg [--node K] [--scale PX_PER_M]");
    visible.add_options()
        ("help,h", "show this help")
        ("output,o", po::value<std::string>(), "picture to write, PNG or SVG by extension (written atomically)")
        ("node,n", po::value<long long>(), "show node K's visibility polygon, O_k, FOV cone and FOV set")
        ("scale,s", po::value<double>(), "pixels per metre (default: longer side ~1600 px, >= 4 px per cell)")
        ("no-labels", "no node ids or destination names")
        ("quiet,q", "no summary on stderr");
    const po::variables_map vm = parse_with_input(args, visible);
    if (vm.count("help")) {
      out << visible
          << "\nGrid: free white, occupied dark grey, unknown hatched grey; blue: free-space outline.\n"
             "Edges: green-grey robot-passable, orange human-only, dotted red too narrow for both.\n"
             "With --node K: yellow visibility polygon, gold rings O_k, blue FOV cone along K's\n"
             "first edge and blue rings for its FOV set; other nodes faded. World +y is up.\n";
      return kExitOk;
    }
    if (!vm.count("input")) throw UsageError("missing compiled map");
    if (!vm.count("output")) throw UsageError("missing -o FILE.png|FILE.svg");
    const std::string output = vm["output"].as<std::string>();
    RenderOptions options;
    options.labels = vm.count("no-labels") == 0;
    try {
      (void)image_format_for(output);
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
    if (vm.count("scale")) {
      options.scale_px_per_m = vm["scale"].as<double>();
      if (!(options.scale_px_per_m > 0.0)) throw UsageError("--scale must be a positive number of px per m");
    }
    const std::string input = vm["input"].as<std::string>();
    const CompiledMap map = load_compiled(input);
    if (vm.count("node")) {
      const long long k = vm["node"].as<long long>();
      if (k < 0 || static_cast<unsigned long long>(k) >= map.nodes.size()) {
        throw UsageError("--node: " + std::to_string(k) + " out of range (0.." +
                         std::to_string(static_cast<long long>(map.nodes.size()) - 1) + ")");
      }
      options.focus = NodeId(static_cast<std::int32_t>(k));
    }
    options.title = std::filesystem::path(input).stem().string();
    RenderGeometry geo;
    try {
      geo = render_geometry(map, options);
    } catch (const std::invalid_argument& e) {
      throw UsageError(e.what());
    }
    render_map(map, options, output);
    if (!vm.count("quiet")) {
      err << "[render] wrote " << output << ": " << geo.width_px << " x " << geo.height_px << " px at "
          << geo.scale_px_per_m << " px/m\n";
    }
    return kExitOk;
  });
}

}  // namespace foresight::cli
