// Builds a two-node map, writes and re-reads it through the installed
// runtime; then loads the artifact given on the command line (compiled by the
// installed CLI) and asks it for the node at each node's position.
#include <cstdio>
#include <filesystem>

#include "foresight/runtime/core/artifact.hpp"

int main(int argc, char** argv) {
  foresight::CompiledMap map;
  map.grid.width_cells = 2;
  map.grid.height_cells = 1;
  map.grid.resolution_m = 1.0;
  map.grid.cells = {foresight::CellState::kFree, foresight::CellState::kFree};
  map.nodes.resize(2);
  map.nodes[1].position = {1.5, 0.5};
  map.edges.push_back({foresight::NodeId(0), foresight::NodeId(1), 1.0, 0.5, true, true});
  map.cell_to_node = {0, 1};
  map.node_component = {0, 0};
  map.component_count = 1;
  map.visible_nodes = {{foresight::NodeId(0), foresight::NodeId(1)}, {foresight::NodeId(0), foresight::NodeId(1)}};
  map.visibility_polygons.resize(2);
  map.fov_nodes.resize(2);
  map.robot_distance_m = {0, 1, 1, 0};
  map.human_distance_m = {0, 1, 1, 0};
  const auto path = (std::filesystem::temp_directory_path() / "foresight-consumer.fsm").string();
  foresight::save_artifact(map, path);
  const auto loaded = foresight::load_artifact(path);
  std::filesystem::remove(path);
  if (loaded.nodes.size() != 2 || loaded.robot_distance(foresight::NodeId(0), foresight::NodeId(1)) != 1.0f) {
    std::puts("consumer: round trip FAILED");
    return 1;
  }
  std::puts("consumer: round trip ok");
  if (argc < 2) return 0;
  try {
    const foresight::CompiledMap map = foresight::load_artifact(argv[1]);
    std::size_t found = 0;
    for (std::size_t k = 0; k < map.nodes.size(); ++k) {
      const auto& p = map.nodes[k].position;
      found += map.node_at(p.x_m, p.y_m).valid() ? 1 : 0;
    }
    if (map.nodes.empty() || found != map.nodes.size()) {
      std::printf("consumer: %s: %zu of %zu nodes found at their positions\n", argv[1], found, map.nodes.size());
      return 1;
    }
    std::printf("consumer: loaded %s: %zu nodes, %zu edges\n", argv[1], map.nodes.size(), map.edges.size());
  } catch (const foresight::ArtifactError& e) {
    std::printf("consumer: %s\n", e.what());
    return 1;
  }
  return 0;
}
