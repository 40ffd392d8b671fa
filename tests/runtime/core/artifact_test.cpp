// Artifact round trip and rejection of wrong versions, flipped bytes and truncation.
#include "foresight/runtime/core/artifact.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "test_paths.hpp"

namespace foresight {
namespace {

namespace fs = std::filesystem;

CompiledMap small_map() {
  CompiledMap m;
  m.manifest = {{"tool", "test"}, {"max_cell_to_node_m", "1.25"}};
  m.source_hash = 0x1234567890abcdefULL;
  m.parameters.robot.radius_m = 0.31;
  m.parameters.robot.footprint = {{0.5, 0.2}, {-0.5, 0.2}, {-0.5, -0.2}};
  m.parameters.human.visits = 7;
  m.grid.width_cells = 3;
  m.grid.height_cells = 2;
  m.grid.resolution_m = 0.5;
  m.grid.origin_x_m = -1.0;
  m.grid.origin_y_m = 2.0;
  m.grid.cells = {CellState::kFree, CellState::kFree,    CellState::kOccupied,
                  CellState::kFree, CellState::kUnknown, CellState::kFree};
  m.nodes = {{{-0.75, 2.25}, NodeKind::kDestination, 0.25, "desk"},
             {{-0.25, 2.25}, NodeKind::kCorridor, 0.2, ""},
             {{0.25, 2.75}, NodeKind::kRoom, 0.1, ""}};
  // Edge 1 bends round the occupied cell: its path and its length agree.
  const std::vector<Point2> bend{{-0.25, 2.25}, {-0.2, 2.6}, {0.25, 2.75}};
  m.edges = {
      {NodeId(0), NodeId(1), 0.5, 0.25, true, true, {}},
      {NodeId(1), NodeId(2), distance_m(bend[0], bend[1]) + distance_m(bend[1], bend[2]), 0.21, false, true, bend}};
  m.parameters.cleanup.speck_area_m2 = 0.07;
  m.parameters.cleanup.unknown_speck_area_m2 = 0.3;
  m.destinations = {{"desk", NodeId(0)}};
  m.cell_to_node = {0, 1, -1, 0, -1, 2};
  m.node_component = {0, 0, 0};
  m.component_count = 1;
  m.visible_nodes = {{NodeId(0), NodeId(1)}, {NodeId(0), NodeId(1), NodeId(2)}, {NodeId(1), NodeId(2)}};
  m.visibility_polygons = {{{-1, 2}, {0, 2}, {0, 3}}, {}, {{0, 2}, {0.5, 2}, {0.5, 3}, {0, 3}}};
  m.fov_nodes = {{NodeId(0)}, {NodeId(1), NodeId(0)}, {NodeId(1), NodeId(2)}, {NodeId(2)}};
  const float inf = kUnreachable;
  m.robot_distance_m = {0, 0.5f, inf, 0.5f, 0, inf, inf, inf, 0};
  m.human_distance_m = {0, 0.5f, 1.2f, 0.5f, 0, 0.7f, 1.2f, 0.7f, 0};
  m.free_space_rings = {{{-1, 2}, {0, 2}, {0, 3}, {-1, 3}}};
  m.destinations.push_back({"door", NodeId(2)});
  m.person.transition = {{0.0, 1.0}, {1.0, 0.0}};
  m.person.paths = {{0, 1, 2.5, {{-0.75, 2.25}, {0.25, 2.75}}, {NodeId(0), NodeId(1), NodeId(2)}}};
  return m;
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

ArtifactErrorCode load_error(const std::string& path) {
  try {
    load_artifact(path);
  } catch (const ArtifactError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << "message names the file: " << e.what();
    return e.code();
  }
  ADD_FAILURE() << "load_artifact accepted " << path;
  return ArtifactErrorCode::kMalformed;
}

class ArtifactTest : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::make_temp_dir("artifact");
    path_ = (fs::path(dir_) / "map.fsm").string();
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string dir_, path_;
};

TEST_F(ArtifactTest, RoundTripKeepsEverything) {
  const CompiledMap m = small_map();
  save_artifact(m, path_);
  const CompiledMap r = load_artifact(path_);
  EXPECT_EQ(r.format_version, kArtifactFormatVersion);
  EXPECT_EQ(r.source_hash, m.source_hash);
  EXPECT_EQ(r.manifest, m.manifest);
  EXPECT_DOUBLE_EQ(r.parameters.robot.radius_m, 0.31);
  EXPECT_EQ(r.parameters.robot.footprint, m.parameters.robot.footprint);
  EXPECT_EQ(r.parameters.human.visits, 7);
  EXPECT_EQ(r.grid.width_cells, 3);
  EXPECT_DOUBLE_EQ(r.grid.origin_x_m, -1.0);
  EXPECT_EQ(r.grid.cells, m.grid.cells);
  ASSERT_EQ(r.nodes.size(), 3u);
  EXPECT_EQ(r.nodes[0].name, "desk");
  EXPECT_EQ(r.nodes[2].kind, NodeKind::kRoom);
  EXPECT_DOUBLE_EQ(r.nodes[1].position.x_m, -0.25);
  ASSERT_EQ(r.edges.size(), 2u);
  EXPECT_FALSE(r.edges[1].robot_passable);
  EXPECT_TRUE(r.edges[1].human_passable);
  EXPECT_DOUBLE_EQ(r.edges[1].length_m, m.edges[1].length_m);
  EXPECT_TRUE(r.edges[0].path.empty());
  ASSERT_EQ(r.edges[1].path.size(), 3u);
  EXPECT_DOUBLE_EQ(r.edges[1].path[1].y_m, 2.6);
  EXPECT_DOUBLE_EQ(r.parameters.cleanup.speck_area_m2, 0.07);
  EXPECT_DOUBLE_EQ(r.parameters.cleanup.unknown_speck_area_m2, 0.3);
  EXPECT_EQ(r.destinations[0].node, NodeId(0));
  EXPECT_EQ(r.person.transition, m.person.transition);
  ASSERT_EQ(r.person.paths.size(), 1u);
  EXPECT_EQ(r.person.paths[0].to, 1);
  EXPECT_DOUBLE_EQ(r.person.paths[0].weight, 2.5);
  EXPECT_EQ(r.person.paths[0].nodes, m.person.paths[0].nodes);
  EXPECT_DOUBLE_EQ(r.person.paths[0].points[1].y_m, 2.75);
  EXPECT_EQ(r.person.human.visits, 7) << "person.human comes from the parameters";
  ASSERT_EQ(r.cell_node_count(), m.cell_to_node.size());  // loaded as runs
  for (std::size_t c = 0; c < m.cell_to_node.size(); ++c) EXPECT_EQ(r.cell_node(c), m.cell_to_node[c]) << c;
  EXPECT_EQ(r.mapped_cell_count(), 4u);
  EXPECT_EQ(r.visible_nodes, m.visible_nodes);
  EXPECT_EQ(r.fov_nodes, m.fov_nodes);
  ASSERT_EQ(r.visibility_polygons.size(), 3u);
  EXPECT_EQ(r.visibility_polygons[2].size(), 4u);
  EXPECT_EQ(r.robot_distance(NodeId(0), NodeId(2)), kUnreachable);
  EXPECT_FLOAT_EQ(r.human_distance(NodeId(0), NodeId(2)), 1.2f);
  ASSERT_EQ(r.adjacency.size(), 3u);
  EXPECT_EQ(r.adjacency[1].size(), 2u);
  EXPECT_EQ(r.node_at(-0.9, 2.1), NodeId(0));
  EXPECT_FALSE(r.node_at(0.4, 2.1).valid());  // occupied cell
}

TEST_F(ArtifactTest, AMapWithoutDenseTablesRoundTripsAndAnswersFromRows) {
  CompiledMap m = small_map();
  m.robot_distance_m.clear();
  m.human_distance_m.clear();
  save_artifact(m, path_);
  const CompiledMap r = load_artifact(path_);
  EXPECT_TRUE(r.robot_distance_m.empty());
  EXPECT_TRUE(r.human_distance_m.empty());
  EXPECT_EQ(r.human_distance(NodeId(0), NodeId(1)), 0.5F);
  EXPECT_EQ(r.human_distance(NodeId(0), NodeId(2)), static_cast<float>(0.5 + m.edges[1].length_m));
  EXPECT_EQ(r.robot_distance(NodeId(0), NodeId(2)), kUnreachable);  // edge 1 is human-only
  // One table without the other is malformed.
  m.human_distance_m.assign(9, 0.0F);
  save_artifact(m, path_);
  EXPECT_EQ(load_error(path_), ArtifactErrorCode::kMalformed);
}

// A loaded map keeps the cell table as runs; saving it again gives the same bytes.
TEST_F(ArtifactTest, ALoadedMapSavesToTheSameBytes) {
  save_artifact(small_map(), path_);
  const std::string first = read_bytes(path_);
  const CompiledMap loaded = load_artifact(path_);
  EXPECT_TRUE(loaded.cell_to_node.empty());
  EXPECT_FALSE(loaded.cell_to_node_runs.empty());
  save_artifact(loaded, path_);
  EXPECT_EQ(read_bytes(path_), first);
}

// The checksum episode files record: the CRC-32 in the saved file's header,
// for the map that was saved and for the map loaded back; another map differs.
TEST_F(ArtifactTest, ChecksumIsTheHeadersCrcBeforeAndAfterLoading) {
  const CompiledMap m = small_map();
  save_artifact(m, path_);
  const std::string bytes = read_bytes(path_);
  ASSERT_GE(bytes.size(), 28u);
  std::uint32_t header = 0;
  for (int b = 0; b < 4; ++b)
    header |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[24 + b])) << (8 * b);
  EXPECT_EQ(artifact_checksum(m), header);
  EXPECT_EQ(artifact_checksum(load_artifact(path_)), header);
  CompiledMap other = m;
  other.nodes[0].position.x_m += 0.25;
  EXPECT_NE(artifact_checksum(other), header);
}

TEST_F(ArtifactTest, OverTheLoadMemoryBudgetIsRefusedBeforeDecoding) {
  save_artifact(small_map(), path_);
  ResourceLimits tight;
  tight.max_load_memory_bytes = 16;  // the file alone is more
  try {
    load_artifact(path_, tight);
    ADD_FAILURE() << "accepted";
  } catch (const ArtifactError& e) {
    EXPECT_EQ(e.code(), ArtifactErrorCode::kTooLarge);
    EXPECT_NE(std::string(e.what()).find("memory budget"), std::string::npos) << e.what();
  }
}

TEST_F(ArtifactTest, SavingIsDeterministic) {
  save_artifact(small_map(), path_);
  const std::string first = read_bytes(path_);
  save_artifact(small_map(), path_);
  EXPECT_EQ(read_bytes(path_), first);
}

TEST_F(ArtifactTest, EveryFlippedByteIsRejected) {
  save_artifact(small_map(), path_);
  const std::string good = read_bytes(path_);
  const std::string bad = (fs::path(dir_) / "bad.fsm").string();
  for (std::size_t i = 0; i < good.size(); ++i) {
    std::string corrupt = good;
    corrupt[i] = static_cast<char>(corrupt[i] ^ 0x10);
    write_bytes(bad, corrupt);
    EXPECT_THROW(load_artifact(bad), ArtifactError) << "flipped byte " << i << " accepted";
  }
}

TEST_F(ArtifactTest, PayloadCorruptionIsAChecksumMismatch) {
  save_artifact(small_map(), path_);
  std::string bytes = read_bytes(path_);
  bytes[bytes.size() / 2] ^= 0x01;
  write_bytes(path_, bytes);
  EXPECT_EQ(load_error(path_), ArtifactErrorCode::kChecksumMismatch);
}

TEST_F(ArtifactTest, TruncatedFileIsRejected) {
  save_artifact(small_map(), path_);
  const std::string good = read_bytes(path_);
  for (std::size_t keep : {std::size_t{4}, std::size_t{20}, good.size() / 2, good.size() - 1}) {
    write_bytes(path_, good.substr(0, keep));
    const auto code = load_error(path_);
    EXPECT_TRUE(code == ArtifactErrorCode::kTruncated || code == ArtifactErrorCode::kNotAnArtifact) << keep;
  }
}

TEST_F(ArtifactTest, WrongVersionIsRejectedWithAHint) {
  save_artifact(small_map(), path_);
  std::string bytes = read_bytes(path_);
  bytes[8] = static_cast<char>(kArtifactFormatVersion + 1);
  write_bytes(path_, bytes);
  EXPECT_EQ(load_error(path_), ArtifactErrorCode::kWrongVersion);
  try {
    load_artifact(path_);
  } catch (const ArtifactError& e) {
    EXPECT_NE(std::string(e.what()).find("foresight compile"), std::string::npos) << e.what();
  }
}

TEST_F(ArtifactTest, VersionFourIsUpgradedToAnUnrotatedGrid) {
  // The corridor fuzz fixture as `foresight compile` wrote it before GRID
  // carried a yaw (tests/fixtures/artifacts/corridor_v4_fsm).
  const std::string v4 = test::fixtures_dir() + "/artifacts/corridor_v4_fsm";
  const CompiledMap old_map = load_artifact(v4);
  EXPECT_EQ(old_map.format_version, 4u);
  EXPECT_EQ(old_map.grid.origin_yaw_rad, 0.0);
  ASSERT_GT(old_map.nodes.size(), 0u);
  // Written again it is a version-5 file of the same map.
  save_artifact(old_map, path_);
  const CompiledMap again = load_artifact(path_);
  EXPECT_EQ(again.format_version, kArtifactFormatVersion);
  EXPECT_EQ(again.grid.cells, old_map.grid.cells);
  ASSERT_EQ(again.nodes.size(), old_map.nodes.size());
  for (std::size_t k = 0; k < again.nodes.size(); ++k) {
    EXPECT_EQ(again.nodes[k].position.x_m, old_map.nodes[k].position.x_m);
    EXPECT_EQ(again.nodes[k].position.y_m, old_map.nodes[k].position.y_m);
  }
  EXPECT_EQ(again.visible_nodes, old_map.visible_nodes);
}

TEST_F(ArtifactTest, GridYawSurvivesTheRoundTrip) {
  CompiledMap rotated = small_map();
  rotated.grid.origin_yaw_rad = -2.5;
  save_artifact(rotated, path_);
  EXPECT_EQ(load_artifact(path_).grid.origin_yaw_rad, -2.5);
}

TEST_F(ArtifactTest, NotAnArtifactAndMissingFile) {
  write_bytes(path_, "image: map.pgm\nresolution: 0.05\n");
  EXPECT_EQ(load_error(path_), ArtifactErrorCode::kNotAnArtifact);
  EXPECT_EQ(load_error((fs::path(dir_) / "missing.fsm").string()), ArtifactErrorCode::kCannotOpen);
}

// A writer bug (checksum fine, contents inconsistent) is refused as malformed.
TEST_F(ArtifactTest, EdgePathsMustMatchTheirEdges) {
  CompiledMap off_the_node = small_map();
  off_the_node.edges[1].path.front().x_m += 0.01;
  save_artifact(off_the_node, path_);
  EXPECT_EQ(load_error(path_), ArtifactErrorCode::kMalformed);

  CompiledMap wrong_length = small_map();
  wrong_length.edges[1].length_m += 0.1;
  save_artifact(wrong_length, path_);
  EXPECT_EQ(load_error(path_), ArtifactErrorCode::kMalformed);

  CompiledMap one_point = small_map();
  one_point.edges[1].path.resize(1);
  save_artifact(one_point, path_);
  EXPECT_EQ(load_error(path_), ArtifactErrorCode::kMalformed);
}

TEST_F(ArtifactTest, FailedWriteLeavesNoFile) {
  const std::string target = (fs::path(dir_) / "no_such_dir" / "map.fsm").string();
  EXPECT_THROW(save_artifact(small_map(), target), ArtifactError);
  EXPECT_FALSE(fs::exists(target));
  save_artifact(small_map(), path_);
  std::size_t files = 0;
  for (const auto& f : fs::directory_iterator(dir_)) files += f.is_regular_file();
  EXPECT_EQ(files, 1u) << "no temporary file left behind";
}

}  // namespace
}  // namespace foresight
