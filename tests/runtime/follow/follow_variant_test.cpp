#include "foresight/runtime/follow/follow_variant.hpp"

#include <gtest/gtest.h>

#include <map>
#include <stdexcept>
#include <string>

#include "foresight/runtime/core/q_table.hpp"
#include "foresight/runtime/follow/follow_relative_state.hpp"

namespace foresight {
namespace {

TEST(FollowVariant, TheChainAddsOneChangeAtATime) {
  const follow::FollowVariant d = follow::FollowVariant::named("dissertation");
  EXPECT_FALSE(d.replacing_traces);
  EXPECT_EQ(d.still_guard_steps, 0);
  EXPECT_EQ(d.min_visits, 0);
  EXPECT_EQ(d.heuristic, follow::FollowHeuristic::kPrediction);
  EXPECT_FALSE(d.heuristic_prior);
  const follow::FollowVariant r = follow::FollowVariant::named("replacing");
  EXPECT_TRUE(r.replacing_traces);
  EXPECT_EQ(r.still_guard_steps, 0);
  const follow::FollowVariant u = follow::FollowVariant::named("unstuck");
  EXPECT_TRUE(u.replacing_traces);
  EXPECT_GT(u.still_guard_steps, 0);
  EXPECT_EQ(u.min_visits, 0);
  const follow::FollowVariant f = follow::FollowVariant::named("fallback");
  EXPECT_GT(f.min_visits, 0);
  EXPECT_EQ(f.heuristic, follow::FollowHeuristic::kPrediction);
  const follow::FollowVariant t = follow::FollowVariant::named("trail");
  EXPECT_EQ(t.heuristic, follow::FollowHeuristic::kTrail);
  EXPECT_GT(t.search_steps, 0);
  EXPECT_FALSE(t.heuristic_prior);
  const follow::FollowVariant p = follow::FollowVariant::named("prior");
  EXPECT_TRUE(p.heuristic_prior && p.replacing_traces && p.min_visits > 0 && p.still_guard_steps > 0);
  EXPECT_GT(p.override_margin, 0.0);
  EXPECT_FALSE(p.search_destinations);
  const follow::FollowVariant sw = follow::FollowVariant::named("sweep");
  EXPECT_TRUE(sw.search_destinations && sw.heuristic_prior);
  EXPECT_EQ(sw.intercept_confidence, 0.0);
  const follow::FollowVariant in = follow::FollowVariant::named("intercept");
  EXPECT_TRUE(in.search_destinations && in.heuristic_prior);
  EXPECT_GT(in.intercept_confidence, 0.0);
  EXPECT_LE(in.intercept_confidence, 1.0);
  EXPECT_EQ(in.recovery_alpha_fast, 0.0);
  const follow::FollowVariant rec = follow::FollowVariant::named("recover");
  EXPECT_GT(rec.intercept_confidence, 0.0);
  EXPECT_GT(rec.recovery_alpha_slow, 0.0);
  EXPECT_GT(rec.recovery_alpha_fast, rec.recovery_alpha_slow);
  const follow::ParticleFilterOptions filter = rec.filter_options({});
  EXPECT_EQ(filter.recovery_alpha_fast, rec.recovery_alpha_fast);
  EXPECT_EQ(in.filter_options({}).recovery_alpha_fast, 0.0);
  const follow::FollowVariant ref = follow::FollowVariant::named("heuristic");
  EXPECT_TRUE(ref.search_destinations && ref.intercept_confidence > 0.0)
      << "the reference runs the default's heuristic";
  // Side changes sit on top of replacing traces only.
  const follow::FollowVariant seen = follow::FollowVariant::named("seen");
  EXPECT_TRUE(seen.seen_in_state && seen.replacing_traces);
  EXPECT_EQ(seen.still_guard_steps, 0);
  EXPECT_TRUE(follow::FollowVariant::named("shaping").potential_shaping);
  EXPECT_TRUE(follow::FollowVariant::named("heuristic").heuristic_only);
  // The building changes: the rule's detour is the reference's too; the
  // default prices failures and tiles distances in walks; pursue is a side
  // change on the default.
  const follow::FollowVariant scale = follow::FollowVariant::named("scale");
  EXPECT_TRUE(scale.detour_ratio > 0.0 && scale.hold_guard && scale.failure_walks > 0.0 && scale.walk_scaled_features);
  EXPECT_FALSE(scale.pursue);
  EXPECT_GT(ref.detour_ratio, 0.0);
  EXPECT_FALSE(ref.hold_guard);
  const follow::FollowVariant pursue = follow::FollowVariant::named("pursue");
  EXPECT_TRUE(pursue.pursue && pursue.walk_scaled_features);
  EXPECT_EQ(scale.feature_scale(), 1.0) << "no walk measured yet: metres";
  // The search for a lost person: the tour, then values only in view.
  EXPECT_FALSE(scale.meet_tour || scale.values_in_view_only);
  const follow::FollowVariant trust = follow::FollowVariant::named("trust");
  EXPECT_TRUE(trust.meet_tour && trust.values_in_view_only && trust.walk_scaled_features);
  EXPECT_FALSE(follow::FollowVariant::named("meet").values_in_view_only);
  // The weighed look round: a side change on top of meet.
  const follow::FollowVariant weigh = follow::FollowVariant::named("weigh");
  EXPECT_TRUE(weigh.meet_tour && weigh.weigh_look && weigh.walk_scaled_features && !weigh.values_in_view_only);
  EXPECT_FALSE(follow::FollowVariant::named("meet").weigh_look || follow::FollowVariant::named("trust").weigh_look);
  const follow::FollowVariant sure = follow::FollowVariant::named("sure");
  const follow::FollowVariant coming = follow::FollowVariant::named("coming");
  EXPECT_TRUE(sure.weigh_look && sure.sure_hold && !sure.coming_hold);
  EXPECT_TRUE(coming.weigh_look && coming.coming_hold && !coming.sure_hold);
  EXPECT_FALSE(weigh.sure_hold || weigh.coming_hold);
  follow::FollowVariant trained = scale;
  trained.walk_m = 2.0 * follow::FollowFeatures::kReferenceWalkM;
  EXPECT_DOUBLE_EQ(trained.feature_scale(), 2.0);
  // "default" resolves to a named variant.
  EXPECT_EQ(follow::FollowVariant::named("default").name, follow::default_follow_variant());
}

TEST(FollowVariant, ExplicitSetsAndUnknownNames) {
  const follow::FollowVariant v = follow::FollowVariant::named("replacing+seen+unstuck");
  EXPECT_EQ(v.name, "replacing+seen+unstuck");
  EXPECT_TRUE(v.replacing_traces && v.seen_in_state);
  EXPECT_GT(v.still_guard_steps, 0);
  EXPECT_EQ(v.min_visits, 0);
  EXPECT_THROW(follow::FollowVariant::named("best"), std::invalid_argument);
  EXPECT_THROW(follow::FollowVariant::named("replacing+magic"), std::invalid_argument);
  for (const std::string& name : follow::FollowVariant::names())
    EXPECT_NO_THROW(follow::FollowVariant::named(name)) << name;
}

// What follow-train writes into the Q-table file's manifest is what the
// robot and the bench read back, for every named variant.
TEST(FollowVariant, RoundTripsThroughTheQTableFileHeader) {
  for (const std::string& name : follow::FollowVariant::names()) {
    const follow::FollowVariant v = follow::FollowVariant::named(name);
    QTableFile file;
    file.manifest = v.to_manifest();
    file.tables.push_back({"a", QTable(std::vector<int>{2, 3}, 0.0)});
    const std::string bytes = encode_q_tables(file);
    const follow::FollowVariant back =
        follow::FollowVariant::from_manifest(decode_q_tables(bytes, "test.fsq").manifest);
    EXPECT_EQ(back.name, v.name);
    EXPECT_EQ(back.replacing_traces, v.replacing_traces) << name;
    EXPECT_EQ(back.seen_in_state, v.seen_in_state) << name;
    EXPECT_EQ(back.potential_shaping, v.potential_shaping) << name;
    EXPECT_EQ(back.still_guard_steps, v.still_guard_steps) << name;
    EXPECT_EQ(back.min_visits, v.min_visits) << name;
    EXPECT_EQ(back.heuristic, v.heuristic) << name;
    EXPECT_EQ(back.search_steps, v.search_steps) << name;
    EXPECT_EQ(back.heuristic_prior, v.heuristic_prior) << name;
    EXPECT_EQ(back.override_margin, v.override_margin) << name;
    EXPECT_EQ(back.heuristic_only, v.heuristic_only) << name;
    EXPECT_EQ(back.pursue, v.pursue) << name;
    EXPECT_EQ(back.detour_ratio, v.detour_ratio) << name;
    EXPECT_EQ(back.hold_guard, v.hold_guard) << name;
    EXPECT_EQ(back.failure_walks, v.failure_walks) << name;
    EXPECT_EQ(back.walk_scaled_features, v.walk_scaled_features) << name;
    EXPECT_EQ(back.walk_m, v.walk_m) << name;
    EXPECT_EQ(back.meet_tour, v.meet_tour) << name;
    EXPECT_EQ(back.values_in_view_only, v.values_in_view_only) << name;
    EXPECT_EQ(back.weigh_look, v.weigh_look) << name;
    EXPECT_EQ(back.sure_hold, v.sure_hold) << name;
    EXPECT_EQ(back.coming_hold, v.coming_hold) << name;
    EXPECT_EQ(back.search_destinations, v.search_destinations) << name;
    EXPECT_EQ(back.intercept_confidence, v.intercept_confidence) << name;
    EXPECT_EQ(back.recovery_alpha_slow, v.recovery_alpha_slow) << name;
    EXPECT_EQ(back.recovery_alpha_fast, v.recovery_alpha_fast) << name;
  }
}

TEST(FollowVariant, OldTablesAreTheDissertationsAndBadKeysAreNamed) {
  const follow::FollowVariant old = follow::FollowVariant::from_manifest({{"alpha", "0.1"}});
  EXPECT_EQ(old.name, "dissertation");
  EXPECT_FALSE(old.replacing_traces || old.heuristic_prior || old.heuristic_only);
  EXPECT_EQ(old.still_guard_steps, 0);
  const auto message = [](const std::map<std::string, std::string>& m) -> std::string {
    try {
      follow::FollowVariant::from_manifest(m);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(message({{"variant.replacing_traces", "yes"}}).find("variant.replacing_traces"), std::string::npos);
  EXPECT_NE(message({{"variant.min_visits", "-3"}}).find("variant.min_visits"), std::string::npos);
  EXPECT_NE(message({{"variant.heuristic", "psychic"}}).find("variant.heuristic"), std::string::npos);
  EXPECT_NE(message({{"variant.override_margin", "nan"}}).find("variant.override_margin"), std::string::npos);
  EXPECT_NE(message({{"variant.search_steps", "8x"}}).find("variant.search_steps"), std::string::npos);
  EXPECT_NE(message({{"variant.intercept_confidence", "1.5"}}).find("variant.intercept_confidence"), std::string::npos);
  EXPECT_NE(message({{"variant.recovery_alpha_slow", "0.2"}, {"variant.recovery_alpha_fast", "0.1"}})
                .find("variant.recovery_alpha_fast"),
            std::string::npos);
}

}  // namespace
}  // namespace foresight
