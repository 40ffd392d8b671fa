#include "foresight/runtime/robot/loop_simulation.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "foresight/runtime/core/grid_line_of_sight.hpp"
#include "foresight/runtime/core/math.hpp"
#include "foresight/runtime/core/polyline.hpp"

namespace foresight::robot {

RobotPose drive_one_cycle(const RobotPose& pose, const LoopOutput& out, const SimulatedRobotOptions& options) {
  RobotPose next = pose;
  if (options.turns && out.turn_rate_radps > 0.0) {
    next.heading_rad = wrap_angle_rad(next.heading_rad + out.turn_rate_radps * options.cycle_s);
  }
  if (out.path.size() < 2) return next;
  const std::vector<double> s = cumulative_lengths(out.path);
  const Point2 p = point_at(out.path, s, std::min(s.back(), options.speed_mps * options.cycle_s));
  if (distance_m(p, next.position()) > 1e-9) next.heading_rad = std::atan2(p.y_m - next.y_m, p.x_m - next.x_m);
  next.x_m = p.x_m;
  next.y_m = p.y_m;
  return next;
}

LoopEpisodeResult run_loop_episode(RobotLoop& loop, const RobotPose& start, Point2 person, double limit_s,
                                   const SimulatedRobotOptions& options, double t0_s) {
  const CompiledMap& map = loop.map();
  RobotPose pose = start;
  LoopEpisodeResult result;
  for (std::uint64_t k = 0; static_cast<double>(k) * options.cycle_s <= limit_s; ++k) {
    const double now_s = t0_s + static_cast<double>(k) * options.cycle_s;
    loop.add_pose(now_s, pose);
    std::vector<Point2> seen;
    if (distance_m(pose.position(), person) <= options.detect_m &&
        grid_line_of_sight(map.grid, pose.position(), person))
      seen.push_back(person);
    loop.add_detections(now_s, pose, seen);
    const LoopOutput out = loop.tick(now_s);
    result.cycles = k + 1;
    if (loop.state().finished) break;
    pose = drive_one_cycle(pose, out, options);
  }
  const LoopState& s = loop.state();
  result.found = s.finished && s.reason == GiveUpReason::kNone && s.found;
  result.elapsed_s = s.elapsed_s;
  result.reason = s.reason;
  return result;
}

}  // namespace foresight::robot
