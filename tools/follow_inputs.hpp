#pragma once
// Inputs of the following commands (follow-*, assist-bench), with one-line
// errors naming the file and the field.
#include <iosfwd>
#include <string>

#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/core/q_table.hpp"

namespace foresight::cli {

// A scenario (compiled here) or a compiled map with destinations and typical
// paths; InputError otherwise.
CompiledMap load_follow_map(const std::string& input, std::ostream& err, bool quiet);
// Q-tables from follow-train; InputError (field "policy") when unreadable.
QTableFile load_policy(const std::string& path);
// load_policy, and InputError (field "graph_fingerprint") when the tables
// were trained on another map.
QTableFile load_policy_for(const std::string& path, const CompiledMap& map);

}  // namespace foresight::cli
