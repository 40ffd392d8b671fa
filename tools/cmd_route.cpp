// foresight route COMPILED --from X,Y[,YAW] --to NODE|X,Y [-o FILE.svg|FILE.png] [--json] [--seed S]
//                 [--max-iterations N] [--quiet]
#include <boost/program_options.hpp>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <ostream>
#include <sstream>

#include "cli_common.hpp"
#include "foresight/planning/routes/route_query.hpp"
#include "foresight/render/map_render.hpp"
#include "foresight/runtime/core/input_error.hpp"
#include "route_json.hpp"

namespace po = boost::program_options;

namespace foresight::cli {
namespace {

std::vector<double> numbers(const std::string& option, const std::string& text, std::size_t min_count,
                            std::size_t max_count) {
  std::vector<double> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v)) {
      throw UsageError(option + ": '" + text + "' must be numbers separated by commas");
    }
    out.push_back(v);
  }
  if (!text.empty() && text.back() == ',') throw UsageError(option + ": '" + text + "' ends with a comma");
  if (out.size() < min_count || out.size() > max_count) {
    throw UsageError(option + ": '" + text + "' must be " + (max_count == 3 ? "X,Y or X,Y,YAW" : "NODE or X,Y"));
  }
  return out;
}

std::uint64_t seed_value(const std::string& text) {
  errno = 0;
  char* end = nullptr;
  const unsigned long long v = std::strtoull(text.c_str(), &end, 10);
  if (text.empty() || text[0] == '-' || *end != '\0' || errno == ERANGE) {
    throw UsageError("--seed: '" + text + "' must be a non-negative integer");
  }
  return v;
}

}  // namespace

int run_route(const Args& args, std::ostream& out, std::ostream& err) {
  return guarded("route", err, [&] {
    po::options_description visible(
        "foresight route COMPILED --from X,Y[,YAW] --to NODE|X,Y [-o FILE.svg|FILE.png] [--json] [--seed S]");
    visible.add_options()("help,h", "show this help")(
        "from", po::value<std::string>(), "start position in metres, optionally the heading in radians (CCW from +x)")(
        "to", po::value<std::string>(), "goal: a node id, or a position X,Y in metres (any heading at the goal)")(
        "output,o", po::value<std::string>(), "draw the route with the footprint along it, PNG or SVG by extension")(
        "json", "print the route as JSON on stdout: waypoints [[x, y, yaw], ...], length_m, ...")(
        "seed", po::value<std::string>(), "seed for OMPL's random sampling (default 1); same seed, same route")(
        "max-iterations", po::value<std::string>(), "RRTConnect iteration budget (default 100000)")(
        "quiet,q", "no summary on stderr");
    const po::variables_map vm = parse_with_input(args, visible);
    if (vm.count("help")) {
      out << visible
          << "\nPlans an executable route for the robot's footprint (the scenario's robot.footprint or\n"
             "robot.radius_m): the shortest graph path over robot-passable edges is the guide, OMPL\n"
             "(RRTConnect, then PathSimplifier shortcutting and B-spline smoothing) plans the SE(2) route\n"
             "inside a corridor around it (write negative values as --from=-1.5,2). Exit codes: 0 route found,\n"
             "1 no route (one line says why), "
             "2 bad input (start or goal in a wall or outside the map, unknown node, malformed numbers).\n";
      return kExitOk;
    }
    if (!vm.count("input")) throw UsageError("missing compiled map");
    if (!vm.count("from")) throw UsageError("missing --from X,Y[,YAW]");
    if (!vm.count("to")) throw UsageError("missing --to NODE|X,Y");
    std::string output;
    if (vm.count("output")) {
      output = vm["output"].as<std::string>();
      check_image_path(output, "-o");
    }
    RouteQuery query;
    const std::vector<double> from = numbers("--from", vm["from"].as<std::string>(), 2, 3);
    query.start = {from[0], from[1]};
    if (from.size() == 3) query.start_yaw_rad = from[2];
    const std::string to_text = vm["to"].as<std::string>();
    const std::vector<double> to = numbers("--to", to_text, 1, 2);
    if (vm.count("seed")) query.seed = seed_value(vm["seed"].as<std::string>());
    if (vm.count("max-iterations")) {
      const std::uint64_t n = seed_value(vm["max-iterations"].as<std::string>());
      if (n < 1 || n > 100000000) throw UsageError("--max-iterations must be in 1..100000000");
      query.planning.max_iterations = static_cast<int>(n);
    }
    const std::string input = vm["input"].as<std::string>();
    const CompiledMap map = load_compiled(input);
    if (to.size() == 1) {
      const double id = to[0];
      if (id != std::floor(id) || id < 0 || id >= static_cast<double>(map.node_count())) {
        throw InputError(input, "--to",
                         "node '" + to_text + "' does not exist (nodes 0.." +
                             std::to_string(static_cast<long long>(map.node_count()) - 1) + ")");
      }
      query.goal_node = NodeId(static_cast<std::int32_t>(id));
    } else {
      query.goal = {to[0], to[1]};
    }
    const RoutePlanner planner(map);
    const RouteQueryResult result = planner.plan(query);
    if (result.status == RouteQueryStatus::kBadInput) {
      const bool start = result.message.rfind("start", 0) == 0;
      throw InputError(input, start ? "--from" : "--to", result.message);
    }
    if (result.status == RouteQueryStatus::kNoRoute) {
      err << "foresight route: no route: " << result.message << "\n";
      return kExitFailure;
    }
    if (!output.empty()) {
      RenderOptions options;
      options.title = std::filesystem::path(input).stem().string() + " route";
      options.route = RouteOverlay{result.waypoints, result.length_m};
      render_map(map, options, output);
    }
    if (vm.count("json")) {
      out << route_json(map, query, result).dump(2) << "\n";
    } else {
      out << "route " << result.waypoints.size() << " waypoints, " << result.length_m << " m (straight line "
          << result.straight_length_m << " m, graph path " << result.guide_length_m << " m over "
          << result.guide_nodes.size() << " nodes)\n";
    }
    if (!vm.count("quiet")) {
      err << "[route] seed " << query.seed << ", " << result.iterations << " RRTConnect iterations"
          << (output.empty() ? "" : ", wrote " + output) << "\n";
    }
    return kExitOk;
  });
}

}  // namespace foresight::cli
