#pragma once
// find-bench --robots K (K >= 2): the team methods' paired evaluation
// (planning/evaluation/team_benchmark.hpp) as JSON in find-bench's layout
// and as a table (docs/team-search.md).
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "foresight/planning/evaluation/team_benchmark.hpp"
#include "team_episode_file.hpp"

namespace foresight::cli {

nlohmann::ordered_json team_bench_json(const std::string& environment, double step_s, const TeamBenchmarkResult& r,
                                       const TeamBenchmarkSummary& s, bool has_time_limit);
void print_team_table(std::ostream& out, const std::string& environment, const TeamBenchmarkResult& r,
                      const TeamBenchmarkSummary& s, bool has_time_limit);

// --episode-json: the benchmark's run `run` of `method` again (the same
// seed and options), with its trace.
TeamEpisodeFile team_episode_file(const CompiledMap& map, const search::PersonHmm& hmm, const std::string& environment,
                                  const TeamBenchmarkOptions& options, search::TeamMethod method, std::int64_t run);

}  // namespace foresight::cli
