#include "foresight/render/view_episode.hpp"

#include <stdexcept>

namespace foresight::render {

const char* to_string(ViewEpisodeKind kind) {
  switch (kind) {
    case ViewEpisodeKind::kFollow:
      return "follow";
    case ViewEpisodeKind::kAssist:
      return "assist";
    case ViewEpisodeKind::kSearch:
      return "search";
  }
  return "?";
}

const char* to_string(ViewEventKind kind) {
  switch (kind) {
    case ViewEventKind::kSeen:
      return "seen";
    case ViewEventKind::kLost:
      return "lost";
    case ViewEventKind::kHandoff:
      return "handoff";
    case ViewEventKind::kFound:
      return "found";
    case ViewEventKind::kDecision:
      return "decision";
  }
  return "?";
}

void check_view_episode(const ViewEpisode& e, std::size_t node_count) {
  const auto node_ok = [&](NodeId n) { return !n.valid() || n.index() < node_count; };
  if (e.steps.empty()) throw std::invalid_argument("the episode has no step");
  for (std::size_t i = 0; i < e.steps.size(); ++i) {
    const ViewStep& s = e.steps[i];
    const std::string where = "step " + std::to_string(i) + ": ";
    if (!node_ok(s.robot_node) || !node_ok(s.goal))
      throw std::invalid_argument(where + "node id out of range for a map of " + std::to_string(node_count) + " nodes");
    if (s.belief < -1 || s.belief >= static_cast<std::int32_t>(e.beliefs.size()))
      throw std::invalid_argument(where + "belief index out of range");
  }
  for (std::size_t b = 0; b < e.beliefs.size(); ++b) {
    if (e.beliefs[b].node_weight.size() != node_count)
      throw std::invalid_argument("belief " + std::to_string(b) + " has " +
                                  std::to_string(e.beliefs[b].node_weight.size()) + " weights, the map " +
                                  std::to_string(node_count) + " nodes");
  }
  if (e.particles_step >= static_cast<std::int64_t>(e.steps.size()))
    throw std::invalid_argument("particles at step " + std::to_string(e.particles_step) + " of " +
                                std::to_string(e.steps.size()));
  for (const ViewEvent& ev : e.events) {
    if (ev.step >= e.steps.size())
      throw std::invalid_argument("event at step " + std::to_string(ev.step) + " out of range");
    if (!node_ok(ev.target)) throw std::invalid_argument("event target out of range");
  }
}

}  // namespace foresight::render
