#include "find_bench_part.hpp"

#include <string>

#include "bench_cli.hpp"
#include "foresight/runtime/core/input_error.hpp"

namespace foresight::cli {

using json = nlohmann::ordered_json;

namespace {

// The columns of a method's records, in the order find_records_json writes them.
constexpr const char* kFound = "found";
constexpr const char* kSearchTime = "search_time_s";
constexpr const char* kSwitched = "switched_to_greedy";
constexpr const char* kSteps = "steps";
constexpr const char* kPath = "robot_path_m";
constexpr const char* kDecisions = "decisions";
constexpr const char* kDecisionTime = "decision_s";
constexpr const char* kReplayWalk = "replay_start_walk";

// Appends the episodes of one method's records to `out`.
void read_method_records(const json& m, std::size_t runs, const std::string& path, const std::string& field,
                         std::vector<search::EpisodeResult>& out) {
  const auto column = [&](const char* key) -> const json& { return part_array(m, key, runs, path, field + "." + key); };
  const json& found = column(kFound);
  const json& time = column(kSearchTime);
  const json& switched = column(kSwitched);
  const json& steps = column(kSteps);
  const json& robot_path = column(kPath);
  const json& decisions = column(kDecisions);
  const json& decision_s = column(kDecisionTime);
  const json& walk = column(kReplayWalk);
  for (std::size_t k = 0; k < runs; ++k) {
    const std::string at = "[" + std::to_string(k) + "]";
    search::EpisodeResult e;
    e.found = read_bool(found[k], path, field + "." + kFound + at);
    e.search_time_s = read_exact_number(time[k], path, field + "." + kSearchTime + at);
    e.switched_to_greedy = read_bool(switched[k], path, field + "." + kSwitched + at);
    e.steps = read_integer(steps[k], path, field + "." + kSteps + at);
    e.robot_path_m = read_exact_number(robot_path[k], path, field + "." + kPath + at);
    e.decisions = read_integer(decisions[k], path, field + "." + kDecisions + at);
    e.decision_s = read_exact_number(decision_s[k], path, field + "." + kDecisionTime + at);
    e.replay_start_walk = static_cast<std::int32_t>(read_integer(walk[k], path, field + "." + kReplayWalk + at));
    out.push_back(e);
  }
}

}  // namespace

void add_find_summary_json(json& j, const FindBenchmarkSummary& s) {
  json methods = json::object();
  for (const FindMethodSummary& m : s.methods) {
    json e;
    e["mean_search_s"] = fixed_number(m.search_s.mean);
    e["median_search_s"] = fixed_number(m.search_s.median);
    e["ci95_s"] = fixed_number(m.search_s.ci95_half_width);
    e["relative_to_greedy_pct"] = m.relative_to_greedy ? fixed_number(m.relative_to_greedy->percent) : json(nullptr);
    e["relative_to_greedy_ci95_pct"] =
        m.relative_to_greedy ? fixed_number(m.relative_to_greedy->ci95_half_width_percent) : json(nullptr);
    e["relative_to_one_step_pct"] =
        m.relative_to_one_step ? fixed_number(m.relative_to_one_step->percent) : json(nullptr);
    e["relative_to_one_step_ci95_pct"] =
        m.relative_to_one_step ? fixed_number(m.relative_to_one_step->ci95_half_width_percent) : json(nullptr);
    e["switched_to_greedy_pct"] = fixed_number(m.switched_to_greedy_pct);
    e["found_pct"] = fixed_number(m.found_pct);
    e["mean_robot_path_m"] = fixed_number(m.mean_robot_path_m);
    methods[search::to_string(m.kind)] = e;
  }
  j["methods"] = methods;
  json tests = json::array();
  for (const FindPairTest& p : s.pairs)
    tests.push_back(paired_t_test_json(search::to_string(p.a), search::to_string(p.b), p.test));
  j["paired_t_tests"] = tests;
}

void add_find_decision_times(json& j, const FindBenchmarkSummary& s) {
  for (const FindMethodSummary& m : s.methods) {
    j["methods"][search::to_string(m.kind)]["mean_decision_us"] = fixed_number(m.mean_decision_us, 1);
  }
}

json find_records_json(const FindBenchmarkResult& result, bool time_decisions) {
  json methods = json::array();
  for (const MethodEpisodes& m : result.methods) {
    json found = json::array(), time = json::array(), switched = json::array(), steps = json::array(),
         robot_path = json::array(), decisions = json::array(), decision_s = json::array(), walk = json::array();
    for (const search::EpisodeResult& e : m.episodes) {
      found.push_back(e.found);
      time.push_back(exact_number(e.search_time_s));
      switched.push_back(e.switched_to_greedy);
      steps.push_back(e.steps);
      robot_path.push_back(exact_number(e.robot_path_m));
      decisions.push_back(e.decisions);
      decision_s.push_back(exact_number(e.decision_s));
      walk.push_back(e.replay_start_walk);
    }
    methods.push_back({{"method", search::to_string(m.kind)},
                       {kFound, found},
                       {kSearchTime, time},
                       {kSwitched, switched},
                       {kSteps, steps},
                       {kPath, robot_path},
                       {kDecisions, decisions},
                       {kDecisionTime, decision_s},
                       {kReplayWalk, walk}});
  }
  return {{"time_decisions", time_decisions}, {"methods", methods}};
}

json merge_find_parts(const std::vector<LoadedPart>& parts) {
  FindBenchmarkResult result;
  bool time_decisions = false;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const LoadedPart& p = parts[i];
    const json& records = p.part.at("records");
    const bool td = read_bool(part_field(records, "time_decisions", p.path, "records.time_decisions"), p.path,
                              "records.time_decisions");
    const json& methods = record_methods(p);
    if (i == 0) {
      time_decisions = td;
      for (std::size_t m = 0; m < methods.size(); ++m) {
        MethodEpisodes me;
        try {
          me.kind = search::selector_from_string(record_method_name(p, m));
        } catch (const std::invalid_argument& e) {
          throw InputError(p.path, "records.methods[" + std::to_string(m) + "].method", e.what());
        }
        result.methods.push_back(std::move(me));
      }
    } else if (td != time_decisions) {
      throw InputError(p.path, "records.time_decisions", "differs from " + parts[0].path);
    }
    if (methods.size() != result.methods.size()) {
      throw InputError(p.path, "records.methods", "other methods than " + parts[0].path);
    }
    for (std::size_t m = 0; m < methods.size(); ++m) {
      const std::string field = "records.methods[" + std::to_string(m) + "]";
      record_method_name(p, m, search::to_string(result.methods[m].kind));
      read_method_records(methods[m], static_cast<std::size_t>(p.range.size()), p.path, field,
                          result.methods[m].episodes);
    }
  }
  const FindBenchmarkSummary summary = summarize(result);
  json doc = parts.front().part.at("document");
  add_find_summary_json(doc, summary);
  if (time_decisions) add_find_decision_times(doc, summary);
  return doc;
}

}  // namespace foresight::cli
