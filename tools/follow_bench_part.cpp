#include "follow_bench_part.hpp"

#include <string>

#include "bench_cli.hpp"
#include "foresight/runtime/core/input_error.hpp"

namespace foresight::cli {

using json = nlohmann::ordered_json;

namespace {

// Integer columns of a run, in the order follow_records_json writes them.
struct IntColumn {
  const char* key;
  long long (*get)(const FollowRun&);
  void (*set)(FollowRun&, long long);
};

const IntColumn kIntColumns[] = {
    {"trajectory", [](const FollowRun& r) -> long long { return r.trajectory; },
     [](FollowRun& r, long long v) { r.trajectory = static_cast<std::int32_t>(v); }},
    {"route", [](const FollowRun& r) -> long long { return r.route; },
     [](FollowRun& r, long long v) { r.route = static_cast<std::int32_t>(v); }},
    {"steps", [](const FollowRun& r) -> long long { return r.steps; }, [](FollowRun& r, long long v) { r.steps = v; }},
    {"observations", [](const FollowRun& r) -> long long { return r.observations; },
     [](FollowRun& r, long long v) { r.observations = static_cast<int>(v); }},
    {"sensed_steps", [](const FollowRun& r) -> long long { return r.metrics.sensed_steps; },
     [](FollowRun& r, long long v) { r.metrics.sensed_steps = static_cast<int>(v); }},
    {"visible_steps", [](const FollowRun& r) -> long long { return r.metrics.visible_steps; },
     [](FollowRun& r, long long v) { r.metrics.visible_steps = static_cast<int>(v); }},
    {"longest_unseen_steps", [](const FollowRun& r) -> long long { return r.metrics.longest_unseen_steps; },
     [](FollowRun& r, long long v) { r.metrics.longest_unseen_steps = static_cast<int>(v); }},
    {"reacquisitions", [](const FollowRun& r) -> long long { return r.metrics.reacquisitions; },
     [](FollowRun& r, long long v) { r.metrics.reacquisitions = static_cast<int>(v); }},
    {"reacquire_steps", [](const FollowRun& r) -> long long { return r.metrics.reacquire_steps; },
     [](FollowRun& r, long long v) { r.metrics.reacquire_steps = static_cast<int>(v); }},
    {"longest_still_unseen_steps", [](const FollowRun& r) -> long long { return r.metrics.longest_still_unseen_steps; },
     [](FollowRun& r, long long v) { r.metrics.longest_still_unseen_steps = static_cast<int>(v); }},
    {"decisions", [](const FollowRun& r) -> long long { return r.metrics.decisions; },
     [](FollowRun& r, long long v) { r.metrics.decisions = static_cast<int>(v); }},
    {"overridden_decisions", [](const FollowRun& r) -> long long { return r.metrics.overridden_decisions; },
     [](FollowRun& r, long long v) { r.metrics.overridden_decisions = static_cast<int>(v); }},
};

}  // namespace

void add_follow_summary_json(json& j, const std::vector<FollowMethodSummary>& summary) {
  json methods = json::object();
  for (const FollowMethodSummary& s : summary) {
    json e;
    e["mean_path_m"] = fixed_number(s.mean_path_m);
    e["failed_runs_pct"] = fixed_number(s.failed_runs_pct);
    e["failed_ci95_pct"] = {fixed_number(s.failed_ci95_low_pct, 2), fixed_number(s.failed_ci95_high_pct, 2)};
    e["stuck_runs_pct"] = fixed_number(s.stuck_runs_pct, 2);
    e["overrides_pct"] = fixed_number(s.overrides_pct, 2);
    e["visible_pct"] = fixed_number(s.visible_pct, 2);
    e["longest_unseen_s"] = fixed_number(s.longest_unseen_s, 2);
    e["longest_unseen_max_s"] = fixed_number(s.longest_unseen_max_s, 2);
    e["reacquire_s"] = fixed_number(s.reacquire_s, 2);
    e["mean_distance_m"] = fixed_number(s.mean_distance_m, 2);
    e["path_reduction_vs_direct_pct"] =
        s.path_reduction_vs_direct_pct ? fixed_number(*s.path_reduction_vs_direct_pct) : json(nullptr);
    e["paired_runs"] = s.paired_runs;
    e["z"] = s.z_test ? fixed_number(s.z_test->z) : json(nullptr);
    e["p_z"] = s.z_test ? p_value(s.z_test->p_two_tailed) : json(nullptr);
    e["t"] = s.t_test ? fixed_number(s.t_test->t) : json(nullptr);
    e["p_t"] = s.t_test ? p_value(s.t_test->p_two_tailed) : json(nullptr);
    e["mean_steps"] = fixed_number(s.mean_steps);
    e["mean_observations"] = fixed_number(s.mean_observations);
    json routes = json::array();
    for (const FollowRouteSummary& r : s.routes)
      routes.push_back(
          {{"route", r.route + 1},
           {"runs", r.runs},
           {"failed_runs_pct", fixed_number(r.failed_runs_pct)},
           {"mean_path_m", fixed_number(r.mean_path_m)},
           {"path_reduction_vs_direct_pct",
            r.path_reduction_vs_direct_pct ? fixed_number(*r.path_reduction_vs_direct_pct) : json(nullptr)},
           {"paired_runs", r.paired_runs}});
    e["routes"] = routes;
    e["failed_runs"] = s.failed_runs;  // so that one can be drawn with --episode-run
    methods[to_string(s.method)] = e;
  }
  j["methods"] = methods;
}

json follow_records_json(const FollowBenchmarkResult& result) {
  json methods = json::array();
  for (const FollowMethodRuns& m : result.methods) {
    json e = {{"method", to_string(m.method)}};
    json met = json::array(), path = json::array(), distance = json::array();
    for (const FollowRun& r : m.runs) {
      met.push_back(r.met);
      path.push_back(exact_number(r.robot_path_m));
      distance.push_back(exact_number(r.metrics.distance_sum_m));
    }
    e["met"] = met;
    e["robot_path_m"] = path;
    e["distance_sum_m"] = distance;
    for (const IntColumn& c : kIntColumns) {
      json column = json::array();
      for (const FollowRun& r : m.runs) column.push_back(c.get(r));
      e[c.key] = column;
    }
    methods.push_back(e);
  }
  return {{"step_s", exact_number(result.step_s)}, {"variant", result.variant}, {"methods", methods}};
}

json merge_follow_parts(const std::vector<LoadedPart>& parts) {
  FollowBenchmarkResult result;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const LoadedPart& p = parts[i];
    const json& records = p.part.at("records");
    const double step_s =
        read_exact_number(part_field(records, "step_s", p.path, "records.step_s"), p.path, "records.step_s");
    const json& variant = part_field(records, "variant", p.path, "records.variant");
    if (!variant.is_string()) throw InputError(p.path, "records.variant", "must be a string");
    const json& methods = record_methods(p);
    if (i == 0) {
      result.step_s = step_s;
      result.variant = variant.get<std::string>();
      for (std::size_t m = 0; m < methods.size(); ++m) {
        FollowMethodRuns runs;
        try {
          runs.method = follow::parse_follow_method(record_method_name(p, m));
        } catch (const std::invalid_argument& e) {
          throw InputError(p.path, "records.methods[" + std::to_string(m) + "].method", e.what());
        }
        result.methods.push_back(std::move(runs));
      }
    } else if (step_s != result.step_s || variant != result.variant || methods.size() != result.methods.size()) {
      throw InputError(p.path, "records", "another step, variant or methods than " + parts[0].path);
    }
    const auto runs = static_cast<std::size_t>(p.range.size());
    for (std::size_t m = 0; m < methods.size(); ++m) {
      const std::string field = "records.methods[" + std::to_string(m) + "]";
      const json& e = methods[m];
      record_method_name(p, m, to_string(result.methods[m].method));
      const json& met = part_array(e, "met", runs, p.path, field + ".met");
      const json& path = part_array(e, "robot_path_m", runs, p.path, field + ".robot_path_m");
      const json& distance = part_array(e, "distance_sum_m", runs, p.path, field + ".distance_sum_m");
      std::vector<const json*> ints;
      for (const IntColumn& c : kIntColumns) ints.push_back(&part_array(e, c.key, runs, p.path, field + "." + c.key));
      for (std::size_t k = 0; k < runs; ++k) {
        const std::string at = "[" + std::to_string(k) + "]";
        FollowRun r;
        r.met = read_bool(met[k], p.path, field + ".met" + at);
        r.robot_path_m = read_exact_number(path[k], p.path, field + ".robot_path_m" + at);
        r.metrics.distance_sum_m = read_exact_number(distance[k], p.path, field + ".distance_sum_m" + at);
        for (std::size_t c = 0; c < ints.size(); ++c) {
          kIntColumns[c].set(r, read_integer((*ints[c])[k], p.path, field + "." + kIntColumns[c].key + at));
        }
        result.methods[m].runs.push_back(r);
      }
    }
  }
  json doc = parts.front().part.at("document");
  add_follow_summary_json(doc, summarize_follow_benchmark(result));
  return doc;
}

}  // namespace foresight::cli
