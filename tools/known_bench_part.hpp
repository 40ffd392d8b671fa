#pragma once
// known-bench's share of sharding (docs/cluster.md): the test sets'
// statistics of its JSON document (shared by the unsharded run and
// `foresight merge`), a shard's per-run records, and the merge of all
// shards' records. The runs are numbered over the sets in order.
#include <nlohmann/json.hpp>
#include <vector>

#include "bench_part.hpp"
#include "foresight/planning/evaluation/known_benchmark.hpp"

namespace foresight::cli {

// The document's "sets": per set its size, the learned policy's gains
// against the baselines and the variant's ("shortest_path_after_arrival").
nlohmann::ordered_json known_sets_json(const std::vector<KnownSetResult>& sets);

// What summarize_known_set reads, for the runs of `report.run_range`: per
// set its name, trajectories, runs and block, and per run the robot start,
// the oracle distance and each method's outcome.
nlohmann::ordered_json known_records_json(const KnownBenchReport& report);

// The document of the unsharded run from checked known-bench parts.
nlohmann::ordered_json merge_known_parts(const std::vector<LoadedPart>& parts);

}  // namespace foresight::cli
