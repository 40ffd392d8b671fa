#pragma once
// follow-bench's share of sharding (docs/cluster.md): the statistics of its
// JSON document (shared by the unsharded run and `foresight merge`), a
// shard's per-run records, and the merge of all shards' records.
#include <nlohmann/json.hpp>
#include <vector>

#include "bench_part.hpp"
#include "foresight/planning/evaluation/follow_benchmark.hpp"

namespace foresight::cli {

// Sets j["methods"]: per method the path, failures, visibility, tests
// against direct and the routes; a key already in `j` keeps its place.
void add_follow_summary_json(nlohmann::ordered_json& j, const std::vector<FollowMethodSummary>& summary);

// What summarize_follow_benchmark reads: the step, the variant, and per
// method and run the trajectory, route, outcome, path, steps, observations
// and metrics.
nlohmann::ordered_json follow_records_json(const FollowBenchmarkResult& result);

// The document of the unsharded run from checked follow-bench parts.
nlohmann::ordered_json merge_follow_parts(const std::vector<LoadedPart>& parts);

}  // namespace foresight::cli
