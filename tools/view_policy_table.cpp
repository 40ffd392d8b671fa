#include "view_policy_table.hpp"

#include <memory>
#include <stdexcept>

#include "foresight/runtime/follow/follow_actions.hpp"
#include "foresight/runtime/follow/follow_heuristic.hpp"
#include "foresight/runtime/follow/follow_policy.hpp"
#include "foresight/runtime/follow/follow_variant.hpp"

namespace foresight::cli {
namespace {

std::uint8_t code_of(const follow::FollowActionSpace& space, NodeId robot, const follow::FollowAction& a) {
  const int index = space.index_of(robot, a);
  if (index < 0 || index > 255) throw std::logic_error("a follow action outside the robot node's action set");
  return static_cast<std::uint8_t>(index);
}

}  // namespace

render::ViewPolicy view_policy_table(const CompiledMap& map, const QTableFile& file, const std::string& name) {
  const std::size_t n = map.node_count();
  if (n > kMaxPolicyViewNodes)
    throw std::invalid_argument("the map has " + std::to_string(n) + " nodes; the policy view takes at most " +
                                std::to_string(kMaxPolicyViewNodes));
  const follow::FollowActionSpace space(map);
  const follow::FollowVariant variant = follow::FollowVariant::from_manifest(file.manifest);
  render::ViewPolicy view;
  view.name = name;
  view.variant = variant.name;
  for (std::size_t r = 0; r < n; ++r) {
    std::vector<NodeId> targets;
    for (const Neighbor& nb : space.moves(NodeId(static_cast<std::int32_t>(r)))) targets.push_back(nb.node);
    view.moves.push_back(std::move(targets));
  }
  for (const Destination& d : map.destinations) {
    const QTable* table = file.find(d.name);
    if (table == nullptr && !variant.heuristic_only) continue;
    const std::unique_ptr<follow::FollowPolicy> policy =
        variant.heuristic_only ? std::make_unique<follow::LearnedFollowPolicy>(space, variant)
                               : follow::make_follow_policy(follow::FollowMethod::kLearned, space, table, variant,
                                                            follow::find_visits_table(file, d.name));
    render::ViewPolicyTable t;
    t.start = d.name;
    t.learned.resize(n * n);
    t.rule.resize(n * n);
    for (std::size_t r = 0; r < n; ++r) {
      const NodeId robot(static_cast<std::int32_t>(r));
      for (std::size_t p = 0; p < n; ++p) {
        const NodeId predicted(static_cast<std::int32_t>(p));
        follow::FollowContext c;
        c.step = 1;
        c.robot_node = robot;
        c.robot_position = map.nodes[r].position;
        c.person_visible = false;
        c.last_seen_node = predicted;
        c.prediction.node = predicted;
        c.unseen_steps = 1;
        t.learned[r * n + p] = code_of(space, robot, policy->decide(c));
        t.rule[r * n + p] = code_of(space, robot, follow::follow_heuristic_step(space, c, variant));
      }
    }
    view.tables.push_back(std::move(t));
  }
  return view;
}

}  // namespace foresight::cli
