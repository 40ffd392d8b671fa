#include "foresight/planning/evaluation/find_benchmark.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include "foresight/runtime/core/parallel_for_indexed.hpp"
#include "foresight/runtime/sim/rng.hpp"

namespace foresight {

using search::SelectorKind;

namespace {

void check_methods(const std::vector<SelectorKind>& methods) {
  if (methods.empty()) throw std::invalid_argument("no methods to run");
  for (std::size_t i = 0; i < methods.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (methods[i] == methods[j]) {
        throw std::invalid_argument(std::string("method '") + search::to_string(methods[i]) + "' given twice");
      }
    }
  }
}

// Runs the episodes of `range` of every method into `out` (pre-sized), work
// items handed out in (episode, method) order.
void run_episodes(const CompiledMap& map, const search::PersonHmm& hmm, const std::vector<SelectorKind>& methods,
                  RunRange range, std::uint64_t seed, int threads, const search::EpisodeOptions& episode,
                  std::vector<MethodEpisodes>& out, SharedProgress& progress) {
  const std::size_t m = methods.size();
  // The selectors' tables once for all episodes, not once per episode (selector_tables.hpp).
  search::EpisodeOptions shared = episode;
  const bool scores = std::any_of(methods.begin(), methods.end(), [](SelectorKind k) {
    return k == SelectorKind::kLimited || k == SelectorKind::kFull;
  });
  if (scores && !shared.selector.tables) {
    try {
      shared.selector.tables = std::make_shared<const search::SelectorTables>(map, hmm);
    } catch (const std::invalid_argument&) {  // a map the selectors cannot run on: they say so themselves
    }
  }
  parallel_for_indexed(
      threads, static_cast<std::size_t>(range.size()) * m,
      [&](std::size_t item) {
        const std::size_t k = item / m;
        const std::size_t method = item % m;
        out[method].episodes[k] = search::run_search_episode(
            map, hmm, methods[method], sim::episode_seed(seed, static_cast<std::size_t>(range.begin) + k), shared);
      },
      &progress);
}

const MethodEpisodes* find_method(const FindBenchmarkResult& r, SelectorKind kind) {
  for (const MethodEpisodes& m : r.methods) {
    if (m.kind == kind) return &m;
  }
  return nullptr;
}

double percent_of(std::size_t count, std::size_t total) {
  return total == 0 ? 0.0 : 100.0 * static_cast<double>(count) / static_cast<double>(total);
}

}  // namespace

std::vector<SelectorKind> all_find_methods() {
  return {SelectorKind::kGreedy, SelectorKind::kOneStep, SelectorKind::kLimited, SelectorKind::kFull};
}

std::vector<SelectorKind> parse_find_methods(const std::string& comma_separated) {
  std::vector<SelectorKind> kinds;
  std::size_t start = 0;
  while (start <= comma_separated.size()) {
    const std::size_t end = std::min(comma_separated.find(',', start), comma_separated.size());
    std::string name = comma_separated.substr(start, end - start);
    // Trim spaces so "greedy, full" works.
    while (!name.empty() && name.front() == ' ') name.erase(name.begin());
    while (!name.empty() && name.back() == ' ') name.pop_back();
    if (name.empty()) {
      throw std::invalid_argument("empty method name in '" + comma_separated +
                                  "' (expected greedy, one-step, limited, full)");
    }
    SelectorKind kind = SelectorKind::kGreedy;
    try {
      kind = search::selector_from_string(name);
    } catch (const std::invalid_argument&) {
      throw std::invalid_argument("unknown method '" + name + "' (expected greedy, one-step, limited, full)");
    }
    if (std::find(kinds.begin(), kinds.end(), kind) != kinds.end()) {
      throw std::invalid_argument("method '" + name + "' given twice");
    }
    kinds.push_back(kind);
    start = end + 1;
  }
  return kinds;
}

FindBenchmarkResult run_find_benchmark(const CompiledMap& map, const search::PersonHmm& hmm,
                                       const FindBenchmarkOptions& options, ProgressSink& progress) {
  if (options.runs < 1) throw std::invalid_argument("runs must be at least 1");
  if (options.threads < 1) throw std::invalid_argument("threads must be at least 1");
  check_methods(options.methods);
  const RunRange range = checked_run_range(options.run_range, options.runs);
  FindBenchmarkResult result;
  result.options = options;
  for (const SelectorKind kind : options.methods) {
    MethodEpisodes m;
    m.kind = kind;
    m.episodes.resize(static_cast<std::size_t>(range.size()));
    result.methods.push_back(std::move(m));
  }
  SharedProgress shared(progress, "episodes", static_cast<std::size_t>(range.size()) * options.methods.size());
  shared.start();
  run_episodes(map, hmm, options.methods, range, options.seed, options.threads, options.episode, result.methods,
               shared);
  return result;
}

std::vector<double> search_times(const MethodEpisodes& method) {
  std::vector<double> t;
  t.reserve(method.episodes.size());
  for (const search::EpisodeResult& e : method.episodes) t.push_back(e.search_time_s);
  return t;
}

FindBenchmarkSummary summarize(const FindBenchmarkResult& result) {
  FindBenchmarkSummary s;
  const MethodEpisodes* greedy = find_method(result, SelectorKind::kGreedy);
  const MethodEpisodes* one_step = find_method(result, SelectorKind::kOneStep);
  const std::vector<double> greedy_t = greedy ? search_times(*greedy) : std::vector<double>{};
  const std::vector<double> one_step_t = one_step ? search_times(*one_step) : std::vector<double>{};
  for (const MethodEpisodes& m : result.methods) {
    FindMethodSummary ms;
    ms.kind = m.kind;
    const std::vector<double> t = search_times(m);
    ms.search_s = foresight::summarize(t);
    std::size_t found = 0, switched = 0;
    std::vector<double> path_m;
    path_m.reserve(m.episodes.size());
    double decision_s = 0.0;
    std::int64_t decisions = 0;
    for (const search::EpisodeResult& e : m.episodes) {
      decision_s += e.decision_s;
      decisions += e.decisions;
      found += e.found ? 1 : 0;
      switched += e.switched_to_greedy ? 1 : 0;
      path_m.push_back(e.robot_path_m);
    }
    ms.mean_robot_path_m = mean(path_m);
    ms.mean_decision_us = decisions > 0 ? 1e6 * decision_s / static_cast<double>(decisions) : 0.0;
    ms.found_pct = percent_of(found, m.episodes.size());
    ms.switched_to_greedy_pct = percent_of(switched, m.episodes.size());
    if (greedy) ms.relative_to_greedy = relative_mean(t, greedy_t);
    if (one_step) ms.relative_to_one_step = relative_mean(t, one_step_t);
    s.methods.push_back(ms);
  }
  for (std::size_t i = 0; i < result.methods.size(); ++i) {
    for (std::size_t j = i + 1; j < result.methods.size(); ++j) {
      FindPairTest p;
      p.a = result.methods[i].kind;
      p.b = result.methods[j].kind;
      p.test = paired_t_test(search_times(result.methods[i]), search_times(result.methods[j]));
      s.pairs.push_back(p);
    }
  }
  return s;
}

FindComparison compare_find_benchmarks(const FindBenchmarkResult& mine, const FindBenchmarkResult& theirs) {
  if (mine.methods.size() != theirs.methods.size()) {
    throw std::invalid_argument("compare_find_benchmarks: " + std::to_string(mine.methods.size()) + " methods vs " +
                                std::to_string(theirs.methods.size()));
  }
  FindComparison c;
  for (std::size_t m = 0; m < mine.methods.size(); ++m) {
    const MethodEpisodes& a_episodes = mine.methods[m];
    const MethodEpisodes& b_episodes = theirs.methods[m];
    if (a_episodes.kind != b_episodes.kind || a_episodes.episodes.size() != b_episodes.episodes.size()) {
      throw std::invalid_argument(std::string("compare_find_benchmarks: method ") + search::to_string(a_episodes.kind) +
                                  " does not pair with " + search::to_string(b_episodes.kind) + " (" +
                                  std::to_string(a_episodes.episodes.size()) + " vs " +
                                  std::to_string(b_episodes.episodes.size()) + " episodes)");
    }
    const std::vector<double> a = search_times(a_episodes);
    const std::vector<double> b = search_times(b_episodes);
    std::vector<long long> walks;
    walks.reserve(a_episodes.episodes.size());
    FindAgainstMethod r;
    r.kind = a_episodes.kind;
    for (std::size_t k = 0; k < a_episodes.episodes.size(); ++k) {
      walks.push_back(a_episodes.episodes[k].replay_start_walk);
      if (b_episodes.episodes[k].replay_start_walk != a_episodes.episodes[k].replay_start_walk) {
        ++r.episodes_other_start_walk;
      }
    }
    r.other_mean_search_s = mean(b);
    r.test = paired_t_test(a, b);
    r.by_start_walk = clustered_paired_t_test(a, b, walks);
    c.methods.push_back(r);
  }
  return c;
}

CalibrationResult calibrate_time_limit(const CompiledMap& map, const search::PersonHmm& hmm,
                                       const CalibrationOptions& options, ProgressSink& progress) {
  if (options.candidates_s.empty()) throw std::invalid_argument("no candidate time limits");
  for (const double c : options.candidates_s) {
    if (!(c > 0.0) || !std::isfinite(c)) {
      std::ostringstream msg;
      msg << "candidate time limit " << c << " s must be a positive number of seconds";
      throw std::invalid_argument(msg.str());
    }
  }
  if (options.runs < 1) throw std::invalid_argument("runs must be at least 1");
  if (options.threads < 1) throw std::invalid_argument("threads must be at least 1");
  check_methods(options.methods);

  CalibrationResult result;
  for (const SelectorKind k : options.methods) {
    if (k == SelectorKind::kLimited || k == SelectorKind::kFull) result.objective_methods.push_back(k);
  }
  if (result.objective_methods.empty()) result.objective_methods = options.methods;

  SharedProgress shared(progress, "calibration",
                        static_cast<std::size_t>(options.runs) * options.methods.size() * options.candidates_s.size());
  shared.start();
  for (const double limit : options.candidates_s) {
    search::EpisodeOptions episode = options.episode;
    episode.switch_to_greedy_after_s = limit;
    std::vector<MethodEpisodes> runs;
    for (const SelectorKind kind : options.methods) {
      MethodEpisodes m;
      m.kind = kind;
      m.episodes.resize(static_cast<std::size_t>(options.runs));
      runs.push_back(std::move(m));
    }
    run_episodes(map, hmm, options.methods, RunRange{0, options.runs}, options.seed, options.threads, episode, runs,
                 shared);
    CalibrationRow row;
    row.limit_s = limit;
    double objective_sum = 0.0;
    for (const MethodEpisodes& m : runs) {
      CalibrationMethodRow mr;
      mr.kind = m.kind;
      mr.mean_search_s = mean(search_times(m));
      std::size_t switched = 0;
      for (const search::EpisodeResult& e : m.episodes) switched += e.switched_to_greedy ? 1 : 0;
      mr.switched_to_greedy_pct = percent_of(switched, m.episodes.size());
      if (std::find(result.objective_methods.begin(), result.objective_methods.end(), m.kind) !=
          result.objective_methods.end()) {
        objective_sum += mr.mean_search_s;
      }
      row.methods.push_back(mr);
    }
    row.objective_s = objective_sum / static_cast<double>(result.objective_methods.size());
    result.rows.push_back(row);
  }
  // Smallest objective; ties to the smaller limit (independent of candidate order).
  const CalibrationRow* best = nullptr;
  for (const CalibrationRow& row : result.rows) {
    if (!best || row.objective_s < best->objective_s ||
        (row.objective_s == best->objective_s && row.limit_s < best->limit_s)) {
      best = &row;
    }
  }
  result.chosen_limit_s = best->limit_s;
  return result;
}

}  // namespace foresight
