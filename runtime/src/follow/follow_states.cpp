#include "foresight/runtime/follow/follow_states.hpp"

namespace foresight::follow {

FollowStates::FollowStates(const FollowActionSpace& space, bool seen_in_state)
    : space_(&space), seen_in_state_(seen_in_state), per_view_(space.state_count()) {}

std::vector<int> FollowStates::action_counts() const {
  std::vector<int> counts(static_cast<std::size_t>(count()));
  for (int s = 0; s < count(); ++s) counts[static_cast<std::size_t>(s)] = action_count(s);
  return counts;
}

}  // namespace foresight::follow
