#include "foresight/runtime/follow/follow_meeting.hpp"

#include "foresight/runtime/follow/follow_heuristic.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "runtime/follow/follow_test_support.hpp"

namespace foresight {
namespace {

// The loop (search_test_map.hpp): destinations a = node 0, b = 6, c = 10,
// d = 16, robot edges 1.5 m at 1 m/s. The person has just reached b or c
// (the end of a path from a; weights given) and waits there U[wait_min_s,
// wait_max_s] from now (their first of several visits).
follow::GraphParticleFilter arrived_at_b_or_c(const CompiledMap& m, double weight_b, double weight_c) {
  std::vector<follow::LegHypothesis> h(2);
  for (int k = 0; k < 2; ++k) {
    const std::size_t path = test::find_path(m, 0, k + 1);
    h[static_cast<std::size_t>(k)].path = static_cast<std::int32_t>(path);
    h[static_cast<std::size_t>(k)].path_index = static_cast<std::int32_t>(m.person.paths[path].nodes.size()) - 1;
  }
  h[0].weight = weight_b;
  h[1].weight = weight_c;
  return follow::GraphParticleFilter::create_from(m, h, sim::Rng(5));
}

CompiledMap loop_with_waits(double wait_min_s, double wait_max_s) {
  CompiledMap m = test::loop_map();
  m.person.human.wait_min_s = wait_min_s;
  m.person.human.wait_max_s = wait_max_s;
  return m;
}

// The tour from `robot` for that person, who waits U[wait_min_s, wait_max_s].
follow::MeetingTour tour_for_b_or_c(double wait_min_s, double wait_max_s, double weight_b, double weight_c,
                                    NodeId robot) {
  const CompiledMap m = loop_with_waits(wait_min_s, wait_max_s);
  const follow::FollowActionSpace space(m);
  return follow::plan_meeting_tour(space, arrived_at_b_or_c(m, weight_b, weight_c), robot, {});
}

// The leg a -> c through the cross corridor (nodes 0 1 2 3 20 21 22 13 12
// 11 10), for a person at its `index`-th node, walking.
std::vector<follow::LegHypothesis> walking_a_to_c(const CompiledMap& m, std::int32_t index) {
  std::size_t path = m.person.paths.size();
  for (std::size_t i = 0; i < m.person.paths.size(); ++i)
    if (m.person.paths[i].from == 0 && m.person.paths[i].to == 2 && m.person.paths[i].nodes.size() == 11) path = i;
  EXPECT_LT(path, m.person.paths.size());
  std::vector<follow::LegHypothesis> h(1);
  h[0].path = static_cast<std::int32_t>(path);
  h[0].path_index = index;
  h[0].weight = 1.0;
  return h;
}

// Lost at `robot` (looked for there for `unseen_steps`), the belief
// `filter`'s, with a prediction toward c (node 10) through `predicted`.
follow::FollowContext lost_at(NodeId robot, int unseen_steps, NodeId predicted,
                              const follow::GraphParticleFilter& filter) {
  follow::FollowContext c;
  c.robot_node = robot;
  c.last_seen_node = robot;
  c.last_seen_visited = true;
  c.unseen_steps = unseen_steps;
  c.prediction.node = predicted;
  c.prediction.destination_node = NodeId(10);
  c.prediction.destination = 2;
  c.searched_destinations.assign(4, 0);
  c.filter = &filter;
  return c;
}

// look_round_pays from `robot`, nothing searched, against the tour planned from there.
bool look_pays(const follow::FollowActionSpace& space, const follow::GraphParticleFilter& filter, NodeId robot,
               double look_s) {
  return follow::look_round_pays(space, filter, robot, {}, look_s, follow::plan_meeting_tour(space, filter, robot, {}));
}

// From a (node 0) b is 9 m away and c 15 m (through the cross corridor),
// b to c 6 m. With waits of 10-20 s the likelier c (0.6) is reached at 15 s
// whichever comes first, met with probability 0.5; b (0.4) only in full
// when it comes first: b, c meets 0.4 + 0.3, c, b 0.3 + 0.
TEST(FollowMeeting, SearchesTheDestinationItCanStillReachInTimeFirst) {
  const follow::MeetingTour tour = tour_for_b_or_c(10.0, 20.0, 0.4, 0.6, NodeId(0));
  ASSERT_EQ(tour.destinations.size(), 2U);
  EXPECT_EQ(tour.destinations[0], 1) << "b, though c is likelier";
  EXPECT_EQ(tour.destinations[1], 2);
  // The particles are drawn from the hypotheses by weight: about 0.4 and 0.6.
  EXPECT_NEAR(tour.meet_probability, 0.7, 0.05);
}

// With waits long enough for both orders to meet the person, the order with
// the shorter expected drive wins: from node 13 (the cross corridor's top
// junction) c is 4.5 m away, b 10.5 m, and going by c costs b only 1.5 s more.
TEST(FollowMeeting, TiesGoToTheShorterExpectedDrive) {
  const follow::MeetingTour tour = tour_for_b_or_c(100.0, 200.0, 0.8, 0.2, NodeId(13));
  ASSERT_EQ(tour.destinations.size(), 2U);
  EXPECT_NEAR(tour.meet_probability, 1.0, 1e-9);
  EXPECT_EQ(tour.destinations[0], 2) << "c on the way to the likelier b";
  // From a, b comes first: 9 s to it, c 6 m further.
  const follow::MeetingTour from_a = tour_for_b_or_c(100.0, 200.0, 0.8, 0.2, NodeId(0));
  EXPECT_EQ(from_a.destinations[0], 1);
  EXPECT_GT(from_a.expected_drive_s, 9.0);
  EXPECT_LT(from_a.expected_drive_s, 15.0);
}

TEST(FollowMeeting, LeavesOutSearchedAndEmptyDestinations) {
  const CompiledMap m = loop_with_waits(10.0, 60.0);
  const follow::FollowActionSpace space(m);
  const follow::GraphParticleFilter filter = arrived_at_b_or_c(m, 0.5, 0.5);
  const std::vector<std::uint8_t> b_searched = {0, 1, 0, 0};
  const follow::MeetingTour tour = follow::plan_meeting_tour(space, filter, NodeId(0), b_searched);
  ASSERT_EQ(tour.destinations.size(), 1U) << "a and d hold no particle, b is searched";
  EXPECT_EQ(tour.destinations[0], 2);
  const std::vector<std::uint8_t> both = {0, 1, 1, 0};
  EXPECT_TRUE(follow::plan_meeting_tour(space, filter, NodeId(0), both).destinations.empty());
}

// A person still walking, 3 m before c (path a -> c through the cross
// corridor, at node 12), at 0.5-1.2 m/s, who waits at most 1 s there: a
// robot next to c meets them, one at a (15 m, 15 s away) cannot, unless it
// is their last leg.
TEST(FollowMeeting, CountsTheWalkStillAhead) {
  const CompiledMap m = loop_with_waits(0.0, 1.0);
  const follow::FollowActionSpace space(m);
  const std::vector<follow::LegHypothesis> h = walking_a_to_c(m, 8);
  ASSERT_EQ(m.person.paths[static_cast<std::size_t>(h[0].path)].nodes[8], NodeId(12));
  const follow::GraphParticleFilter filter = follow::GraphParticleFilter::create_from(m, h, sim::Rng(5));
  EXPECT_NEAR(follow::plan_meeting_tour(space, filter, NodeId(11), {}).meet_probability, 1.0, 1e-9);
  EXPECT_NEAR(follow::plan_meeting_tour(space, filter, NodeId(0), {}).meet_probability, 0.0, 1e-9);
  // On their last leg (one visit) the person stays at c for good: met however late.
  CompiledMap once = m;
  once.person.human.visits = 1;
  const follow::FollowActionSpace space_once(once);
  const follow::GraphParticleFilter last_leg = follow::GraphParticleFilter::create_from(once, h, sim::Rng(5));
  EXPECT_NEAR(follow::plan_meeting_tour(space_once, last_leg, NodeId(0), {}).meet_probability, 1.0, 1e-9);
}

// The rule with `meet`: lost and looked for at node 3, it heads for the
// tour's first destination (b, 4.5 m: met in full, then c at 10.5 s) instead
// of the three-steps-ahead prediction (node 13, by the cross corridor).
TEST(FollowMeeting, TheLostRuleHeadsForTheToursFirstDestination) {
  const CompiledMap m = loop_with_waits(10.0, 20.0);
  const follow::FollowActionSpace space(m);
  const follow::GraphParticleFilter filter = arrived_at_b_or_c(m, 0.4, 0.6);
  follow::FollowContext c = lost_at(NodeId(3), 8, NodeId(13), filter);
  follow::FollowVariant v;
  v.heuristic = follow::FollowHeuristic::kTrail;
  v.search_steps = 8;
  EXPECT_EQ(follow::follow_heuristic_step(space, c, v).target, NodeId(20)) << "without meet: to the prediction";
  v.meet_tour = true;
  EXPECT_EQ(follow::follow_heuristic_step(space, c, v).target, NodeId(4));
  c.robot_node = NodeId(6);
  EXPECT_EQ(follow::follow_heuristic_step(space, c, v).kind, follow::FollowActionKind::kObserve)
      << "on b, not searched yet: waits there";
  c.searched_destinations[1] = 1;
  EXPECT_EQ(follow::follow_heuristic_step(space, c, v).target, NodeId(7)) << "b searched: on to c";
}

// `weigh`. A person walking a -> c through the cross corridor, at node 21
// (7.5 m before c; the filter's mean pace 0.85 m/s: there after 8.8 s), who
// waits at most 1 s there. From node 3, 3 m down the cross corridor, a look
// round sees them at once, and the tour (c after 10.5 s) comes too late: the
// look round pays. From node 16 (the top left corner, behind the block) it
// sees nothing; the tour reaches c at 9 s and meets them with probability
// 1 - (9 - 8.8) (a wait U[0, 1] s still going on), after a 12 s look round
// not at all: it does not pay.
TEST(FollowMeeting, ALookRoundPaysOnlyWhereItCanSeeThePerson) {
  const CompiledMap m = loop_with_waits(0.0, 1.0);
  const follow::FollowActionSpace space(m);
  const std::vector<follow::LegHypothesis> h = walking_a_to_c(m, 5);
  ASSERT_EQ(m.person.paths[static_cast<std::size_t>(h[0].path)].nodes[5], NodeId(21));
  const follow::GraphParticleFilter filter = follow::GraphParticleFilter::create_from(m, h, sim::Rng(5));
  ASSERT_NEAR(filter.speed_mps(), 0.85, 1e-9);
  ASSERT_TRUE(std::binary_search(m.visible_nodes[3].begin(), m.visible_nodes[3].end(), NodeId(21)));
  ASSERT_FALSE(std::binary_search(m.visible_nodes[16].begin(), m.visible_nodes[16].end(), NodeId(21)));
  EXPECT_NEAR(follow::plan_meeting_tour(space, filter, NodeId(16), {}).meet_probability, 1.0 - (9.0 - 7.5 / 0.85),
              1e-9);
  EXPECT_TRUE(look_pays(space, filter, NodeId(3), 12.0));
  EXPECT_FALSE(look_pays(space, filter, NodeId(16), 12.0));
  // A look so short that the tour loses nothing by it: ties go to the look round.
  EXPECT_TRUE(look_pays(space, filter, NodeId(16), 0.0));
  // On their last leg the person stays at c for good: the look round costs nothing.
  CompiledMap once = m;
  once.person.human.visits = 1;
  const follow::FollowActionSpace space_once(once);
  const follow::GraphParticleFilter last_leg = follow::GraphParticleFilter::create_from(once, h, sim::Rng(5));
  EXPECT_TRUE(look_pays(space_once, last_leg, NodeId(16), 12.0));
}

// The rule with `meet` and `weigh`, just lost at node 16 with the person of
// the test above out of its view: without `weigh` it looks round there; with
// it, it sets off on the tour.
TEST(FollowMeeting, TheWeighedRuleSkipsALookRoundThatCannotSeeThePerson) {
  const CompiledMap m = loop_with_waits(0.0, 1.0);
  const follow::FollowActionSpace space(m);
  const std::vector<follow::LegHypothesis> h = walking_a_to_c(m, 5);
  const follow::GraphParticleFilter filter = follow::GraphParticleFilter::create_from(m, h, sim::Rng(5));
  const follow::FollowContext c = lost_at(NodeId(16), 1, NodeId(22), filter);
  follow::FollowVariant v;
  v.heuristic = follow::FollowHeuristic::kTrail;
  v.search_steps = 8;
  v.meet_tour = true;
  EXPECT_EQ(follow::follow_heuristic_step(space, c, v).kind, follow::FollowActionKind::kObserve);
  v.weigh_look = true;
  const follow::FollowAction step = follow::follow_heuristic_step(space, c, v);
  EXPECT_EQ(step.kind, follow::FollowActionKind::kMove);
  EXPECT_EQ(step.target, NodeId(15)) << "toward c, the tour's only destination, along the top corridor";
}

}  // namespace
}  // namespace foresight
