// End-to-end tests of the `foresight` binary: help and version, compile ->
// info/export/render, byte-identical artifacts, and one clear line with exit
// code 2 (and no output file) for every kind of bad input.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "foresight/runtime/core/artifact.hpp"
#include "test_paths.hpp"
#include "tools/cli_runner.hpp"

namespace foresight {
namespace {

namespace fs = std::filesystem;
using test::CliRun;
using test::slurp;

// The commands `foresight --help` lists, in its order.
std::vector<std::string> listed_commands(const std::string& usage) {
  std::vector<std::string> out;
  const std::size_t first = usage.find("commands:\n"), last = usage.find("\n\n", first);
  if (first == std::string::npos) return out;
  std::istringstream listed(usage.substr(first + 10, last - first - 10));
  for (std::string line; std::getline(listed, line);) {
    if (line.size() < 3 || line[2] == ' ') continue;  // the summary line below each command
    out.push_back(line.substr(2, line.find(' ', 2) - 2));
  }
  return out;
}

class Cli : public testing::Test {
 protected:
  void SetUp() override { dir_ = test::make_temp_dir("cli"); }
  void TearDown() override { fs::remove_all(dir_); }

  CliRun run(const std::string& args) const { return test::run_cli(dir_, args); }
  std::string path(const std::string& name) const { return (fs::path(dir_) / name).string(); }
  static std::string data(const std::string& rel) { return test::source_dir() + "/data/" + rel; }
  static std::string fixture(const std::string& rel) { return test::fixtures_dir() + "/" + rel; }

  // Bad input: exit 2, exactly one line on stderr naming `mention`, no output file.
  void expect_bad_input(const std::string& input, const std::string& mention) {
    const std::string out = path("bad.fsm");
    const CliRun r = run("compile '" + input + "' -o '" + out + "' --quiet");
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(mention), std::string::npos) << "expected '" << mention << "' in: " << r.err;
    EXPECT_FALSE(fs::exists(out));
    for (const auto& f : fs::directory_iterator(dir_)) ADD_FAILURE() << "left behind: " << f.path();
  }

  std::string dir_;
};

TEST_F(Cli, HelpAndVersion) {
  CliRun r = run("--help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("compile"), std::string::npos);
  r = run("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out.rfind("foresight ", 0), 0u);
  // Usage and dispatch come from one table: every command the usage lists
  // answers --help (and there are as many as the usage promises).
  const std::vector<std::string> commands = listed_commands(run("--help").out);
  for (const std::string& cmd : commands) {
    r = run(cmd + " --help");
    EXPECT_EQ(r.exit_code, 0) << cmd;
    EXPECT_NE(r.out.find("foresight " + cmd), std::string::npos) << cmd;
    // --version on every command, wherever it stands (help2man asks each).
    r = run(cmd + " --version");
    EXPECT_EQ(r.exit_code, 0) << cmd;
    EXPECT_EQ(r.out.rfind("foresight " + cmd + " ", 0), 0u) << cmd << ": " << r.out;
    EXPECT_EQ(run(cmd + " some-input --version").out, r.out) << cmd;
  }
  EXPECT_EQ(commands.size(), 18u);
  EXPECT_EQ(run("").exit_code, 2);
  EXPECT_EQ(run("frobnicate").exit_code, 2);
  EXPECT_EQ(run("compile").exit_code, 2);
  EXPECT_EQ(run("compile --no-such-flag x").exit_code, 2);
}

// docs/design.md's "Commands" table names exactly the commands the CLI has.
TEST_F(Cli, DesignDocListsExactlyTheCommands) {
  const std::vector<std::string> commands = listed_commands(run("--help").out);
  ASSERT_FALSE(commands.empty());
  const std::string design = slurp(test::source_dir() + "/docs/design.md");
  const std::size_t section = design.find("\n## Commands\n");
  ASSERT_NE(section, std::string::npos) << "docs/design.md has no Commands section";
  const std::size_t end = design.find("\n## ", section + 1);
  std::istringstream table(design.substr(section, end - section));
  std::vector<std::string> documented;
  for (std::string line; std::getline(table, line);) {
    if (line.rfind("| `", 0) != 0) continue;
    documented.push_back(line.substr(3, line.find('`', 3) - 3));
  }
  EXPECT_EQ(documented, commands) << "the table lists the commands in the order of `foresight --help`";
}

TEST_F(Cli, CompileInfoExportRenderFind1) {
  const std::string out = path("find1.fsm");
  CliRun r = run("compile '" + data("find1/scenario.yaml") + "' -o '" + out + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("[compile]"), std::string::npos) << "progress goes to stderr";
  EXPECT_TRUE(r.out.empty());

  r = run("info '" + out + "' --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto info = nlohmann::json::parse(r.out);
  for (const char* key : {"format_version", "nodes", "edges", "robot_edges", "human_only_edges", "free_cells",
                          "components", "max_cell_to_node_m", "mean_visible_nodes"}) {
    EXPECT_TRUE(info.contains(key)) << key;
  }
  EXPECT_EQ(info["format_version"], kArtifactFormatVersion);
  EXPECT_GT(info["nodes"].get<int>(), 100);
  EXPECT_GT(info["human_only_edges"].get<int>(), 0) << "find1 has a passage only a person fits through";
  EXPECT_EQ(info["components"], 1);
  EXPECT_LE(info["max_cell_to_node_m"].get<double>(), 1.5 * 1.5);
  EXPECT_EQ(info["edges"].get<int>(),
            info["robot_edges"].get<int>() + info["human_only_edges"].get<int>() + info["impassable_edges"].get<int>());
  const auto& quality = info.at("graph_quality");
  for (const char* key : {"walkable_regions", "robot_regions", "human_components", "robot_components",
                          "regions_with_split_graph", "robot_regions_with_split_graph", "largest_component_node_share",
                          "impassable_edges", "nodes_outside_walkable", "max_cell_to_node_m"}) {
    EXPECT_TRUE(quality.contains(key)) << key;
  }
  EXPECT_EQ(quality["walkable_regions"], 1);
  EXPECT_EQ(quality["human_components"], 1);
  EXPECT_EQ(quality["regions_with_split_graph"], 0);
  EXPECT_DOUBLE_EQ(quality["largest_component_node_share"].get<double>(), 1.0);
  for (const char* key : {"specks_ignored", "speck_area_m2", "pockets_dropped", "pocket_area_m2", "narrow_free_area_m2",
                          "unknown_specks_filled", "destinations_moved"}) {
    EXPECT_TRUE(quality.at("cleanup").contains(key)) << key;
  }

  r = run("export '" + out + "' --format json -o '" + path("g.json") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto graph = nlohmann::json::parse(slurp(path("g.json")));
  EXPECT_EQ(graph["nodes"].size(), info["nodes"].get<std::size_t>());
  EXPECT_EQ(graph["edges"].size(), info["edges"].get<std::size_t>());
  EXPECT_EQ(graph["visibility"].size(), info["nodes"].get<std::size_t>());
  for (const auto& e : graph["edges"]) {
    ASSERT_GE(e.at("path").size(), 2u);
    EXPECT_DOUBLE_EQ(e["path"][0][0].get<double>(), graph["nodes"][e["u"].get<int>()]["x"].get<double>());
  }

  r = run("export '" + out + "' --format graphml -o '" + path("g.graphml") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(slurp(path("g.graphml")).find("<graphml"), std::string::npos);

  r = run("render '" + out + "' -o '" + path("g.png") + "' --node 10");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(slurp(path("g.png")).substr(1, 3), "PNG");
  r = run("render '" + out + "' -o '" + path("g.svg") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
}

TEST_F(Cli, StrictCompileOfASoundMapSucceeds) {
  const std::string out = path("strict.fsm");
  const CliRun r = run("compile '" + data("find1/scenario.yaml") + "' -o '" + out + "' --strict");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(out));
}

TEST_F(Cli, ArtifactIsByteIdenticalAcrossRunsAndThreadCounts) {
  const std::string a = path("a.fsm"), b = path("b.fsm");
  ASSERT_EQ(run("compile '" + data("find2/scenario.yaml") + "' -o '" + a + "' -q --threads 1").exit_code, 0);
  ASSERT_EQ(run("compile '" + data("find2/scenario.yaml") + "' -o '" + b + "' -q --threads 2").exit_code, 0);
  EXPECT_EQ(slurp(a), slurp(b));
}

TEST_F(Cli, BareMapYamlCompilesWithDefaults) {
  const std::string out = path("bare.fsm");
  const CliRun r = run("compile '" + data("follow/map.yaml") + "' -o '" + out + "' -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const CliRun info = run("info '" + out + "' --json");
  EXPECT_EQ(nlohmann::json::parse(info.out)["destinations"], 0);
}

// Resource limits (docs/maps-and-scenarios.md, "Size limits"): a graph over
// the node or distance-table limit is refused before the tables exist.
TEST_F(Cli, GraphOverTheResourceLimitsIsRefused) {
  const std::string out = path("big.fsm");
  CliRun r = run("compile '" + data("find1/scenario.yaml") + "' -o '" + out + "' --quiet --max-nodes 100");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("272 nodes, more than the limit of 100"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  // 272 nodes: 2 x 272^2 x 4 bytes = 0.56 MiB, within 1 MiB.
  r = run("compile '" + data("find1/scenario.yaml") + "' -o '" + out + "' --quiet --max-table-mib 1");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(run("compile '" + data("find1/scenario.yaml") + "' -o '" + out + "' --max-nodes 0").exit_code, 2);
  // Without stored tables the table limit does not apply.
  r = run("compile '" + data("find1/scenario.yaml") + "' -o '" + out +
          "' --quiet --max-table-mib 1 --dense-max-nodes 100");
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

// Memory budgets (docs/maps-and-scenarios.md, "Size limits"): estimated
// before the big allocations, one line and exit 2 when over; --json reports
// the peak memory measured.
TEST_F(Cli, CompileAndLoadOverTheMemoryBudgetAreRefused) {
  const std::string out = path("budget.fsm");
  CliRun r = run("compile '" + data("find1/scenario.yaml") + "' -o '" + out + "' --max-memory-mib 1");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("more than the memory budget of 1 MiB"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  r = run("compile '" + data("find1/scenario.yaml") + "' -o '" + out + "' --quiet --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json report = nlohmann::json::parse(r.out);
  EXPECT_GT(report["peak_memory_mib"].get<double>(), 0.0);
  EXPECT_EQ(report["nodes"], 272);
  EXPECT_EQ(report["distance_tables"], "dense");
  EXPECT_TRUE(report["stage_seconds"].contains("visibility"));
  r = run("info '" + out + "' --max-memory-mib 1");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("more than the memory budget of 1 MiB"), std::string::npos) << r.err;
  EXPECT_EQ(run("info '" + out + "' --max-memory-mib 0").exit_code, 2);
}

// Maps above --dense-max-nodes (or compiled with --distance-tables on-demand)
// store no N x N tables; the smaller file gives the same find-bench results.
TEST_F(Cli, OnDemandDistancesGiveTheSameResultsFromASmallerFile) {
  const std::string dense = path("dense.fsm"), rows = path("rows.fsm");
  ASSERT_EQ(run("compile '" + data("find1/scenario.yaml") + "' -o '" + dense + "' --quiet").exit_code, 0);
  CliRun r = run("compile '" + data("find1/scenario.yaml") + "' -o '" + rows + "' --quiet --distance-tables on-demand");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_LT(fs::file_size(rows), fs::file_size(dense) / 2);
  const CliRun info = run("info '" + rows + "' --json");
  ASSERT_EQ(info.exit_code, 0) << info.err;
  EXPECT_NE(info.out.find("on-demand"), std::string::npos);
  const std::string bench = " --name find1 --runs 6 --seed 5 --json -q";
  const CliRun a = run("find-bench '" + dense + "'" + bench), b = run("find-bench '" + rows + "'" + bench);
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  r = run("compile '" + data("find1/scenario.yaml") + "' -o '" + rows + "' --distance-tables sparse");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--distance-tables must be auto, dense or on-demand"), std::string::npos) << r.err;
}

// --depfile names the artifact and every file the compile read, for build systems.
TEST_F(Cli, DepfileNamesEveryFileTheCompileRead) {
  const std::string out = path("find1.fsm"), dep = path("find1.fsm.d");
  const CliRun r = run("compile '" + data("find1/scenario.yaml") + "' -o '" + out + "' --depfile '" + dep + "' -q");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(dep);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text.rfind(fs::absolute(out).lexically_normal().string() + ":", 0), 0u) << text;
  for (const char* input : {"find1/scenario.yaml", "find1/map.yaml", "find1/map.pgm"}) {
    EXPECT_NE(text.find(fs::path(data(input)).lexically_normal().string()), std::string::npos) << input << ": " << text;
  }
}

TEST_F(Cli, MissingFile) { expect_bad_input(path("nope.yaml"), "nope.yaml"); }
TEST_F(Cli, NotAnImage) { expect_bad_input(fixture("maps/broken/not_an_image.yaml"), "image"); }
TEST_F(Cli, TruncatedPgm) { expect_bad_input(fixture("maps/broken/truncated.yaml"), "image"); }
TEST_F(Cli, YamlWithoutResolution) { expect_bad_input(fixture("maps/broken/no_resolution.yaml"), "resolution"); }
TEST_F(Cli, ZeroResolution) { expect_bad_input(fixture("maps/broken/resolution_zero.yaml"), "resolution"); }
TEST_F(Cli, NegativeResolution) { expect_bad_input(fixture("maps/broken/resolution_negative.yaml"), "resolution"); }
TEST_F(Cli, ImageOverSizeLimit) { expect_bad_input(fixture("maps/broken/huge.yaml"), "image"); }
// Bad images of every format GraphicsMagick reads for us: exit 2, one line naming the image.
TEST_F(Cli, ZeroSizedImages) {
  expect_bad_input(fixture("maps/broken/zero_size_pgm.yaml"), "zero_size.pgm");
  expect_bad_input(fixture("maps/broken/zero_size_bmp.yaml"), "zero_size.bmp");
}
TEST_F(Cli, TruncatedBmpAndTiff) {
  expect_bad_input(fixture("maps/broken/truncated_bmp.yaml"), "truncated.bmp");
  expect_bad_input(fixture("maps/broken/truncated_tif.yaml"), "truncated.tif");
  expect_bad_input(fixture("maps/broken/truncated_png.yaml"), "truncated.png");
}
TEST_F(Cli, UnsupportedDepth) { expect_bad_input(fixture("maps/broken/depth7_bmp.yaml"), "depth7.bmp"); }
TEST_F(Cli, CorruptHeader) {
  expect_bad_input(fixture("maps/broken/corrupt_jpeg.yaml"), "corrupt_header.jpg");
  expect_bad_input(fixture("maps/broken/value_above_maxval.yaml"), "value_above_maxval.pgm");
  expect_bad_input(fixture("maps/broken/corrupt_png.yaml"), "corrupt_crc.png");
}
TEST_F(Cli, MapWithNoFreeSpace) { expect_bad_input(fixture("maps/no_free.yaml"), "image"); }
TEST_F(Cli, DestinationInAWall) { expect_bad_input(fixture("cli/destination_in_wall.yaml"), "destinations[1] (wall)"); }
TEST_F(Cli, DestinationOutsideTheMap) { expect_bad_input(fixture("cli/destination_outside.yaml"), "outside the map"); }
TEST_F(Cli, UnknownScenarioKey) { expect_bad_input(fixture("scenarios/broken/unknown_key.yaml"), "robot.raduis_m"); }
TEST_F(Cli, MalformedYaml) { expect_bad_input(fixture("scenarios/broken/malformed.yaml"), "malformed.yaml"); }

TEST_F(Cli, DestinationThePersonCannotReach) {
  expect_bad_input(fixture("cli/unreachable_destination.yaml"), "cannot reach destination 1 'pocket'");
}
TEST_F(Cli, NegativeTransitionProbability) {
  expect_bad_input(fixture("cli/negative_probability.yaml"), "transitions.desk.studio");
}

TEST_F(Cli, FindBenchNeedsDestinations) {
  const std::string out = path("bare.fsm");
  ASSERT_EQ(run("compile '" + data("follow/map.yaml") + "' -o '" + out + "' -q").exit_code, 0);
  const CliRun r = run("find-bench '" + out + "' --runs 5 --seed 1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("destinations"), std::string::npos) << r.err;
}

TEST_F(Cli, CorruptArtifactIsRejectedByEveryReader) {
  const std::string bad = path("bad.fsm");
  std::ofstream(bad) << "FSIGHTMP but not really";
  for (const std::string& cmd : {"info '" + bad + "'", "export '" + bad + "' --format json -o '" + path("x.json") + "'",
                                 "render '" + bad + "' -o '" + path("x.png") + "'"}) {
    const CliRun r = run(cmd);
    EXPECT_EQ(r.exit_code, 2) << cmd;
    EXPECT_NE(r.err.find("bad.fsm"), std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists(path("x.json")));
  EXPECT_FALSE(fs::exists(path("x.png")));
}

}  // namespace
}  // namespace foresight
