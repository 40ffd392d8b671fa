// JSON and GraphML exports of a hand-built compiled map, and the CLI around them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "commands.hpp"
#include "foresight/runtime/core/artifact.hpp"
#include "map_export.hpp"
#include "test_paths.hpp"

namespace foresight {
namespace {

namespace fs = std::filesystem;

// Three nodes in a 2 m x 1 m corridor: 0 destination "desk <A&B>" -e0 (robot
// and human)- 1 junction -e1 (human-only)- 2 destination "coffee".
CompiledMap export_map_fixture() {
  CompiledMap m;
  m.format_version = kArtifactFormatVersion;
  m.grid.width_cells = 8;
  m.grid.height_cells = 4;
  m.grid.resolution_m = 0.25;
  m.grid.cells.assign(32, CellState::kFree);
  for (int x = 0; x < 8; ++x) {
    m.grid.cells[m.grid.index(x, 0)] = CellState::kOccupied;
    m.grid.cells[m.grid.index(x, 3)] = CellState::kOccupied;
  }
  m.nodes = {{{0.375, 0.5}, NodeKind::kDestination, 0.25, "desk <A&B>"},
             {{1.0, 0.5}, NodeKind::kJunction, 0.25, ""},
             {{1.625, 0.5}, NodeKind::kDestination, 0.25, "coffee"}};
  GraphEdge e0;
  e0.u = NodeId(0);
  e0.v = NodeId(1);
  e0.length_m = 0.625;
  e0.clearance_m = 0.5;
  e0.robot_passable = true;
  e0.human_passable = true;
  GraphEdge e1 = e0;
  e1.u = NodeId(1);
  e1.v = NodeId(2);
  e1.clearance_m = 0.21;
  e1.robot_passable = false;
  // e1 bends: its path goes up the corridor's middle and back.
  e1.path = {{1.0, 0.5}, {1.3, 0.6}, {1.625, 0.5}};
  e1.length_m = distance_m(e1.path[0], e1.path[1]) + distance_m(e1.path[1], e1.path[2]);
  m.edges = {e0, e1};
  m.destinations = {{"desk <A&B>", NodeId(0)}, {"coffee", NodeId(2)}};
  m.cell_to_node.assign(32, -1);
  for (int x = 0; x < 8; ++x) {
    for (int y = 1; y <= 2; ++y) m.cell_to_node[m.grid.index(x, y)] = x < 3 ? 0 : x < 5 ? 1 : 2;
  }
  m.node_component.assign(3, 0);
  m.component_count = 1;
  m.visible_nodes = {{NodeId(0), NodeId(1)}, {NodeId(0), NodeId(1), NodeId(2)}, {NodeId(1), NodeId(2)}};
  m.visibility_polygons.assign(3, {{0.25, 0.25}, {1.75, 0.25}, {1.75, 0.75}, {0.25, 0.75}});
  m.fov_nodes = {{NodeId(1)}, {NodeId(0)}, {NodeId(2)}, {NodeId(1)}};
  m.robot_distance_m.assign(9, kUnreachable);
  m.human_distance_m.assign(9, kUnreachable);
  m.free_space_rings = {{{0.0, 0.25}, {2.0, 0.25}, {2.0, 0.75}, {0.0, 0.75}}};
  m.rebuild_adjacency();
  return m;
}

std::size_t count_of(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t pos = text.find(needle); pos != std::string::npos; pos = text.find(needle, pos + needle.size())) {
    ++n;
  }
  return n;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(ExportJson, HasTheGraphVisibilityAndDestinations) {
  const CompiledMap map = export_map_fixture();
  const auto j = nlohmann::json::parse(export_json(map));
  EXPECT_EQ(j.at("format_version").get<int>(), static_cast<int>(kArtifactFormatVersion));
  EXPECT_DOUBLE_EQ(j.at("resolution_m").get<double>(), 0.25);

  const auto& nodes = j.at("nodes");
  ASSERT_EQ(nodes.size(), 3u);
  EXPECT_EQ(nodes[0].at("id").get<int>(), 0);
  EXPECT_DOUBLE_EQ(nodes[0].at("x").get<double>(), 0.375);
  EXPECT_DOUBLE_EQ(nodes[0].at("y").get<double>(), 0.5);
  EXPECT_EQ(nodes[0].at("kind"), "destination");
  EXPECT_EQ(nodes[0].at("name"), "desk <A&B>");
  EXPECT_DOUBLE_EQ(nodes[0].at("clearance_m").get<double>(), 0.25);
  EXPECT_EQ(nodes[1].at("kind"), "junction");
  EXPECT_FALSE(nodes[1].contains("name"));  // names for destinations only
  EXPECT_EQ(nodes[2].at("name"), "coffee");

  const auto& edges = j.at("edges");
  ASSERT_EQ(edges.size(), 2u);
  EXPECT_EQ(edges[0].at("u").get<int>(), 0);
  EXPECT_EQ(edges[0].at("v").get<int>(), 1);
  EXPECT_DOUBLE_EQ(edges[0].at("length_m").get<double>(), 0.625);
  EXPECT_TRUE(edges[0].at("robot").get<bool>());
  EXPECT_TRUE(edges[0].at("human").get<bool>());
  EXPECT_FALSE(edges[1].at("robot").get<bool>());  // the human-only edge
  EXPECT_TRUE(edges[1].at("human").get<bool>());
  EXPECT_DOUBLE_EQ(edges[1].at("clearance_m").get<double>(), 0.21);
  // Every edge carries its path; a hand-built straight edge, the segment.
  EXPECT_EQ(edges[0].at("path"), nlohmann::json::parse("[[0.375, 0.5], [1.0, 0.5]]"));
  EXPECT_EQ(edges[1].at("path"), nlohmann::json::parse("[[1.0, 0.5], [1.3, 0.6], [1.625, 0.5]]"));

  const auto& vis = j.at("visibility");
  ASSERT_EQ(vis.size(), 3u);
  EXPECT_EQ(vis.at("0"), nlohmann::json::parse("[0, 1]"));
  EXPECT_EQ(vis.at("1"), nlohmann::json::parse("[0, 1, 2]"));
  EXPECT_EQ(vis.at("2"), nlohmann::json::parse("[1, 2]"));

  const auto& fov = j.at("fov");
  ASSERT_EQ(fov.size(), 4u);
  EXPECT_EQ(fov[3].at("edge").get<int>(), 1);
  EXPECT_EQ(fov[3].at("from").get<int>(), 2);
  EXPECT_EQ(fov[3].at("to").get<int>(), 1);
  EXPECT_EQ(fov[3].at("nodes"), nlohmann::json::parse("[1]"));

  const auto& dest = j.at("destinations");
  ASSERT_EQ(dest.size(), 2u);
  EXPECT_EQ(dest[1].at("name"), "coffee");
  EXPECT_EQ(dest[1].at("node").get<int>(), 2);
}

TEST(ExportGraphml, IsWellFormedEnoughAndDeclaresTheKeys) {
  const std::string x = export_graphml(export_map_fixture());
  EXPECT_EQ(x.rfind("<?xml", 0), 0u);
  EXPECT_NE(x.find("<graph id=\"G\" edgedefault=\"undirected\">"), std::string::npos);
  EXPECT_EQ(count_of(x, "<node "), 3u);
  EXPECT_EQ(count_of(x, "</node>"), 3u);
  EXPECT_EQ(count_of(x, "<edge "), 2u);
  EXPECT_EQ(count_of(x, "</edge>"), 2u);
  EXPECT_EQ(count_of(x, "<graphml"), 1u);
  EXPECT_EQ(count_of(x, "</graphml>"), 1u);
  EXPECT_EQ(count_of(x, "<data "), count_of(x, "</data>"));
  for (const char* key :
       {"for=\"node\" attr.name=\"x\" attr.type=\"double\"", "for=\"node\" attr.name=\"y\" attr.type=\"double\"",
        "for=\"node\" attr.name=\"kind\" attr.type=\"string\"", "for=\"node\" attr.name=\"name\" attr.type=\"string\"",
        "for=\"node\" attr.name=\"clearance_m\" attr.type=\"double\"",
        "for=\"edge\" attr.name=\"length_m\" attr.type=\"double\"",
        "for=\"edge\" attr.name=\"clearance_m\" attr.type=\"double\"",
        "for=\"edge\" attr.name=\"robot\" attr.type=\"boolean\"",
        "for=\"edge\" attr.name=\"human\" attr.type=\"boolean\"",
        "for=\"edge\" attr.name=\"path\" attr.type=\"string\""}) {
    EXPECT_NE(x.find(key), std::string::npos) << key;
  }
  // Names are escaped; the raw markup never appears.
  EXPECT_NE(x.find("desk &lt;A&amp;B&gt;"), std::string::npos);
  EXPECT_EQ(x.find("<A&B>"), std::string::npos);
  EXPECT_NE(x.find("source=\"1\" target=\"2\""), std::string::npos);
  EXPECT_NE(x.find("<data key=\"robot\">false</data><data key=\"human\">true</data>"), std::string::npos);
  EXPECT_NE(x.find("<data key=\"path\">[[1, 0.5], [1.3, 0.6], [1.625, 0.5]]</data>"), std::string::npos);
  // Every '<' opens a tag: no stray markup characters in text.
  EXPECT_EQ(count_of(x, "<"), count_of(x, ">"));
}

TEST(ExportGraphml, XmlEscapeCoversTheFiveEntitiesAndControlCharacters) {
  EXPECT_EQ(xml_escape("a&b<c>d\"e'f"), "a&amp;b&lt;c&gt;d&quot;e&apos;f");
  EXPECT_EQ(xml_escape(std::string("x\x01y")), "x y");
  EXPECT_EQ(xml_escape("caf\xc3\xa9"), "caf\xc3\xa9");  // UTF-8 passes through
}

class ExportCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::make_temp_dir("export");
    compiled_ = dir_ + "/tiny.fsm";
    save_artifact(export_map_fixture(), compiled_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  int run(const cli::Args& args) {
    out_.str("");
    err_.str("");
    return cli::run_export(args, out_, err_);
  }
  std::size_t err_lines() const {
    const std::string e = err_.str();
    return static_cast<std::size_t>(std::count(e.begin(), e.end(), '\n'));
  }
  std::string dir_, compiled_;
  std::ostringstream out_, err_;
};

TEST_F(ExportCli, WritesBothFormats) {
  const std::string json = dir_ + "/g.json", graphml = dir_ + "/g.graphml";
  ASSERT_EQ(run({compiled_, "--format", "json", "-o", json}), 0) << err_.str();
  EXPECT_EQ(read_text(json), export_json(load_artifact(compiled_)));
  ASSERT_EQ(run({compiled_, "--format", "graphml", "-o", graphml, "-q"}), 0) << err_.str();
  EXPECT_TRUE(err_.str().empty());
  EXPECT_EQ(read_text(graphml), export_graphml(load_artifact(compiled_)));
  // No temporary files left beside the outputs.
  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(dir_)) files += entry.is_regular_file();
  EXPECT_EQ(files, 3u);
}

TEST_F(ExportCli, BadArgumentsGiveOneLineAndExitTwo) {
  const std::string outfile = dir_ + "/g.json";
  EXPECT_EQ(run({compiled_, "-o", outfile}), 2);
  EXPECT_EQ(err_lines(), 1u);
  EXPECT_NE(err_.str().find("--format"), std::string::npos);
  EXPECT_EQ(run({compiled_, "--format", "yaml", "-o", outfile}), 2);
  EXPECT_EQ(err_lines(), 1u);
  EXPECT_NE(err_.str().find("yaml"), std::string::npos);
  EXPECT_EQ(run({compiled_, "--format", "json"}), 2);
  EXPECT_EQ(err_lines(), 1u);
  EXPECT_EQ(run({"--format", "json", "-o", outfile}), 2);
  EXPECT_EQ(err_lines(), 1u);
  EXPECT_EQ(run({dir_ + "/missing.fsm", "--format", "json", "-o", outfile}), 2);
  EXPECT_EQ(err_lines(), 1u);
  EXPECT_NE(err_.str().find("missing.fsm"), std::string::npos);
  EXPECT_EQ(run({compiled_, "--format", "json", "-o", outfile, "--bogus"}), 2);
  EXPECT_EQ(err_lines(), 1u);
  EXPECT_FALSE(fs::exists(outfile));
}

TEST_F(ExportCli, UnwritableOutputFailsAndLeavesNoFile) {
  const std::string outfile = dir_ + "/no/such/dir/g.json";
  EXPECT_NE(run({compiled_, "--format", "json", "-o", outfile}), 0);
  EXPECT_EQ(err_lines(), 1u);
  EXPECT_FALSE(fs::exists(outfile));
}

// networkx is optional: the check runs only where `import networkx` works.
TEST_F(ExportCli, NetworkxReadsTheGraphml) {
  if (std::system("python3 -c 'import networkx' >/dev/null 2>&1") != 0) GTEST_SKIP() << "networkx not installed";
  const std::string graphml = dir_ + "/g.graphml";
  ASSERT_EQ(run({compiled_, "--format", "graphml", "-o", graphml}), 0) << err_.str();
  const std::string script = dir_ + "/check.py";
  std::ofstream(script)
      << "import sys, networkx as nx\n"
         "g = nx.read_graphml(sys.argv[1], node_type=int)\n"
         "assert not g.is_directed()\n"
         "assert g.number_of_nodes() == 3 and g.number_of_edges() == 2\n"
         "assert g.nodes[0]['name'] == 'desk <A&B>', g.nodes[0]\n"
         "assert 'name' not in g.nodes[1]\n"
         "assert g.nodes[1]['kind'] == 'junction'\n"
         "assert abs(g.nodes[2]['x'] - 1.625) < 1e-12\n"
         "assert isinstance(g.nodes[2]['clearance_m'], float)\n"
         "e = g.edges[1, 2]\n"
         "assert e['robot'] is False and e['human'] is True, e\n"
         "assert abs(e['length_m'] - 0.656264528735224) < 1e-9 and abs(e['clearance_m'] - 0.21) < 1e-12\n"
         "assert e['path'] == '[[1, 0.5], [1.3, 0.6], [1.625, 0.5]]', e\n"
         "assert g.graph['resolution_m'] == 0.25\n";
  EXPECT_EQ(std::system(("python3 " + script + " " + graphml).c_str()), 0);
}

}  // namespace
}  // namespace foresight
