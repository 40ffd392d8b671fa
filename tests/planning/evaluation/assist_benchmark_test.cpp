#include "foresight/planning/evaluation/assist_benchmark.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "runtime/assist/assist_test_support.hpp"

namespace foresight {
namespace {

AssistBenchmarkOptions small_bench() {
  AssistBenchmarkOptions o;
  o.runs = 6;
  o.seed = 3;
  o.session.search.selector = search::SelectorKind::kLimited;
  o.session.follow.filter.particle_count = 100;
  o.episode.duration_s = 240.0;
  return o;
}

TEST(AssistBenchmark, PairedRunsAreIdenticalAtAnyThreadCount) {
  const CompiledMap m = test::loop_map();
  const QTableFile tables = test::flat_tables(m);
  NullProgress quiet;
  AssistBenchmarkOptions o = small_bench();
  o.threads = 1;
  const AssistBenchmarkResult a = run_assist_benchmark(m, tables, o, quiet);
  o.threads = 2;
  const AssistBenchmarkResult b = run_assist_benchmark(m, tables, o, quiet);
  ASSERT_EQ(a.methods.size(), 3u);
  for (std::size_t i = 0; i < a.methods.size(); ++i) {
    for (std::size_t k = 0; k < a.methods[i].runs.size(); ++k) {
      EXPECT_EQ(a.methods[i].runs[k].with_person_pct, b.methods[i].runs[k].with_person_pct);
      EXPECT_EQ(a.methods[i].runs[k].refind_s, b.methods[i].runs[k].refind_s);
      EXPECT_EQ(a.methods[i].runs[k].first_found_s, a.methods[0].runs[k].first_found_s)
          << "every method starts with the same search";
    }
  }
  const std::vector<AssistMethodSummary> s = summarize_assist_methods(a);
  ASSERT_EQ(s.size(), 3u);
  for (const AssistMethodSummary& x : s) {
    EXPECT_EQ(x.runs, 6);
    EXPECT_GE(x.with_person_pct.mean, 0.0);
    EXPECT_LE(x.with_person_pct.mean, 100.0);
    EXPECT_EQ(x.refind_s.count, x.losses);
    EXPECT_NEAR(x.losses_per_hour, static_cast<double>(x.losses) / (6 * 240.0 / 3600.0), 0.1);
  }
  const std::vector<AssistPairSummary> p = summarize_assist_pairs(a);
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[0].a, assist::AssistMethod::kHandoff);
  EXPECT_EQ(p[0].b, assist::AssistMethod::kRestart);
  EXPECT_EQ(p[2].a, assist::AssistMethod::kRestart);
  EXPECT_EQ(p[0].first_found_s.p_two_tailed, 1.0) << "identical first searches";
}

TEST(AssistBenchmark, RejectsBadOptions) {
  const CompiledMap m = test::loop_map();
  const QTableFile tables = test::flat_tables(m);
  NullProgress quiet;
  AssistBenchmarkOptions o = small_bench();
  o.runs = 0;
  EXPECT_THROW(run_assist_benchmark(m, tables, o, quiet), std::invalid_argument);
  o = small_bench();
  o.methods = {assist::AssistMethod::kRotate, assist::AssistMethod::kRotate};
  EXPECT_THROW(run_assist_benchmark(m, tables, o, quiet), std::invalid_argument);
  QTableFile foreign = tables;
  foreign.manifest["graph_fingerprint"] = "0";
  EXPECT_THROW(run_assist_benchmark(m, foreign, small_bench(), quiet), std::invalid_argument);
}

}  // namespace
}  // namespace foresight
