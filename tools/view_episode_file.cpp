#include "view_episode_file.hpp"

#include <algorithm>
#include <optional>

#include "assist_episode_file.hpp"
#include "follow_episode_file.hpp"
#include "foresight/render/follow_overlay.hpp"
#include "foresight/runtime/core/decision.hpp"
#include "foresight/runtime/core/input_error.hpp"
#include "json_file.hpp"
#include "search_episode_file.hpp"

namespace foresight::cli {
namespace {

// Seen, lost (where last seen) and found again, on the walk's own steps.
void add_sight_events(render::ViewEpisode& v) {
  std::vector<Point2> person;
  std::vector<bool> visible;
  for (const render::ViewStep& s : v.steps) {
    person.push_back(s.person);
    visible.push_back(s.person_visible);
  }
  for (const render::SightChange& c : render::sight_changes(person, visible)) {
    v.events.push_back({c.step, c.lost ? render::ViewEventKind::kLost : render::ViewEventKind::kSeen, c.at,
                        c.lost    ? "person lost (last seen here)"
                        : c.first ? "person first seen"
                                  : "person seen again",
                        NodeId()});
  }
}

void sort_events(render::ViewEpisode& v) {
  std::stable_sort(v.events.begin(), v.events.end(),
                   [](const render::ViewEvent& a, const render::ViewEvent& b) { return a.step < b.step; });
}

render::ViewEpisode from_follow(const CompiledMap& map, const FollowEpisodeFile& f) {
  render::ViewEpisode v;
  v.kind = render::ViewEpisodeKind::kFollow;
  v.title = f.method + " following, run " + std::to_string(f.run) + ": " + f.trajectory + " (" + f.from + " -> " +
            f.to + "), " + (f.met ? "met" : "not met");
  v.belief_label = "particle filter's weight per node at the last decision";
  v.goal_label = "predicted node (3 steps ahead)";
  v.start = f.from;
  const double dt = step_seconds(map.parameters);
  std::size_t next_belief = 0;
  for (std::size_t i = 0; i < f.steps.size(); ++i) {
    const follow::FollowStepRecord& r = f.steps[i];
    render::ViewStep s;
    s.time_s = static_cast<double>(r.step) * dt;
    s.robot = r.robot;
    s.person = r.person;
    s.person_visible = r.person_visible;
    s.rotating = r.rotating;
    s.mode = "following";
    s.action = follow::to_string(r.action);
    s.robot_node = r.robot_node;
    s.goal = r.predicted_node;
    // The belief of the latest decision at or before this step; one is recorded at every decision.
    bool decided = false;
    while (next_belief < f.beliefs.size() && f.beliefs[next_belief].step <= r.step) {
      decided = decided || f.beliefs[next_belief].step == r.step;
      ++next_belief;
    }
    s.belief = static_cast<std::int32_t>(next_belief) - 1;
    v.steps.push_back(s);
    if (decided && i + 1 < f.steps.size()) {
      const NodeId next = r.action == follow::FollowActionKind::kMove ? f.steps[i + 1].robot_node : NodeId();
      v.events.push_back({i, render::ViewEventKind::kDecision, r.robot.position(),
                          std::string(follow::to_string(r.action)) +
                              (next.valid() ? " to node " + std::to_string(next.value) : std::string()),
                          next});
    }
  }
  for (const render::ViewBelief& b : f.beliefs) v.beliefs.push_back(b);
  v.particles = f.particles;
  for (std::size_t i = 0; i < f.steps.size(); ++i)
    if (f.steps[i].step == f.particles_step) v.particles_step = static_cast<std::int64_t>(i);
  if (v.particles_step < 0) v.particles.clear();
  add_sight_events(v);
  sort_events(v);
  return v;
}

render::ViewEpisode from_assist(const render::AssistEpisode& e) {
  render::ViewEpisode v;
  v.kind = render::ViewEpisodeKind::kAssist;
  v.title = e.environment + ": " + e.method + ", run " + std::to_string(e.run) + " (find, follow, find again)";
  v.belief_label = "belief handed over at the last change of mode";
  v.goal_label = "";
  std::size_t next = 0;
  for (std::size_t i = 0; i < e.steps.size(); ++i) {
    const assist::AssistStepRecord& r = e.steps[i];
    render::ViewStep s;
    s.time_s = r.time_s;
    s.robot = r.robot;
    s.person = r.person;
    s.person_visible = r.person_visible;
    s.rotating = r.kind == DecisionKind::kObserve;
    s.mode = to_string(r.mode);
    s.action = to_string(r.kind);
    while (next < e.snapshots.size() && e.snapshots[next].time_s <= r.time_s + 1e-9) {
      const assist::AssistSnapshot& h = e.snapshots[next];
      v.beliefs.push_back(
          {static_cast<std::int64_t>(i), std::vector<float>(h.node_weight.begin(), h.node_weight.end())});
      v.events.push_back({i, render::ViewEventKind::kHandoff, h.robot.position(),
                          std::string("hand-off to ") + to_string(h.to), NodeId()});
      ++next;
    }
    s.belief = static_cast<std::int32_t>(v.beliefs.size()) - 1;
    v.steps.push_back(s);
    if (i > 0 && (r.kind != e.steps[i - 1].kind || r.mode != e.steps[i - 1].mode))
      v.events.push_back({i, render::ViewEventKind::kDecision, r.robot.position(),
                          std::string(to_string(r.mode)) + ": " + to_string(r.kind), NodeId()});
  }
  add_sight_events(v);
  sort_events(v);
  return v;
}

render::ViewEpisode from_search(const SearchEpisodeFile& f) {
  render::ViewEpisode v;
  v.kind = render::ViewEpisodeKind::kSearch;
  v.title = f.environment + ": " + f.method + " search, episode " + std::to_string(f.run) + " of seed " +
            std::to_string(f.seed) + ", " + (f.found ? "found" : "not found") + " after " +
            std::to_string(static_cast<long long>(f.search_time_s)) + " s";
  v.belief_label = "HMM belief after the step's update";
  v.goal_label = "selected search location";
  for (std::size_t i = 0; i < f.steps.size(); ++i) {
    const search::EpisodeStep& r = f.steps[i];
    render::ViewStep s;
    s.time_s = r.time_s;
    s.robot = {r.robot.x_m, r.robot.y_m, r.robot_heading_rad};
    s.person = r.person;
    s.rotating = r.rotating;
    s.mode = "searching";
    s.action = r.rotating ? "observe" : "move";
    s.goal = r.goal;
    s.belief = static_cast<std::int32_t>(i);
    v.beliefs.push_back(
        {static_cast<std::int64_t>(i), std::vector<float>(r.belief.data(), r.belief.data() + r.belief.size())});
    if (r.goal.valid() && (i == 0 || r.goal != f.steps[i - 1].goal))
      v.events.push_back(
          {i, render::ViewEventKind::kDecision, r.robot, "goal node " + std::to_string(r.goal.value), r.goal});
    v.steps.push_back(s);
  }
  if (f.found) {
    v.steps.back().person_visible = true;
    v.events.push_back(
        {v.steps.size() - 1, render::ViewEventKind::kFound, f.steps.back().person, "person found", NodeId()});
  }
  return v;
}

}  // namespace

render::ViewEpisode read_view_episode(const CompiledMap& map, std::uint32_t map_checksum, const std::string& path) {
  // Which map it ran on first: an episode of another map fails there, not on its first misfit.
  std::string format;
  {
    const nlohmann::ordered_json j = read_json_file(path);
    format = optional_string(j, "format", "", path, "format");
    const char* writer = format == "foresight-follow-episode"   ? "follow-bench --episode-json"
                         : format == "foresight-assist-episode" ? "assist-bench --episode-json"
                         : format == "foresight-search-episode" ? "find-bench --episode-json"
                                                                : nullptr;
    if (writer == nullptr)
      throw InputError(
          path, "format",
          "not an episode of follow-bench, assist-bench or find-bench --episode-json (\"" + format + "\")");
    check_recorded_map(path, optional_checksum(j, "artifact_crc32", path), map_checksum, writer);
  }
  render::ViewEpisode v;
  if (format == "foresight-follow-episode") {
    const FollowEpisodeFile f = read_follow_episode(map, path);
    if (f.beliefs.empty())
      throw InputError(path, "beliefs",
                       "missing (a version 1 episode; write it again with follow-bench --episode-json)");
    v = from_follow(map, f);
  } else if (format == "foresight-assist-episode") {
    v = from_assist(read_assist_episode(map, path));
  } else {
    v = from_search(read_search_episode(map, path));
  }
  try {
    render::check_view_episode(v, map.node_count());
  } catch (const std::invalid_argument& e) {
    throw InputError(path, "steps", e.what());
  }
  return v;
}

}  // namespace foresight::cli
