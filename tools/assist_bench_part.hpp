#pragma once
// assist-bench's share of sharding (docs/cluster.md): the statistics of its
// JSON document (shared by the unsharded run and `foresight merge`), a
// shard's per-run records, and the merge of all shards' records.
#include <nlohmann/json.hpp>
#include <vector>

#include "bench_part.hpp"
#include "foresight/planning/evaluation/assist_benchmark.hpp"

namespace foresight::cli {

// Sets j["methods"] and j["pairs"]; keys already in `j` keep their place.
void add_assist_summary_json(nlohmann::ordered_json& j, const std::vector<AssistMethodSummary>& methods,
                             const std::vector<AssistPairSummary>& pairs);

// What the summaries read: the step and, per method and run, found, first
// find, time with the person, losses, refind times, arrivals, duration.
nlohmann::ordered_json assist_records_json(const AssistBenchmarkResult& result);

// The document of the unsharded run from checked assist-bench parts.
nlohmann::ordered_json merge_assist_parts(const std::vector<LoadedPart>& parts);

}  // namespace foresight::cli
