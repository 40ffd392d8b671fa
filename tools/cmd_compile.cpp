// foresight compile <scenario.yaml | map.yaml | map.bt | map.ot> -o OUT
#include <boost/program_options.hpp>
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <ostream>

#include "cli_common.hpp"
#include "foresight/preprocess/compile_map.hpp"
#include "foresight/runtime/core/artifact.hpp"
#include "peak_memory.hpp"

namespace po = boost::program_options;

namespace foresight::cli {
namespace {

// Make's syntax, as CMake's DEPFILE reads it: spaces, '#' and '$' escaped.
std::string make_escaped(const std::string& path) {
  std::string out;
  for (char c : path) {
    if (c == ' ' || c == '#') out += '\\';
    if (c == '$') out += '$';
    out += c;
  }
  return out;
}

void write_depfile(const std::string& path, const std::string& target, const std::vector<std::string>& inputs) {
  namespace fs = std::filesystem;
  std::string text = make_escaped(fs::absolute(target).lexically_normal().string()) + ":";
  for (const std::string& input : inputs)
    text += " \\\n  " + make_escaped(fs::absolute(input).lexically_normal().string());
  text += "\n";
  write_file_atomically(path, text);
}

}  // namespace

int run_compile(const Args& args, std::ostream& out, std::ostream& err) {
  return guarded("compile", err, [&] {
    po::options_description visible("foresight compile <scenario.yaml | map.yaml | map.bt | map.ot> -o OUT");
    visible.add_options()("help,h", "show this help")("output,o", po::value<std::string>(),
                                                      "compiled map to write (written atomically)")(
        "z-min", po::value<double>(), "OctoMap: lowest height of the band projected to 2D (m)")(
        "z-max", po::value<double>(), "OctoMap: highest height of the band (m)")(
        "threads", po::value<int>()->default_value(2), "threads for the distance tables")(
        "max-nodes", po::value<std::int64_t>()->default_value(ResourceLimits{}.max_graph_nodes),
        "refuse (exit 2) a graph with more nodes, before its distance tables are allocated")(
        "max-table-mib", po::value<std::int64_t>()->default_value(ResourceLimits{}.max_distance_table_bytes >> 20),
        "refuse (exit 2) a graph whose two stored distance tables (8 N^2 bytes) exceed this many MiB")(
        "max-memory-mib", po::value<std::int64_t>()->default_value(ResourceLimits{}.max_compile_memory_bytes >> 20),
        "refuse (exit 2) a map whose compile would need more memory than this, estimated before the big "
        "allocations (docs/maps-and-scenarios.md, \"Size limits\")")(
        "distance-tables", po::value<std::string>()->default_value("auto"),
        "auto (dense N x N tables up to --dense-max-nodes nodes, else none), dense, or on-demand (none: the "
        "runtime computes exact rows by Dijkstra when asked, cached)")(
        "dense-max-nodes", po::value<std::int64_t>()->default_value(kDefaultDenseDistanceMaxNodes),
        "auto: the largest graph that still gets dense tables")(
        "json", "print what was built, each stage's seconds and the peak memory as JSON on stdout")(
        "strict", "exit 1 (and write nothing) when a walkable region's graph splits into several components")(
        "depfile", po::value<std::string>(),
        "also write a Makefile depfile naming every file the compile read (for build systems; "
        "foresight_compile_map() in CMake)")("quiet,q", "no progress on stderr");
    const po::variables_map vm = parse_with_input(args, visible);
    if (vm.count("help")) {
      out << visible
          << "\nA scenario.yaml names its map and the robot, person and graph parameters\n"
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
    if (vm["max-table-mib"].as<std::int64_t>() < 1 ||
        vm["max-table-mib"].as<std::int64_t>() > (std::int64_t{1} << 40)) {
      throw UsageError("--max-table-mib must lie in [1, 2^40]");
    }
    const std::int64_t memory_mib = vm["max-memory-mib"].as<std::int64_t>();
    if (memory_mib < 1 || memory_mib > (std::int64_t{1} << 40))
      throw UsageError("--max-memory-mib must lie in [1, 2^40]");
    options.limits.max_compile_memory_bytes = memory_mib << 20;
    const std::string tables = vm["distance-tables"].as<std::string>();
    if (tables == "auto") {
      options.distance_tables = DistanceStorage::kAuto;
    } else if (tables == "dense") {
      options.distance_tables = DistanceStorage::kDense;
    } else if (tables == "on-demand") {
      options.distance_tables = DistanceStorage::kOnDemand;
    } else {
      throw UsageError("--distance-tables must be auto, dense or on-demand, not '" + tables + "'");
    }
    options.dense_distance_max_nodes = vm["dense-max-nodes"].as<std::int64_t>();
    if (options.dense_distance_max_nodes < 0) throw UsageError("--dense-max-nodes must be >= 0");
    if (vm.count("z-min")) options.z_min_m = vm["z-min"].as<double>();
    if (vm.count("z-max")) options.z_max_m = vm["z-max"].as<double>();
    StderrProgress progress(err, "compile", vm.count("quiet") > 0);
    CompileReport report;
    using Clock = std::chrono::steady_clock;
    const Clock::time_point started = Clock::now();
    const CompiledMap map = compile_file(vm["input"].as<std::string>(), options, progress, &report);
    const double compile_s = std::chrono::duration<double>(Clock::now() - started).count();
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
    const Clock::time_point save_started = Clock::now();
    save_artifact(map, output);
    if (vm.count("depfile")) write_depfile(vm["depfile"].as<std::string>(), output, report.input_files);
    const double save_s = std::chrono::duration<double>(Clock::now() - save_started).count();
    if (vm.count("json")) {
      nlohmann::ordered_json j;
      j["input"] = vm["input"].as<std::string>();
      j["output"] = output;
      j["cells"] = map.grid.cells.size();
      j["area_m2"] = static_cast<double>(map.grid.cells.size()) * map.grid.resolution_m * map.grid.resolution_m;
      j["nodes"] = map.nodes.size();
      j["edges"] = map.edges.size();
      j["distance_tables"] = map.has_dense_distances() ? "dense" : "on-demand";
      j["artifact_bytes"] = std::filesystem::file_size(output);
      nlohmann::ordered_json stages = nlohmann::ordered_json::object();
      for (const auto& [stage, seconds] : report.stage_seconds) stages[stage] = seconds;
      j["stage_seconds"] = stages;
      j["compile_seconds"] = compile_s;
      j["save_seconds"] = save_s;
      j["peak_memory_mib"] = static_cast<double>(peak_resident_bytes()) / (1 << 20);
      out << j.dump(2) << "\n";
    }
    if (!vm.count("quiet")) {
      std::size_t robot = 0, human_only = 0;
      for (const auto& e : map.edges) {
        robot += e.robot_passable;
        human_only += e.human_passable && !e.robot_passable;
      }
      err << "[compile] wrote " << output << ": " << map.nodes.size() << " nodes, " << map.edges.size() << " edges ("
          << robot << " robot, " << human_only << " human-only), " << map.component_count << " walkable region(s), "
          << q.human_components << " human-graph component(s); boundary " << report.traced_vertices << " -> "
          << report.simplified_vertices << " vertices\n";
    }
    return kExitOk;
  });
}

}  // namespace foresight::cli
