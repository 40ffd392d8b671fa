// The compiled map's rules, in one place: a valid hand-built map passes
// from_parts; breaking any one rule is refused with a message naming it; the
// artifact loader applies the same rules; the HMM and the particle filter
// refuse a person model by the same rules.
#include "foresight/runtime/core/map_validation.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "runtime/core/hand_graph.hpp"

namespace foresight::test {
namespace {

// a(0) - b(1) - c(2) in a row, 1 m apart; destinations at a and c; the person
// walks a -> c along the row and back.
CompiledMap three_in_a_row() {
  CompiledMap m;
  add_node(m, 0.0, 0.0);
  add_node(m, 1.0, 0.0);
  add_node(m, 2.0, 0.0);
  m.edges.push_back(make_edge(m, 0, 1, true, true));
  m.edges.push_back(make_edge(m, 1, 2, true, true));
  m.destinations = {{"a", NodeId(0)}, {"c", NodeId(2)}};
  m.person.transition = {{0.0, 1.0}, {1.0, 0.0}};
  TypicalPath there;
  there.from = 0;
  there.to = 1;
  there.nodes = ids({0, 1, 2});
  TypicalPath back = there;
  back.from = 1;
  back.to = 0;
  back.nodes = ids({2, 1, 0});
  m.person.paths = {there, back};
  finish_graph(m);  // from_parts
  return m;
}

// The rule broken by `breaks`, as validate() reports it (empty if none).
std::string broken_rule(const std::function<void(CompiledMap&)>& breaks) {
  CompiledMap m = three_in_a_row();
  breaks(m);
  try {
    validate(m);
  } catch (const MapInvariantError& e) {
    EXPECT_EQ(std::string(e.what()), "compiled map: " + e.rule());
    return e.rule();
  }
  return "";
}

TEST(MapValidation, AValidHandBuiltMapPassesAndGetsItsAdjacency) {
  const CompiledMap m = three_in_a_row();
  EXPECT_NO_THROW(validate(m));
  ASSERT_EQ(m.adjacency.size(), 3u);
  EXPECT_EQ(m.adjacency[1].size(), 2u);  // from_parts rebuilt it
}

TEST(MapValidation, EachBrokenRuleIsNamed) {
  EXPECT_EQ(broken_rule([](CompiledMap& m) { m.edges[0].v = NodeId(7); }), "edge node out of range");
  EXPECT_EQ(broken_rule([](CompiledMap& m) { m.edges[1].length_m = -1.0; }), "bad edge length");
  EXPECT_EQ(broken_rule([](CompiledMap& m) {
              m.edges[0].path = {{0.0, 0.0}, {0.9, 0.0}};
            }),
            "edge path does not join its nodes");
  EXPECT_EQ(broken_rule([](CompiledMap& m) {
              m.edges[0].path = {{0.0, 0.0}, {0.5, 0.5}, {1.0, 0.0}};
            }),
            "edge length differs from its path");
  EXPECT_EQ(broken_rule([](CompiledMap& m) { m.destinations[1].node = NodeId(); }),
            "destination 'c' has no graph node");
  EXPECT_EQ(broken_rule([](CompiledMap& m) { m.human_distance_m.pop_back(); }), "distance table size mismatch");
  EXPECT_EQ(broken_rule([](CompiledMap& m) { m.visible_nodes.resize(2); }), "visibility table size mismatch");
  EXPECT_EQ(broken_rule([](CompiledMap& m) { m.fov_nodes.resize(4, {NodeId(3)}); }), "FOV table: node id out of range");
  EXPECT_EQ(broken_rule([](CompiledMap& m) { m.person.transition[0].push_back(0.0); }),
            "destination transition row 0 has the wrong size");
  EXPECT_EQ(broken_rule([](CompiledMap& m) { m.person.transition[1][0] = -0.5; }),
            "destination transition probability is negative or not finite");
  EXPECT_EQ(broken_rule([](CompiledMap& m) { m.person.paths[0].to = 5; }),
            "typical path 0 names a destination that does not exist");
  EXPECT_EQ(broken_rule([](CompiledMap& m) {
              m.person.paths[1].nodes = ids({2, 0});
            }),
            "typical path 1: nodes 2 and 0 are not joined by a human-passable edge");
  EXPECT_EQ(broken_rule([](CompiledMap& m) {
              m.person.paths[0].nodes = ids({1, 2});
            }),
            "typical path 0 does not start and end at its destinations' nodes");
  EXPECT_EQ(broken_rule([](CompiledMap& m) { m.edges[1].human_passable = false; }),
            "typical path 0: nodes 1 and 2 are not joined by a human-passable edge");
}

TEST(MapValidation, FromPartsRefusesABrokenMap) {
  CompiledMap m = three_in_a_row();
  m.cell_to_node = {0, 1};  // the grid is empty
  EXPECT_THROW(CompiledMap::from_parts(m), MapInvariantError);
  m.cell_to_node.clear();
  m.person.paths[0].weight = -1.0;
  EXPECT_THROW(CompiledMap::from_parts(m), MapInvariantError);
}

TEST(MapValidation, AModelOtherThanTheMapsIsCheckedByTheSameRules) {
  const CompiledMap m = three_in_a_row();
  PersonModel uniform = m.person;
  EXPECT_NO_THROW(validate_person_model(m, uniform));
  uniform.transition = {{0.5, 0.5}};
  EXPECT_THROW(validate_person_model(m, uniform), MapInvariantError);
}

}  // namespace
}  // namespace foresight::test
