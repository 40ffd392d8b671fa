#include "assist_bench_part.hpp"

#include <string>

#include "bench_cli.hpp"
#include "foresight/runtime/core/input_error.hpp"

namespace foresight::cli {

using json = nlohmann::ordered_json;

namespace {

json summary_json(const SampleSummary& s, int decimals) {
  return {{"mean", fixed_number(s.mean, decimals)},
          {"median", fixed_number(s.median, decimals)},
          {"ci95", fixed_number(s.ci95_half_width, decimals)},
          {"count", s.count}};
}

json t_json(const PairedTTest& t) {
  return {{"pairs", t.count},
          {"mean_difference", fixed_number(t.mean_difference, 3)},
          {"t", fixed_number(t.t, 4)},
          {"p", p_value(t.p_two_tailed)}};
}

}  // namespace

void add_assist_summary_json(json& j, const std::vector<AssistMethodSummary>& methods,
                             const std::vector<AssistPairSummary>& pairs) {
  json m = json::object();
  for (const AssistMethodSummary& s : methods) {
    json e;
    e["found_pct"] = fixed_number(s.found_pct, 2);
    e["with_person_pct"] = summary_json(s.with_person_pct, 2);
    e["first_found_s"] = summary_json(s.first_found_s, 2);
    e["refind_s"] = summary_json(s.refind_s, 2);
    e["censored_refinds"] = s.censored_refinds;
    e["losses"] = s.losses;
    e["losses_per_hour"] = fixed_number(s.losses_per_hour, 2);
    e["arrivals"] = s.arrivals;
    e["met_at_destination_pct"] = fixed_number(s.met_at_destination_pct, 2);
    m[assist::to_string(s.method)] = e;
  }
  j["methods"] = m;
  json p = json::array();
  for (const AssistPairSummary& s : pairs) {
    p.push_back({{"a", assist::to_string(s.a)},
                 {"b", assist::to_string(s.b)},
                 {"refind_ratio", fixed_number(s.refind_ratio, 4)},
                 {"with_person_pct", t_json(s.with_person_pct)},
                 {"first_found_s", t_json(s.first_found_s)},
                 {"refind_s", t_json(s.refind_s)},
                 {"met_at_destination_pct", t_json(s.met_at_destination_pct)}});
  }
  j["pairs"] = p;
}

json assist_records_json(const AssistBenchmarkResult& result) {
  json methods = json::array();
  for (const AssistMethodRuns& m : result.methods) {
    json found = json::array(), first = json::array(), with = json::array(), losses = json::array(),
         refind = json::array(), censored = json::array(), arrivals = json::array(), met = json::array(),
         duration = json::array();
    for (const AssistRun& r : m.runs) {
      found.push_back(r.found);
      first.push_back(exact_number(r.first_found_s));
      with.push_back(exact_number(r.with_person_pct));
      losses.push_back(r.losses);
      json times = json::array();
      for (const double t : r.refind_s) times.push_back(exact_number(t));
      refind.push_back(times);
      censored.push_back(r.censored_refinds);
      arrivals.push_back(r.arrivals);
      met.push_back(r.met_arrivals);
      duration.push_back(exact_number(r.duration_s));
    }
    methods.push_back({{"method", assist::to_string(m.method)},
                       {"found", found},
                       {"first_found_s", first},
                       {"with_person_pct", with},
                       {"losses", losses},
                       {"refind_s", refind},
                       {"censored_refinds", censored},
                       {"arrivals", arrivals},
                       {"met_arrivals", met},
                       {"duration_s", duration}});
  }
  return {{"step_s", exact_number(result.step_s)}, {"methods", methods}};
}

json merge_assist_parts(const std::vector<LoadedPart>& parts) {
  AssistBenchmarkResult result;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const LoadedPart& p = parts[i];
    const json& records = p.part.at("records");
    const double step_s =
        read_exact_number(part_field(records, "step_s", p.path, "records.step_s"), p.path, "records.step_s");
    const json& methods = record_methods(p);
    if (i == 0) {
      result.step_s = step_s;
      for (std::size_t m = 0; m < methods.size(); ++m) {
        AssistMethodRuns runs;
        if (!assist::parse_assist_method(record_method_name(p, m), runs.method)) {
          throw InputError(p.path, "records.methods[" + std::to_string(m) + "].method", "unknown method");
        }
        result.methods.push_back(std::move(runs));
      }
    } else if (step_s != result.step_s || methods.size() != result.methods.size()) {
      throw InputError(p.path, "records", "another step or methods than " + parts[0].path);
    }
    const auto runs = static_cast<std::size_t>(p.range.size());
    for (std::size_t m = 0; m < methods.size(); ++m) {
      const std::string field = "records.methods[" + std::to_string(m) + "]";
      const json& e = methods[m];
      record_method_name(p, m, assist::to_string(result.methods[m].method));
      const auto column = [&](const char* key) -> const json& {
        return part_array(e, key, runs, p.path, field + "." + key);
      };
      const json &found = column("found"), &first = column("first_found_s"), &with = column("with_person_pct"),
                 &losses = column("losses"), &refind = column("refind_s"), &censored = column("censored_refinds"),
                 &arrivals = column("arrivals"), &met = column("met_arrivals"), &duration = column("duration_s");
      for (std::size_t k = 0; k < runs; ++k) {
        const std::string at = "[" + std::to_string(k) + "]";
        AssistRun r;
        r.found = read_bool(found[k], p.path, field + ".found" + at);
        r.first_found_s = read_exact_number(first[k], p.path, field + ".first_found_s" + at);
        r.with_person_pct = read_exact_number(with[k], p.path, field + ".with_person_pct" + at);
        r.losses = static_cast<int>(read_integer(losses[k], p.path, field + ".losses" + at));
        if (!refind[k].is_array()) throw InputError(p.path, field + ".refind_s" + at, "must be an array");
        for (const json& t : refind[k]) r.refind_s.push_back(read_exact_number(t, p.path, field + ".refind_s" + at));
        r.censored_refinds = static_cast<int>(read_integer(censored[k], p.path, field + ".censored_refinds" + at));
        r.arrivals = static_cast<int>(read_integer(arrivals[k], p.path, field + ".arrivals" + at));
        r.met_arrivals = static_cast<int>(read_integer(met[k], p.path, field + ".met_arrivals" + at));
        r.duration_s = read_exact_number(duration[k], p.path, field + ".duration_s" + at);
        result.methods[m].runs.push_back(std::move(r));
      }
    }
  }
  json doc = parts.front().part.at("document");
  add_assist_summary_json(doc, summarize_assist_methods(result), summarize_assist_pairs(result));
  return doc;
}

}  // namespace foresight::cli
