#include "known_bench_part.hpp"

#include <algorithm>
#include <string>

#include "bench_cli.hpp"
#include "foresight/runtime/core/input_error.hpp"

namespace foresight::cli {

using json = nlohmann::ordered_json;

namespace {

json variant_json(const KnownVariantSummary& v) {
  json j;
  j["distance_gain_pct"] = fixed_number(v.distance_gain_pct);
  j["time_gain_pct"] = fixed_number(v.time_gain_pct);
  j["p_distance"] = p_value(v.p_distance);
  j["p_time"] = p_value(v.p_time);
  j["local_minima_pct"] = fixed_number(v.local_minima_pct);
  j["evaluated_runs"] = v.evaluated_runs;
  j["mean_distance_m"] = fixed_number(v.mean_distance_m);
  j["mean_direct_distance_m"] = fixed_number(v.mean_direct_distance_m);
  j["mean_time_steps"] = fixed_number(v.mean_time_steps);
  j["mean_wait_time_steps"] = fixed_number(v.mean_wait_time_steps);
  j["mean_oracle_distance_m"] = fixed_number(v.mean_oracle_distance_m);
  j["oracle_distance_gain_pct"] = fixed_number(v.oracle_distance_gain_pct);
  return j;
}

// The runs of set `first`..`first + runs` that fall in `range` (numbered
// over all sets), in the set's own numbering.
RunRange set_block(const RunRange& range, int first, int runs) {
  return {std::clamp(range.begin - first, 0, runs), std::clamp(range.end - first, 0, runs)};
}

}  // namespace

json known_sets_json(const std::vector<KnownSetResult>& sets) {
  json out = json::array();
  for (const KnownSetResult& s : sets) {
    json e;
    e["set"] = s.name;
    e["trajectories"] = s.trajectories;
    e["runs"] = s.runs;
    e["baseline_aborted_runs"] = s.baseline_aborted_runs;
    const json learned = variant_json(s.learned);
    for (auto it = learned.begin(); it != learned.end(); ++it) e[it.key()] = it.value();
    e["shortest_path_after_arrival"] = variant_json(s.learned_then_shortest);
    out.push_back(e);
  }
  return out;
}

json known_records_json(const KnownBenchReport& report) {
  json sets = json::array();
  int first = 0;
  for (const KnownSetResult& s : report.sets) {
    const RunRange block = set_block(report.run_range, first, s.runs);
    json starts = json::array(), oracle = json::array(), methods = json::array();
    for (int i = block.begin; i < block.end; ++i) {
      starts.push_back(s.robot_starts[static_cast<std::size_t>(i)]);
      oracle.push_back(exact_number(s.oracle_distance_m[static_cast<std::size_t>(i)]));
    }
    for (int m = 0; m < kKnownMethodCount; ++m) {
      json completed = json::array(), steps = json::array(), distance = json::array();
      for (int i = block.begin; i < block.end; ++i) {
        const KnownRunOutcome& o = s.outcomes[static_cast<std::size_t>(i) * kKnownMethodCount + m];
        completed.push_back(o.completed);
        steps.push_back(o.steps);
        distance.push_back(exact_number(o.distance_m));
      }
      methods.push_back({{"method", to_string(static_cast<KnownMethod>(m))},
                         {"completed", completed},
                         {"steps", steps},
                         {"distance_m", distance}});
    }
    sets.push_back({{"set", s.name},
                    {"trajectories", s.trajectories},
                    {"runs", s.runs},
                    {"block", {block.begin, block.end}},
                    {"robot_start", starts},
                    {"oracle_distance_m", oracle},
                    {"methods", methods}});
    first += s.runs;
  }
  return {{"sets", sets}};
}

json merge_known_parts(const std::vector<LoadedPart>& parts) {
  std::vector<KnownSetResult> sets;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const LoadedPart& p = parts[i];
    const json& records = p.part.at("records");
    const json& part_sets = part_field(records, "sets", p.path, "records.sets");
    if (!part_sets.is_array() || part_sets.empty())
      throw InputError(p.path, "records.sets", "must be a non-empty array");
    if (i == 0) {
      for (std::size_t s = 0; s < part_sets.size(); ++s) {
        const std::string field = "records.sets[" + std::to_string(s) + "]";
        KnownSetResult set;
        const json& name = part_field(part_sets[s], "set", p.path, field + ".set");
        if (!name.is_string()) throw InputError(p.path, field + ".set", "must be a string");
        set.name = name.get<std::string>();
        set.trajectories =
            static_cast<int>(read_integer(part_field(part_sets[s], "trajectories", p.path, field + ".trajectories"),
                                          p.path, field + ".trajectories"));
        set.runs = static_cast<int>(
            read_integer(part_field(part_sets[s], "runs", p.path, field + ".runs"), p.path, field + ".runs"));
        if (set.runs < 0 || set.runs > 100000000) throw InputError(p.path, field + ".runs", "out of range");
        sets.push_back(std::move(set));
      }
    } else if (part_sets.size() != sets.size()) {
      throw InputError(p.path, "records.sets", "another number of test sets than " + parts[0].path);
    }
    int first = 0;
    for (std::size_t s = 0; s < sets.size(); ++s) {
      KnownSetResult& set = sets[s];
      const json& e = part_sets[s];
      const std::string field = "records.sets[" + std::to_string(s) + "]";
      if (e.value("set", json()) != set.name || e.value("runs", json()) != set.runs ||
          e.value("trajectories", json()) != set.trajectories) {
        throw InputError(p.path, field, "another test set than " + parts[0].path + "'s");
      }
      // This part's runs of the set follow the earlier parts' runs directly.
      const RunRange block = set_block(p.range, first, set.runs);
      const json& recorded = part_array(e, "block", 2, p.path, field + ".block");
      if (recorded[0] != block.begin || recorded[1] != block.end ||
          static_cast<int>(set.robot_starts.size()) != block.begin) {
        throw InputError(p.path, field + ".block",
                         "not the set's runs of shard " + std::to_string(p.shard.k) + "/" + std::to_string(p.shard.n));
      }
      const auto runs = static_cast<std::size_t>(block.size());
      const json& starts = part_array(e, "robot_start", runs, p.path, field + ".robot_start");
      const json& oracle = part_array(e, "oracle_distance_m", runs, p.path, field + ".oracle_distance_m");
      const json& methods = part_array(e, "methods", kKnownMethodCount, p.path, field + ".methods");
      std::vector<KnownRunOutcome> outcomes(runs * kKnownMethodCount);
      for (int m = 0; m < kKnownMethodCount; ++m) {
        const std::string mf = field + ".methods[" + std::to_string(m) + "]";
        const json& method = part_field(methods[static_cast<std::size_t>(m)], "method", p.path, mf + ".method");
        if (method != to_string(static_cast<KnownMethod>(m))) {
          throw InputError(p.path, mf + ".method",
                           std::string("expected \"") + to_string(static_cast<KnownMethod>(m)) + "\"");
        }
        const json& completed =
            part_array(methods[static_cast<std::size_t>(m)], "completed", runs, p.path, mf + ".completed");
        const json& steps = part_array(methods[static_cast<std::size_t>(m)], "steps", runs, p.path, mf + ".steps");
        const json& distance =
            part_array(methods[static_cast<std::size_t>(m)], "distance_m", runs, p.path, mf + ".distance_m");
        for (std::size_t k = 0; k < runs; ++k) {
          const std::string at = "[" + std::to_string(k) + "]";
          KnownRunOutcome& o = outcomes[k * kKnownMethodCount + static_cast<std::size_t>(m)];
          o.completed = read_bool(completed[k], p.path, mf + ".completed" + at);
          o.steps = static_cast<int>(read_integer(steps[k], p.path, mf + ".steps" + at));
          o.distance_m = read_exact_number(distance[k], p.path, mf + ".distance_m" + at);
        }
      }
      for (std::size_t k = 0; k < runs; ++k) {
        const std::string at = "[" + std::to_string(k) + "]";
        set.robot_starts.push_back(static_cast<int>(read_integer(starts[k], p.path, field + ".robot_start" + at)));
        set.oracle_distance_m.push_back(read_exact_number(oracle[k], p.path, field + ".oracle_distance_m" + at));
      }
      set.outcomes.insert(set.outcomes.end(), outcomes.begin(), outcomes.end());
      first += set.runs;
    }
  }
  for (KnownSetResult& set : sets) {
    try {
      summarize_known_set(set);
    } catch (const std::invalid_argument& e) {
      throw InputError(parts.back().path, "records.sets", e.what());
    }
  }
  json doc = parts.front().part.at("document");
  doc["sets"] = known_sets_json(sets);
  return doc;
}

}  // namespace foresight::cli
