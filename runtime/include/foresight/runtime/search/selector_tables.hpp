#pragma once
// What the `limited` and `full` selectors derive from one map and person
// model before they score anything: the nodes that can carry belief, P on
// them by rows, the observed and FOV sets restricted to them, the
// intersections, and robot_route()'s steps between every two nodes (dense
// tables only; |nodes|^2 bytes) (docs/finding.md, "Performance"). A selector builds its own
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
  // Throws std::invalid_argument when the model has not one state per map node.
  SelectorTables(const CompiledMap& map, const PersonHmm& hmm);
  ~SelectorTables();
  SelectorTables(const SelectorTables&) = delete;
  SelectorTables& operator=(const SelectorTables&) = delete;

  // Nodes that can carry belief (the support the predictions are kept on).
  std::size_t support_size() const;
  // Whether robot_route()'s steps are tabled (maps with dense distance
  // tables, route_tree.hpp's RobotRouteSteps): `full` then tells which
  // candidates' routes are the route tree's without walking robot_route().
  bool has_route_steps() const;
  const detail::SupportTables& data() const { return *data_; }

 private:
  std::unique_ptr<detail::SupportTables> data_;
};

}  // namespace foresight::search
