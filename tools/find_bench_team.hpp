#pragma once
// find-bench --robots K (K >= 2): the team methods' paired evaluation
// (planning/evaluation/team_benchmark.hpp) as JSON in find-bench's layout
// and as a table (docs/team-search.md).
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "foresight/planning/evaluation/team_benchmark.hpp"

namespace foresight::cli {

nlohmann::ordered_json team_bench_json(const std::string& environment, double step_s, const TeamBenchmarkResult& r,
                                       const TeamBenchmarkSummary& s, bool has_time_limit);
void print_team_table(std::ostream& out, const std::string& environment, const TeamBenchmarkResult& r,
                      const TeamBenchmarkSummary& s, bool has_time_limit);

}  // namespace foresight::cli
