#include "foresight/runtime/assist/assist_simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "runtime/assist/assist_test_support.hpp"

namespace foresight {
namespace {

assist::AssistSessionOptions small(assist::AssistMethod method) {
  assist::AssistSessionOptions o;
  o.method = method;
  o.search.selector = search::SelectorKind::kLimited;
  o.follow.filter.particle_count = 100;
  return o;
}

TEST(AssistSimulation, RunsTheWholeDurationWithConsistentCounts) {
  const CompiledMap m = test::assist_loop_map();
  const search::PersonHmm hmm = search::PersonHmm::build(m, m.person, assist::HandoffOptions{}.speed_classes);
  const auto tables = std::make_shared<const QTableFile>(test::flat_tables(m));
  assist::AssistEpisodeOptions e;
  e.duration_s = 300.0;
  e.record = true;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const assist::AssistEpisodeResult r =
        assist::run_assist_episode(m, hmm, tables, small(assist::AssistMethod::kHandoff), seed, e);
    EXPECT_EQ(r.steps, static_cast<std::int64_t>(std::floor(300.0 / step_seconds(m.parameters) + 1e-9)));
    EXPECT_LE(r.visible_steps, r.steps);
    EXPECT_EQ(static_cast<int>(r.refind_s.size()), r.losses);
    EXPECT_LE(r.met_arrivals, r.arrivals);
    EXPECT_EQ(r.records.size(), static_cast<std::size_t>(r.steps));
    EXPECT_EQ(r.snapshots.size(), r.changes.size());
    if (r.found) {
      EXPECT_LT(r.first_found_s, 300.0);
      EXPECT_GT(r.visible_steps, 0);
    }
    int losses = 0;
    for (const assist::ModeChange& c : r.changes) losses += c.from == SessionMode::kFollowing ? 1 : 0;
    EXPECT_EQ(losses, r.losses);
  }
}

// Paired: every method meets the same person, and all start with the same
// search from the prior, so the first detection is the same for all.
TEST(AssistSimulation, MethodsMeetTheSamePersonAndTheSameSeedRepeats) {
  const CompiledMap m = test::assist_loop_map();
  const search::PersonHmm hmm = search::PersonHmm::build(m, m.person, assist::HandoffOptions{}.speed_classes);
  const auto tables = std::make_shared<const QTableFile>(test::flat_tables(m));
  assist::AssistEpisodeOptions e;
  e.duration_s = 240.0;
  e.record = true;
  for (std::uint64_t seed : {4u, 5u}) {
    std::vector<assist::AssistEpisodeResult> r;
    for (auto method : {assist::AssistMethod::kHandoff, assist::AssistMethod::kRestart, assist::AssistMethod::kRotate})
      r.push_back(assist::run_assist_episode(m, hmm, tables, small(method), seed, e));
    for (std::size_t i = 1; i < r.size(); ++i) {
      EXPECT_EQ(r[i].first_found_s, r[0].first_found_s) << "seed " << seed;
      for (std::size_t k = 0; k < r[0].records.size(); k += 7)
        EXPECT_EQ(r[i].records[k].person.x_m, r[0].records[k].person.x_m) << "the same walk, step " << k;
    }
    const assist::AssistEpisodeResult again =
        assist::run_assist_episode(m, hmm, tables, small(assist::AssistMethod::kHandoff), seed, e);
    EXPECT_EQ(again.visible_steps, r[0].visible_steps);
    EXPECT_EQ(again.refind_s, r[0].refind_s);
    EXPECT_EQ(again.changes.size(), r[0].changes.size());
  }
}

}  // namespace
}  // namespace foresight
