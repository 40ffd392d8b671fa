#include "follow_inputs.hpp"

#include <stdexcept>

#include "bench_cli.hpp"
#include "foresight/runtime/core/input_error.hpp"
#include "foresight/runtime/follow/follow_actions.hpp"

namespace foresight::cli {

CompiledMap load_follow_map(const std::string& input, std::ostream& err, bool quiet) {
  CompiledMap map = load_map_input(input, err, quiet);
  if (map.destinations.size() < 2 || map.person.paths.empty())
    throw InputError(input, "paths", "following needs destinations and the person's typical paths (a scenario.yaml)");
  return map;
}

QTableFile load_policy(const std::string& path) {
  try {
    return load_q_tables(path);
  } catch (const QTableFileError& e) {
    throw InputError(path, "policy", e.what());
  }
}

QTableFile load_policy_for(const std::string& path, const CompiledMap& map) {
  QTableFile policy = load_policy(path);
  try {
    follow::check_follow_graph_fingerprint(policy.manifest, map);
  } catch (const std::invalid_argument& e) {
    throw InputError(path, "graph_fingerprint", e.what());
  }
  return policy;
}

}  // namespace foresight::cli
