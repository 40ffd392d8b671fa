// The paired finding benchmark on a hand-made T-shaped floor: episode k is
// the same for every method and every thread count, results are stored by
// episode index, the summary is the statistics of those episodes, and the
// time-limit calibration picks the documented argmin.
#include "foresight/planning/evaluation/find_benchmark.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "foresight/planning/routes/distance_tables.hpp"
#include "foresight/planning/routes/person_model_builder.hpp"
#include "foresight/runtime/sim/rng.hpp"
#include "recording_progress.hpp"
#include "runtime/search/search_test_map.hpp"

namespace foresight {
namespace {

using search::SelectorKind;

// A T of corridors, 2 m wide, at 0.25 m: west-east along y = 1.5 m from
// x = 0.5 to 19.5 m (nodes 0..11 every 1.5 m from x = 1.5), and a branch
// north from the junction node 6 at x = 10.5 m (nodes 12..16 at y = 3..9 m).
// Destinations: west = node 0, east = node 11, north = node 16. Cell ->
// node, O_k and FOV sets come from test::derive_tables (the way the
// compiler defines them: line of sight on the grid, range, fov cone), the
// distance tables from the planning library's all_pairs_distances.
CompiledMap t_floor() {
  CompiledMap m;
  OccupancyGrid& g = m.grid;
  g.width_cells = 80;
  g.height_cells = 42;
  g.resolution_m = 0.25;
  g.cells.assign(static_cast<std::size_t>(g.width_cells * g.height_cells), CellState::kOccupied);
  for (int y = 0; y < g.height_cells; ++y) {
    for (int x = 0; x < g.width_cells; ++x) {
      const bool corridor = y >= 2 && y <= 9 && x >= 2 && x <= 77;
      const bool branch = x >= 38 && x <= 45 && y >= 2 && y <= 39;
      if (corridor || branch) g.cells[g.index(x, y)] = CellState::kFree;
    }
  }
  for (int i = 0; i < 12; ++i) {
    GraphNode n;
    n.position = {1.5 + 1.5 * i, 1.5};
    n.kind = i == 6 ? NodeKind::kJunction : NodeKind::kCorridor;
    n.clearance_m = 1.0;
    m.nodes.push_back(n);
  }
  for (int j = 0; j < 5; ++j) m.nodes.push_back(GraphNode{{10.5, 3.0 + 1.5 * j}, NodeKind::kCorridor, 1.0, ""});
  auto edge = [&](int u, int v) {
    const Point2 a = m.nodes[u].position, b = m.nodes[v].position;
    m.edges.push_back({NodeId(u), NodeId(v), std::hypot(a.x_m - b.x_m, a.y_m - b.y_m), 1.0, true, true, {}});
  };
  for (int i = 0; i < 11; ++i) edge(i, i + 1);
  edge(6, 12);
  for (int j = 12; j < 16; ++j) edge(j, j + 1);
  const std::pair<const char*, int> dests[] = {{"west", 0}, {"east", 11}, {"north", 16}};
  for (const auto& [name, node] : dests) {
    m.nodes[node].kind = NodeKind::kDestination;
    m.nodes[node].name = name;
    m.destinations.push_back({name, NodeId(node)});
  }
  test::derive_tables(m);  // cell -> node, O_k, FOV sets (its distance tables are replaced below)
  m.visibility_polygons.assign(m.nodes.size(), {});
  m.robot_distance_m = all_pairs_distances(m.nodes, m.edges, Traveller::kRobot);
  m.human_distance_m = all_pairs_distances(m.nodes, m.edges, Traveller::kHuman);
  m.rebuild_adjacency();
  PersonModelInput input;
  input.human = m.parameters.human;
  m.person = build_person_model(m, input);
  return m;
}

struct Fixture {
  CompiledMap map = t_floor();
  search::PersonHmm hmm = search::PersonHmm::build(map, map.person);
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

bool same(const search::EpisodeResult& a, const search::EpisodeResult& b) {
  return a.found == b.found && a.switched_to_greedy == b.switched_to_greedy && a.steps == b.steps &&
         std::memcmp(&a.search_time_s, &b.search_time_s, sizeof(double)) == 0 &&
         std::memcmp(&a.robot_path_m, &b.robot_path_m, sizeof(double)) == 0;
}

using test::RecordingProgress;

FindBenchmarkOptions small_options(int threads) {
  FindBenchmarkOptions o;
  o.runs = 10;
  o.seed = 42;
  o.threads = threads;
  o.episode.switch_to_greedy_after_s = 120.0;
  o.episode.max_time_s = 900.0;
  return o;
}

TEST(FindBenchmark, ParsesMethodLists) {
  EXPECT_EQ(parse_find_methods("greedy,one-step,limited,full"), all_find_methods());
  EXPECT_EQ(parse_find_methods("full, greedy"),
            (std::vector<SelectorKind>{SelectorKind::kFull, SelectorKind::kGreedy}));
  EXPECT_THROW(parse_find_methods(""), std::invalid_argument);
  EXPECT_THROW(parse_find_methods("greedy,,full"), std::invalid_argument);
  EXPECT_THROW(parse_find_methods("greedy,astar"), std::invalid_argument);
  EXPECT_THROW(parse_find_methods("full,full"), std::invalid_argument);
}

TEST(FindBenchmark, RejectsBadOptions) {
  const Fixture& f = fixture();
  NullProgress quiet;
  FindBenchmarkOptions o = small_options(1);
  o.runs = 0;
  EXPECT_THROW(run_find_benchmark(f.map, f.hmm, o, quiet), std::invalid_argument);
  o = small_options(0);
  EXPECT_THROW(run_find_benchmark(f.map, f.hmm, o, quiet), std::invalid_argument);
  o = small_options(1);
  o.methods = {};
  EXPECT_THROW(run_find_benchmark(f.map, f.hmm, o, quiet), std::invalid_argument);
  o.methods = {SelectorKind::kFull, SelectorKind::kFull};
  EXPECT_THROW(run_find_benchmark(f.map, f.hmm, o, quiet), std::invalid_argument);
  CalibrationOptions c;
  c.runs = 2;
  c.candidates_s = {};
  EXPECT_THROW(calibrate_time_limit(f.map, f.hmm, c, quiet), std::invalid_argument);
  c.candidates_s = {60.0, -1.0};
  EXPECT_THROW(calibrate_time_limit(f.map, f.hmm, c, quiet), std::invalid_argument);
}

TEST(FindBenchmark, EpisodeKIsTheSameEpisodeForEveryMethodAndStoredByIndex) {
  const Fixture& f = fixture();
  NullProgress quiet;
  const FindBenchmarkOptions o = small_options(2);
  const FindBenchmarkResult r = run_find_benchmark(f.map, f.hmm, o, quiet);
  ASSERT_EQ(r.methods.size(), 4u);
  for (std::size_t m = 0; m < r.methods.size(); ++m) {
    EXPECT_EQ(r.methods[m].kind, o.methods[m]);
    ASSERT_EQ(r.methods[m].episodes.size(), 10u);
    for (int k = 0; k < o.runs; k += 3) {
      const search::EpisodeResult direct =
          search::run_search_episode(f.map, f.hmm, o.methods[m], sim::episode_seed(o.seed, k), o.episode);
      EXPECT_TRUE(same(direct, r.methods[m].episodes[k])) << search::to_string(o.methods[m]) << " episode " << k;
    }
  }
}

TEST(FindBenchmark, ResultsDoNotDependOnTheThreadCount) {
  const Fixture& f = fixture();
  NullProgress quiet;
  const FindBenchmarkResult one = run_find_benchmark(f.map, f.hmm, small_options(1), quiet);
  const FindBenchmarkResult two = run_find_benchmark(f.map, f.hmm, small_options(2), quiet);
  const FindBenchmarkResult many = run_find_benchmark(f.map, f.hmm, small_options(7), quiet);
  ASSERT_EQ(one.methods.size(), two.methods.size());
  for (std::size_t m = 0; m < one.methods.size(); ++m) {
    for (std::size_t k = 0; k < one.methods[m].episodes.size(); ++k) {
      EXPECT_TRUE(same(one.methods[m].episodes[k], two.methods[m].episodes[k])) << m << "/" << k;
      EXPECT_TRUE(same(one.methods[m].episodes[k], many.methods[m].episodes[k])) << m << "/" << k;
    }
  }
  const FindBenchmarkSummary a = summarize(one), b = summarize(two);
  for (std::size_t m = 0; m < a.methods.size(); ++m) {
    EXPECT_EQ(std::memcmp(&a.methods[m].search_s.mean, &b.methods[m].search_s.mean, sizeof(double)), 0);
    EXPECT_EQ(
        std::memcmp(&a.methods[m].search_s.ci95_half_width, &b.methods[m].search_s.ci95_half_width, sizeof(double)), 0);
  }
  // A different seed gives different episodes.
  FindBenchmarkOptions other = small_options(2);
  other.seed = 43;
  const FindBenchmarkResult r43 = run_find_benchmark(f.map, f.hmm, other, quiet);
  bool any_difference = false;
  for (std::size_t k = 0; k < r43.methods[0].episodes.size(); ++k) {
    any_difference = any_difference || !same(r43.methods[0].episodes[k], one.methods[0].episodes[k]);
  }
  EXPECT_TRUE(any_difference);
}

TEST(FindBenchmark, RunRangeRunsThoseEpisodesWithTheirUnshardedSeeds) {
  const Fixture& f = fixture();
  NullProgress quiet;
  const FindBenchmarkResult whole = run_find_benchmark(f.map, f.hmm, small_options(2), quiet);
  FindBenchmarkOptions o = small_options(2);
  o.run_range = RunRange{3, 7};
  const FindBenchmarkResult part = run_find_benchmark(f.map, f.hmm, o, quiet);
  for (std::size_t m = 0; m < part.methods.size(); ++m) {
    ASSERT_EQ(part.methods[m].episodes.size(), 4u);
    for (std::size_t k = 0; k < 4; ++k) {
      EXPECT_TRUE(same(part.methods[m].episodes[k], whole.methods[m].episodes[3 + k])) << m << "/" << k;
    }
  }
  o.run_range = RunRange{5, 5};
  EXPECT_TRUE(run_find_benchmark(f.map, f.hmm, o, quiet).methods[0].episodes.empty());
  o.run_range = RunRange{8, 11};
  EXPECT_THROW(run_find_benchmark(f.map, f.hmm, o, quiet), std::invalid_argument);
}

TEST(FindBenchmark, SummaryIsTheStatisticsOfTheEpisodes) {
  const Fixture& f = fixture();
  NullProgress quiet;
  const FindBenchmarkResult r = run_find_benchmark(f.map, f.hmm, small_options(2), quiet);
  const FindBenchmarkSummary s = summarize(r);
  ASSERT_EQ(s.methods.size(), 4u);
  ASSERT_EQ(s.pairs.size(), 6u);  // 4 choose 2
  const std::vector<double> greedy = search_times(r.methods[0]);
  const std::vector<double> one_step = search_times(r.methods[1]);
  for (std::size_t m = 0; m < 4; ++m) {
    const std::vector<double> t = search_times(r.methods[m]);
    EXPECT_DOUBLE_EQ(s.methods[m].search_s.mean, mean(t));
    EXPECT_DOUBLE_EQ(s.methods[m].search_s.median, median(t));
    EXPECT_DOUBLE_EQ(s.methods[m].search_s.ci95_half_width, ci95_half_width(t));
    for (const double x : t) EXPECT_GT(x, 0.0);
    ASSERT_TRUE(s.methods[m].relative_to_greedy.has_value());
    ASSERT_TRUE(s.methods[m].relative_to_one_step.has_value());
    EXPECT_DOUBLE_EQ(s.methods[m].relative_to_greedy->percent, 100.0 * mean(t) / mean(greedy));
    EXPECT_DOUBLE_EQ(s.methods[m].relative_to_one_step->percent, 100.0 * mean(t) / mean(one_step));
    EXPECT_GE(s.methods[m].found_pct, 0.0);
    EXPECT_LE(s.methods[m].found_pct, 100.0);
  }
  EXPECT_DOUBLE_EQ(s.methods[0].relative_to_greedy->percent, 100.0);
  EXPECT_DOUBLE_EQ(s.methods[0].relative_to_greedy->ci95_half_width_percent, 0.0);
  // Greedy never switches to itself.
  EXPECT_DOUBLE_EQ(s.methods[0].switched_to_greedy_pct, 0.0);
  // Pairs in method order; the test is on the episode-by-episode differences.
  EXPECT_EQ(s.pairs[0].a, SelectorKind::kGreedy);
  EXPECT_EQ(s.pairs[0].b, SelectorKind::kOneStep);
  EXPECT_EQ(s.pairs[5].a, SelectorKind::kLimited);
  EXPECT_EQ(s.pairs[5].b, SelectorKind::kFull);
  const PairedTTest direct = paired_t_test(greedy, one_step);
  EXPECT_DOUBLE_EQ(s.pairs[0].test.mean_difference, direct.mean_difference);
  EXPECT_TRUE(std::isnan(direct.p_two_tailed) ? std::isnan(s.pairs[0].test.p_two_tailed)
                                              : s.pairs[0].test.p_two_tailed == direct.p_two_tailed);

  // Without greedy or one-step there are no relative means for them.
  FindBenchmarkOptions o = small_options(1);
  o.runs = 3;
  o.methods = {SelectorKind::kFull};
  const FindBenchmarkSummary only_full = summarize(run_find_benchmark(f.map, f.hmm, o, quiet));
  EXPECT_FALSE(only_full.methods[0].relative_to_greedy.has_value());
  EXPECT_FALSE(only_full.methods[0].relative_to_one_step.has_value());
  EXPECT_TRUE(only_full.pairs.empty());
}

// A hand-made result: search times and replayed start walks per method.
FindBenchmarkResult made_result(const std::vector<std::pair<SelectorKind, std::vector<std::pair<double, int>>>>& m) {
  FindBenchmarkResult r;
  for (const auto& [kind, episodes] : m) {
    MethodEpisodes e;
    e.kind = kind;
    for (const auto& [time_s, walk] : episodes) {
      search::EpisodeResult x;
      x.search_time_s = time_s;
      x.replay_start_walk = walk;
      e.episodes.push_back(x);
    }
    r.methods.push_back(e);
  }
  return r;
}

TEST(FindBenchmark, ComparisonOfTwoScenariosIsThePairedAndTheClusteredTestPerMethod) {
  const FindBenchmarkResult mine = made_result({{SelectorKind::kGreedy, {{10, 0}, {12, 0}, {30, 1}, {8, 2}, {9, 2}}},
                                                {SelectorKind::kFull, {{5, 0}, {7, 0}, {20, 1}, {6, 2}, {4, 2}}}});
  const FindBenchmarkResult theirs = made_result({{SelectorKind::kGreedy, {{11, 0}, {12, 3}, {25, 1}, {9, 2}, {9, 2}}},
                                                  {SelectorKind::kFull, {{9, 0}, {8, 0}, {21, 1}, {6, 2}, {8, 4}}}});
  const FindComparison c = compare_find_benchmarks(mine, theirs);
  ASSERT_EQ(c.methods.size(), 2u);
  EXPECT_EQ(c.methods[0].kind, SelectorKind::kGreedy);
  EXPECT_EQ(c.methods[1].kind, SelectorKind::kFull);
  const std::vector<long long> walks{0, 0, 1, 2, 2};  // mine's start walks
  for (std::size_t m = 0; m < 2; ++m) {
    const std::vector<double> a = search_times(mine.methods[m]), b = search_times(theirs.methods[m]);
    const FindAgainstMethod& r = c.methods[m];
    EXPECT_DOUBLE_EQ(r.other_mean_search_s, mean(b));
    const PairedTTest t = paired_t_test(a, b);
    EXPECT_EQ(r.test.count, 5u);
    EXPECT_DOUBLE_EQ(r.test.mean_difference, t.mean_difference);
    EXPECT_DOUBLE_EQ(r.test.ci95_half_width, t.ci95_half_width);
    EXPECT_DOUBLE_EQ(r.test.t, t.t);
    EXPECT_DOUBLE_EQ(r.test.p_two_tailed, t.p_two_tailed);
    const ClusteredPairedTTest ct = clustered_paired_t_test(a, b, walks);
    EXPECT_EQ(r.by_start_walk.clusters, 3u);
    EXPECT_DOUBLE_EQ(r.by_start_walk.standard_error, ct.standard_error);
    EXPECT_DOUBLE_EQ(r.by_start_walk.ci95_half_width, ct.ci95_half_width);
    EXPECT_DOUBLE_EQ(r.by_start_walk.t, ct.t);
    EXPECT_DOUBLE_EQ(r.by_start_walk.p_two_tailed, ct.p_two_tailed);
  }
  EXPECT_DOUBLE_EQ(c.methods[0].test.mean_difference, (-1.0 + 0.0 + 5.0 - 1.0 + 0.0) / 5.0);
  EXPECT_EQ(c.methods[0].episodes_other_start_walk, 1);  // episode 1: walk 3 instead of 0
  EXPECT_EQ(c.methods[1].episodes_other_start_walk, 1);  // episode 4: walk 4 instead of 2

  // A scenario against itself: no difference, no evidence of one.
  const FindComparison self = compare_find_benchmarks(mine, mine);
  for (const FindAgainstMethod& r : self.methods) {
    EXPECT_EQ(r.test.mean_difference, 0.0);
    EXPECT_EQ(r.test.t, 0.0);
    EXPECT_EQ(r.test.p_two_tailed, 1.0);
    EXPECT_EQ(r.by_start_walk.p_two_tailed, 1.0);
    EXPECT_EQ(r.episodes_other_start_walk, 0);
  }
}

TEST(FindBenchmark, ComparisonRejectsResultsThatDoNotPair) {
  const FindBenchmarkResult two = made_result({{SelectorKind::kGreedy, {{1, 0}, {2, 1}}}});
  const FindBenchmarkResult three = made_result({{SelectorKind::kGreedy, {{1, 0}, {2, 1}, {3, 2}}}});
  const FindBenchmarkResult other_kind = made_result({{SelectorKind::kFull, {{1, 0}, {2, 1}}}});
  const FindBenchmarkResult more_methods =
      made_result({{SelectorKind::kGreedy, {{1, 0}, {2, 1}}}, {SelectorKind::kFull, {{1, 0}, {2, 1}}}});
  EXPECT_THROW(compare_find_benchmarks(two, three), std::invalid_argument);
  EXPECT_THROW(compare_find_benchmarks(two, other_kind), std::invalid_argument);
  EXPECT_THROW(compare_find_benchmarks(two, more_methods), std::invalid_argument);
  EXPECT_NO_THROW(compare_find_benchmarks(two, two));
}

TEST(FindBenchmark, ReportsProgressUpToOne) {
  const Fixture& f = fixture();
  RecordingProgress progress;
  run_find_benchmark(f.map, f.hmm, small_options(2), progress);
  ASSERT_GE(progress.fractions.size(), 2u);
  EXPECT_EQ(progress.stages.front(), "episodes");
  EXPECT_DOUBLE_EQ(progress.fractions.front(), 0.0);
  EXPECT_DOUBLE_EQ(progress.fractions.back(), 1.0);
  EXPECT_TRUE(std::is_sorted(progress.fractions.begin(), progress.fractions.end()));
}

TEST(FindBenchmark, CalibrationPicksTheLimitWithTheSmallestHmmMeanDeterministically) {
  const Fixture& f = fixture();
  NullProgress quiet;
  CalibrationOptions c;
  c.candidates_s = {90.0, 30.0, 300.0};
  c.runs = 6;
  c.seed = 7;
  c.threads = 1;
  c.episode.max_time_s = 900.0;
  const CalibrationResult one = calibrate_time_limit(f.map, f.hmm, c, quiet);
  c.threads = 2;
  const CalibrationResult two = calibrate_time_limit(f.map, f.hmm, c, quiet);
  ASSERT_EQ(one.rows.size(), 3u);
  EXPECT_EQ(one.objective_methods, (std::vector<SelectorKind>{SelectorKind::kLimited, SelectorKind::kFull}));
  double best = 1e300, best_limit = 0.0;
  for (std::size_t i = 0; i < one.rows.size(); ++i) {
    const CalibrationRow& row = one.rows[i];
    EXPECT_DOUBLE_EQ(row.limit_s, c.candidates_s[i]);
    ASSERT_EQ(row.methods.size(), 3u);
    // Objective = average of the limited and full means.
    EXPECT_DOUBLE_EQ(row.objective_s, (row.methods[1].mean_search_s + row.methods[2].mean_search_s) / 2.0);
    EXPECT_DOUBLE_EQ(row.objective_s, two.rows[i].objective_s);
    if (row.objective_s < best || (row.objective_s == best && row.limit_s < best_limit)) {
      best = row.objective_s;
      best_limit = row.limit_s;
    }
  }
  EXPECT_DOUBLE_EQ(one.chosen_limit_s, best_limit);
  EXPECT_DOUBLE_EQ(two.chosen_limit_s, best_limit);
  // The row for a limit is the benchmark run with that limit.
  FindBenchmarkOptions o;
  o.methods = c.methods;
  o.runs = c.runs;
  o.seed = c.seed;
  o.episode = c.episode;
  o.episode.switch_to_greedy_after_s = 30.0;
  const FindBenchmarkSummary s = summarize(run_find_benchmark(f.map, f.hmm, o, quiet));
  EXPECT_DOUBLE_EQ(one.rows[1].methods[2].mean_search_s, s.methods[2].search_s.mean);
  EXPECT_DOUBLE_EQ(one.rows[1].methods[0].switched_to_greedy_pct, s.methods[0].switched_to_greedy_pct);
}

}  // namespace
}  // namespace foresight
