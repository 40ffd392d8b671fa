#pragma once
// Training split by start destination (docs/cluster.md): `follow-train
// --start NAME` writes a Q-table file holding that start's tables and a few
// "part.*" manifest keys; `foresight merge-policies` checks the parts and
// writes the file one follow-train run over all starts writes.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "foresight/runtime/core/q_table.hpp"

namespace foresight::cli {

// Marks `file` (trained with only_start = start) as the part of `start`
// among `starts` (all starts, table order), trained with `arguments`
// (canonical_arguments, --start left out).
void mark_policy_part(QTableFile& file, const std::string& start, const std::vector<std::string>& starts,
                      const nlohmann::ordered_json& arguments);

// The parts in any order: each start of the parts' list exactly once, all
// of one version, arguments and manifest (but the training trajectories,
// which are summed). InputError naming the file and the key otherwise.
QTableFile merge_policy_parts(const std::vector<std::string>& paths);

}  // namespace foresight::cli
