#include "foresight/planning/evaluation/assist_benchmark.hpp"

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include "foresight/runtime/core/parallel_for_indexed.hpp"
#include "foresight/runtime/search/person_hmm.hpp"
#include "foresight/runtime/sim/rng.hpp"

namespace foresight {

std::vector<assist::AssistMethod> all_assist_methods() {
  return {assist::AssistMethod::kHandoff, assist::AssistMethod::kRestart, assist::AssistMethod::kRotate};
}
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double run_mean(const std::vector<double>& v) { return v.empty() ? kNaN : mean(v); }

double met_pct(const AssistRun& r) {
  return r.arrivals > 0 ? 100.0 * static_cast<double>(r.met_arrivals) / static_cast<double>(r.arrivals) : kNaN;
}

// Per-run values of two methods where both are defined (not NaN).
template <typename Value>
void paired_values(const AssistMethodRuns& a, const AssistMethodRuns& b, Value value, std::vector<double>& x,
                   std::vector<double>& y) {
  for (std::size_t k = 0; k < a.runs.size(); ++k) {
    const double u = value(a.runs[k]), v = value(b.runs[k]);
    if (std::isnan(u) || std::isnan(v)) continue;
    x.push_back(u);
    y.push_back(v);
  }
}

template <typename Value>
PairedTTest paired_on(const AssistMethodRuns& a, const AssistMethodRuns& b, Value value) {
  std::vector<double> x, y;
  paired_values(a, b, value, x, y);
  return paired_t_test(x, y);
}

}  // namespace

AssistBenchmarkResult run_assist_benchmark(const CompiledMap& robot_map, const QTableFile& tables,
                                           const AssistBenchmarkOptions& options, ProgressSink& progress) {
  if (options.runs < 1) throw std::invalid_argument("assist benchmark: runs must be at least 1");
  if (options.threads < 1) throw std::invalid_argument("assist benchmark: threads must be at least 1");
  if (options.methods.empty()) throw std::invalid_argument("assist benchmark: no method");
  for (std::size_t i = 0; i < options.methods.size(); ++i)
    for (std::size_t j = i + 1; j < options.methods.size(); ++j)
      if (options.methods[i] == options.methods[j])
        throw std::invalid_argument(std::string("assist benchmark: method '") + assist::to_string(options.methods[i]) +
                                    "' given twice");
  const CompiledMap map = assist::keep_visiting(robot_map);
  const search::PersonHmm hmm = search::PersonHmm::build(map, map.person, options.session.handoff.speed_classes);
  const auto shared_tables = std::make_shared<const QTableFile>(tables);
  // Fails here, once, for tables of another map or bad options.
  (void)assist::AssistSession::create(map, shared_tables, hmm, options.session);
  AssistBenchmarkResult result;
  result.options = options;
  result.step_s = step_seconds(map.parameters);
  const RunRange range = checked_run_range(options.run_range, options.runs);
  for (assist::AssistMethod m : options.methods)
    result.methods.push_back({m, std::vector<AssistRun>(static_cast<std::size_t>(range.size()))});
  const std::size_t method_count = options.methods.size();
  const std::size_t total = static_cast<std::size_t>(range.size()) * method_count;
  SharedProgress shared(progress, "runs", total);
  shared.start();
  parallel_for_indexed(
      options.threads, total,
      [&](std::size_t item) {
        const std::size_t k = static_cast<std::size_t>(range.begin) + item / method_count;  // the run's index
        const std::size_t m = item % method_count;
        assist::AssistSessionOptions session = options.session;
        session.method = options.methods[m];
        const assist::AssistEpisodeResult e = assist::run_assist_episode(
            map, hmm, shared_tables, session, sim::episode_seed(options.seed, k), options.episode);
        AssistRun& run = result.methods[m].runs[item / method_count];
        run.found = e.found;
        run.first_found_s = e.first_found_s;
        run.with_person_pct =
            e.steps > 0 ? 100.0 * static_cast<double>(e.visible_steps) / static_cast<double>(e.steps) : 0.0;
        run.losses = e.losses;
        run.refind_s = e.refind_s;
        run.censored_refinds = e.censored_refinds;
        run.arrivals = e.arrivals;
        run.met_arrivals = e.met_arrivals;
        run.duration_s = static_cast<double>(e.steps) * result.step_s;
      },
      &shared);
  return result;
}

assist::AssistEpisodeResult record_assist_run(const CompiledMap& robot_map, const QTableFile& tables,
                                              const AssistBenchmarkOptions& options, assist::AssistMethod method,
                                              std::size_t run) {
  const CompiledMap map = assist::keep_visiting(robot_map);
  const search::PersonHmm hmm = search::PersonHmm::build(map, map.person, options.session.handoff.speed_classes);
  assist::AssistSessionOptions session = options.session;
  session.method = method;
  assist::AssistEpisodeOptions episode = options.episode;
  episode.record = true;
  return assist::run_assist_episode(map, hmm, std::make_shared<const QTableFile>(tables), session,
                                    sim::episode_seed(options.seed, run), episode);
}

std::vector<AssistMethodSummary> summarize_assist_methods(const AssistBenchmarkResult& result) {
  std::vector<AssistMethodSummary> out;
  for (const AssistMethodRuns& m : result.methods) {
    AssistMethodSummary s;
    s.method = m.method;
    s.runs = static_cast<int>(m.runs.size());
    std::vector<double> with, first, refind;
    double hours = 0.0;
    std::size_t found = 0, met = 0;
    for (const AssistRun& r : m.runs) {
      with.push_back(r.with_person_pct);
      first.push_back(r.first_found_s);
      refind.insert(refind.end(), r.refind_s.begin(), r.refind_s.end());
      found += r.found ? 1 : 0;
      s.losses += static_cast<std::size_t>(r.losses);
      s.censored_refinds += static_cast<std::size_t>(r.censored_refinds);
      s.arrivals += static_cast<std::size_t>(r.arrivals);
      met += static_cast<std::size_t>(r.met_arrivals);
      hours += r.duration_s / 3600.0;
    }
    s.found_pct = s.runs > 0 ? 100.0 * static_cast<double>(found) / s.runs : kNaN;
    s.with_person_pct = summarize(with);
    s.first_found_s = summarize(first);
    s.refind_s = summarize(refind);
    s.losses_per_hour = hours > 0.0 ? static_cast<double>(s.losses) / hours : kNaN;
    s.met_at_destination_pct =
        s.arrivals > 0 ? 100.0 * static_cast<double>(met) / static_cast<double>(s.arrivals) : kNaN;
    out.push_back(s);
  }
  return out;
}

std::vector<AssistPairSummary> summarize_assist_pairs(const AssistBenchmarkResult& result) {
  std::vector<AssistPairSummary> out;
  for (std::size_t i = 0; i < result.methods.size(); ++i) {
    for (std::size_t j = i + 1; j < result.methods.size(); ++j) {
      const AssistMethodRuns& a = result.methods[i];
      const AssistMethodRuns& b = result.methods[j];
      AssistPairSummary p;
      p.a = a.method;
      p.b = b.method;
      p.with_person_pct = paired_on(a, b, [](const AssistRun& r) { return r.with_person_pct; });
      p.first_found_s = paired_on(a, b, [](const AssistRun& r) { return r.first_found_s; });
      const auto refind = [](const AssistRun& r) { return run_mean(r.refind_s); };
      p.refind_s = paired_on(a, b, refind);
      p.met_at_destination_pct = paired_on(a, b, met_pct);
      std::vector<double> x, y;
      paired_values(a, b, refind, x, y);
      p.refind_ratio = x.empty() ? kNaN : mean(x) / mean(y);
      out.push_back(p);
    }
  }
  return out;
}

}  // namespace foresight
