#pragma once
// find-bench's share of sharding (docs/cluster.md): the statistics of its
// JSON document (shared by the unsharded run and `foresight merge`, so the
// two print the same bytes), a shard's per-episode records, and the merge of
// the records of all shards back into one result.
#include <nlohmann/json.hpp>
#include <vector>

#include "bench_part.hpp"
#include "foresight/planning/evaluation/find_benchmark.hpp"

namespace foresight::cli {

// Sets j["methods"] (per method: mean, median, ci95, relative times,
// switched, found, path) and j["paired_t_tests"]; keys already in `j` keep
// their place.
void add_find_summary_json(nlohmann::ordered_json& j, const FindBenchmarkSummary& s);
// --time-decisions: each method's mean_decision_us.
void add_find_decision_times(nlohmann::ordered_json& j, const FindBenchmarkSummary& s);

// Per method and episode of a shard what summarize() reads: found, search
// time, switched, steps, path, decisions and their wall time, replay walk.
nlohmann::ordered_json find_records_json(const FindBenchmarkResult& result, bool time_decisions);

// The document of the unsharded run, from checked parts (read_parts) of
// find-bench: records concatenated in run order, then the same summary.
nlohmann::ordered_json merge_find_parts(const std::vector<LoadedPart>& parts);

}  // namespace foresight::cli
