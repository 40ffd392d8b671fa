#include "foresight/planning/learning/known_learning.hpp"

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include "foresight/runtime/known/grid_routes.hpp"

namespace foresight {

int sample_robot_start(const KnownWorld& world, Point2 person_start, double radius_m, sim::Rng& rng) {
  std::vector<int> near;
  int nearest = -1;
  double nearest_d = std::numeric_limits<double>::infinity();
  for (int c = 0; c < world.robot_grid.cell_count(); ++c) {
    if (!world.robot_grid.passable(c)) continue;
    const Point2 p = world.robot_grid.centre(c);
    const double d = std::hypot(p.x_m - person_start.x_m, p.y_m - person_start.y_m);
    if (d <= radius_m + 1e-9) near.push_back(c);
    if (d < nearest_d) {
      nearest_d = d;
      nearest = c;
    }
  }
  if (near.empty()) return nearest;
  return near[static_cast<std::size_t>(rng.uniform_int(0, static_cast<std::int64_t>(near.size()) - 1))];
}

bool known_episode_done(const KnownWorld& world, const PersonTimeline& person, int t, int robot_cell,
                        const KnownTaskOptions& task) {
  if (t < person.arrival_step) return false;
  const Point2 r = world.robot_grid.centre(robot_cell);
  return std::hypot(r.x_m - person.destination_position.x_m, r.y_m - person.destination_position.y_m) <
         task.success_radius_m;
}

double known_step_reward(const KnownWorld& world, const PersonTimeline& person, int t, int robot_cell,
                         double robot_travelled_m) {
  const std::size_t k = person.clamp(t);
  const int target = world.robot_proxy(person.predicted_cell[k]);
  return -world.robot_distances.at(robot_cell, target) + (person.travelled_m[k] - robot_travelled_m);
}

double known_direct_distance_m(const KnownWorld& world, const PersonTimeline& person, int robot_cell,
                               const KnownTaskOptions& task, int limit_steps) {
  double travelled_m = 0.0;
  for (int t = 0; t < limit_steps; ++t) {
    const int target = world.robot_proxy(person.cell[person.clamp(t)]);
    const int action = known::shortest_path_action(world.robot_grid, world.robot_distances, robot_cell, target);
    const int next = world.robot_grid.move(robot_cell, action);
    if (next >= 0) {
      travelled_m += world.robot_grid.action_length_m(action);
      robot_cell = next;
    }
    if (known_episode_done(world, person, t + 1, robot_cell, task)) return travelled_m;
  }
  return std::numeric_limits<double>::infinity();
}

KnownFollowingEnvironment::KnownFollowingEnvironment(const KnownWorld& world, std::vector<PersonTimeline> timelines,
                                                     KnownTaskOptions task, int limit_steps)
    : world_(&world),
      timelines_(std::move(timelines)),
      task_(task),
      states_(world.robot_grid),
      limit_steps_(limit_steps) {
  if (timelines_.empty()) throw std::invalid_argument("known learning: no training trajectories for this start");
}

int KnownFollowingEnvironment::state() const {
  const std::size_t k = person_->clamp(t_);
  return states_.encode_cells(world_->robot_grid, robot_, person_->cell[k], person_->predicted_cell[k]);
}

int KnownFollowingEnvironment::reset(sim::Rng& rng) {
  person_ = &timelines_[static_cast<std::size_t>(rng.uniform_int(0, static_cast<std::int64_t>(timelines_.size()) - 1))];
  t_ = 0;
  robot_travelled_m_ = 0.0;
  robot_ = sample_robot_start(*world_, person_->position.front(), task_.robot_start_radius_m, rng);
  direct_m_ = task_.r_max_needs_shorter_path ? known_direct_distance_m(*world_, *person_, robot_, task_, limit_steps_)
                                             : std::numeric_limits<double>::infinity();
  return state();
}

SarsaStep KnownFollowingEnvironment::step(int, int action, sim::Rng&) {
  const int next = world_->robot_grid.move(robot_, action);
  if (next >= 0) {
    robot_travelled_m_ += world_->robot_grid.action_length_m(action);
    robot_ = next;
  }
  ++t_;
  SarsaStep s;
  if (known_episode_done(*world_, *person_, t_, robot_, task_)) {
    s.terminal = true;
    // Met by a path no shorter than direct following's: the episode ends
    // with the step's own reward, as in chapter 5 (follow_training.hpp).
    s.reward = robot_travelled_m_ < direct_m_ ? task_.r_max
                                              : known_step_reward(*world_, *person_, t_, robot_, robot_travelled_m_);
    return s;
  }
  s.reward = known_step_reward(*world_, *person_, t_, robot_, robot_travelled_m_);
  s.next_state = state();
  return s;
}

std::vector<KnownTable> train_known_tables(const KnownWorld& world, const KnownPredictor& predictor,
                                           const std::vector<KnownTrajectory>& training,
                                           const KnownLearningOptions& options, std::uint64_t seed, int threads,
                                           ProgressSink& progress) {
  std::vector<SarsaProblem> problems;
  for (const int start : world.starts) {
    auto timelines = std::make_shared<std::vector<PersonTimeline>>();
    for (const KnownTrajectory& t : training) {
      if (t.from == start) {
        timelines->push_back(make_person_timeline(world, predictor, t, options.sarsa.max_steps_per_episode));
      }
    }
    SarsaProblem p;
    p.name = world.spec.locations[static_cast<std::size_t>(start)].name;
    p.options = options.sarsa;
    p.options.seed = sim::derive_seed(seed, static_cast<std::uint64_t>(start));
    const KnownTaskOptions task = options.task;
    const int limit = options.sarsa.max_steps_per_episode;
    p.make_environment = [&world, timelines, task, limit]() -> std::unique_ptr<SarsaEnvironment> {
      return std::make_unique<KnownFollowingEnvironment>(world, *timelines, task, limit);
    };
    problems.push_back(std::move(p));
  }
  std::vector<SarsaResult> results = train_many(problems, threads, progress);
  std::vector<KnownTable> tables;
  for (std::size_t i = 0; i < results.size(); ++i) tables.push_back({world.starts[i], std::move(results[i])});
  return tables;
}

}  // namespace foresight
