// The selectors' shared tables (selector_tables.hpp).
#include "foresight/runtime/search/selector_tables.hpp"

#include <stdexcept>
#include <string>
#include <utility>

#include "search/support_tables.hpp"

namespace foresight::search {

SelectorTables::SelectorTables(const CompiledMap& map, const PersonHmm& hmm, double route_forest_bytes)
    : data_(std::make_unique<detail::SupportTables>()) {
  const std::size_t n = map.node_count();
  if (hmm.node_count() != n || map.adjacency.size() != n || map.visible_nodes.size() != n ||
      map.fov_nodes.size() != 2 * map.edges.size()) {
    throw std::invalid_argument("SelectorTables: the HMM (" + std::to_string(hmm.node_count()) +
                                " states) and the map (" + std::to_string(n) +
                                " nodes, with adjacency and visibility sets) do not fit");
  }
  data_->build(map, hmm, nullptr, nullptr);
  RobotRouteSteps steps = robot_route_steps(map, data_->arcs);
  if (steps.empty()) return;
  if (RobotRouteForest::bytes_for(n) <= route_forest_bytes) {
    data_->route_forest = std::make_shared<const RobotRouteForest>(robot_route_forest(map, data_->arcs, steps));
  }
  data_->route_steps = std::make_shared<const RobotRouteSteps>(std::move(steps));
}

SelectorTables::~SelectorTables() = default;

std::size_t SelectorTables::support_size() const { return data_->nodes.size(); }

bool SelectorTables::has_route_steps() const { return data_->route_steps != nullptr; }

bool SelectorTables::has_route_forest() const { return data_->route_forest != nullptr; }

}  // namespace foresight::search
