#pragma once
// `foresight view --policy POLICY.fsq`: what a follow policy (follow-train's
// Q-tables) does on this map, for the viewer (render/view_policy.hpp). For
// every start destination with a table, every robot node r and every
// predicted person node p: the action the learned policy decides (the
// runtime's LearnedFollowPolicy with the file's variant and visit counts)
// and the action of the variant's rule (follow_heuristic_step), both in one
// decision context: the person out of view, last seen and predicted at p,
// lost one step ago, the robot not standing still.
#include <string>

#include "foresight/render/view_policy.hpp"
#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/core/q_table.hpp"

namespace foresight::cli {

// Maps with more nodes give N * N tables too large for a page.
constexpr std::size_t kMaxPolicyViewNodes = 2048;

// Throws std::invalid_argument for a map over kMaxPolicyViewNodes or tables
// whose layout does not fit the map.
render::ViewPolicy view_policy_table(const CompiledMap& map, const QTableFile& file, const std::string& name);

}  // namespace foresight::cli
