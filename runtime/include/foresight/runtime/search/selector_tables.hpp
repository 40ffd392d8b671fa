#pragma once
// What the `limited` and `full` selectors derive from one map and person
// model before they score anything: the nodes that can carry belief, P on
// them by rows, the observed and FOV sets restricted to them, the
// intersections, and, with dense distance tables, robot_route()'s steps
// between every two nodes (|nodes|^2 bytes) and, within a budget, every
// node's route tree (docs/finding.md, "Performance"). A selector builds its own
// on its first decision; built once here and handed to every selector of a
// benchmark (SelectorOptions::tables), it is not rebuilt per episode. It
// changes no number: a decision with or without it is the same.
//
// Immutable once built, so threads may share it. It remembers the map and
// model it was built for (by address, with their sizes) and is ignored for
// any other; both must outlive it.
#include <cstddef>
#include <memory>

#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/search/person_hmm.hpp"

namespace foresight::search {

namespace detail {
struct SupportTables;
}

class SelectorTables {
 public:
  // Up to this size (about 22 bytes per node pair: find1 1.6 MB, 1,380 nodes
  // at most) every robot node's route tree is kept as well.
  static constexpr double kDefaultRouteForestBytes = 40.0 * 1024.0 * 1024.0;

  // Throws std::invalid_argument when the model has not one state per map node.
  SelectorTables(const CompiledMap& map, const PersonHmm& hmm, double route_forest_bytes = kDefaultRouteForestBytes);
  ~SelectorTables();
  SelectorTables(const SelectorTables&) = delete;
  SelectorTables& operator=(const SelectorTables&) = delete;

  // Nodes that can carry belief (the support the predictions are kept on).
  std::size_t support_size() const;
  // Whether robot_route()'s steps are tabled (maps with dense distance
  // tables, route_tree.hpp's RobotRouteSteps): `full` then tells which
  // candidates' routes are the route tree's without walking robot_route().
  bool has_route_steps() const;
  // Whether every robot node's route tree is kept (dense tables, within the budget).
  bool has_route_forest() const;
  const detail::SupportTables& data() const { return *data_; }

 private:
  std::unique_ptr<detail::SupportTables> data_;
};

}  // namespace foresight::search
