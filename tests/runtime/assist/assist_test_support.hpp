#pragma once
// Shared by the assist tests: the loop map (search_test_map.hpp) with a
// person who keeps walking, and Q-tables of one value for every destination.
#include <string>

#include "foresight/runtime/assist/assist_simulation.hpp"
#include "foresight/runtime/core/q_table.hpp"
#include "foresight/runtime/follow/follow_actions.hpp"
#include "runtime/search/search_test_map.hpp"

namespace foresight::test {

inline CompiledMap assist_loop_map() { return assist::keep_visiting(loop_map()); }

// One table per destination, every entry `value`.
inline QTableFile flat_tables(const CompiledMap& m, double value = 0.0) {
  const follow::FollowActionSpace space(m);
  QTableFile file;
  file.manifest["graph_fingerprint"] = follow::follow_graph_fingerprint(m);
  for (const Destination& d : m.destinations) file.tables.push_back({d.name, QTable(space.action_counts(), value)});
  return file;
}

}  // namespace foresight::test
