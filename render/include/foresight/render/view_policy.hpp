#pragma once
// A follow policy as the viewer page shows it (`foresight view --policy`):
// for the robot standing at node r and the person predicted at node p (out
// of view), the action the learned policy picks and the action of the rule
// it was trained against (the variant's heuristic, follow_heuristic.hpp), so
// the page can show, at a selected node, what the policy does and where it
// overrides the rule. The CLI computes it with the runtime's policy
// (tools/view_policy_table.hpp); the page builder only reads it.
#include <cstdint>
#include <string>
#include <vector>

#include "foresight/runtime/core/ids.hpp"

namespace foresight::render {

// Action codes: 0 wait, 1 observe (360°), 2 + j move to moves[r][j].
struct ViewPolicyTable {
  std::string start;                  // the start destination the table was trained for
  std::vector<std::uint8_t> learned;  // N * N, index r * N + p
  std::vector<std::uint8_t> rule;     // N * N
};

struct ViewPolicy {
  std::string name;                        // the file's name
  std::string variant;                     // the variant it was trained as (follow_variant.hpp)
  std::vector<std::vector<NodeId>> moves;  // per node: the robot-passable neighbours, ascending (action 2 + j)
  std::vector<ViewPolicyTable> tables;
};

}  // namespace foresight::render
