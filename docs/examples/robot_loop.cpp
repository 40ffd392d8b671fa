// The robot loop of docs/api.md as a program (the part between the
// [robot-loop] marks is the page's snippet, checked by ctest): a search
// session on a compiled map, a stand-in world in which a person waits at a
// destination, and a robot that drives each decision's path until it sees
// them. A real robot replaces the lines marked "stand-in" with its
// localisation, its detector and its navigation stack.
//
// usage: robot_loop MAP.fsm
#include <cstdio>
#include <exception>

#include "foresight/runtime/core/grid_line_of_sight.hpp"
#include "foresight/runtime/search/search_session.hpp"

int main(int argc, char** argv) {
  if (argc != 2 || argv[1][0] == '-') {
    std::fprintf(argc == 2 ? stdout : stderr, "usage: robot_loop MAP.fsm\n");
    return argc == 2 ? 0 : 2;
  }
  try {
    // [robot-loop]
    using namespace foresight;
    search::SearchSessionOptions options;
    options.selector = search::SelectorKind::kLimited;
    options.max_duration_s = 1800.0;  // then give up, with GiveUpReason::kTimeLimit
    search::SearchSession session = search::SearchSession::load(argv[1], options);  // ArtifactError, SessionError
    const CompiledMap& map = session.map();
    const Point2 person = map.nodes[map.destinations.back().node.index()].position;  // stand-in: waits there
    const Point2 start = map.nodes[map.destinations.front().node.index()].position;  // stand-in: the robot's dock
    RobotPose pose{start.x_m, start.y_m, 0.0};
    const double dt_s = session.step_seconds();  // call step() once per step
    bool rotated = false;
    for (int k = 0;; ++k) {
      Observation o;
      o.pose = pose;  // map frame
      o.elapsed_s = k * dt_s;
      o.rotated_last_step = rotated;
      if (distance_m(pose.position(), person) <= map.parameters.robot.range_m &&
          grid_line_of_sight(map.grid, pose.position(), person))
        o.person = person;  // stand-in detector: in range, in line of sight
      const Decision d = session.step(o);
      if (d.finished) {  // found the person, or gave up (d.reason says why)
        const bool found = d.reason == GiveUpReason::kNone;
        std::printf("%s after %.1f s\n", found ? "found the person" : to_string(d.reason), o.elapsed_s);
        break;
      }
      rotated = d.kind == DecisionKind::kObserve;  // turn in place for this step
      // Stand-in navigation stack: d.path runs from the robot's position along the graph's free-space paths.
      pose = search::drive_toward(pose, d, map.parameters.robot.speed_mps * dt_s);
    }
    // [robot-loop]
  } catch (const std::exception& e) {
    std::fprintf(stderr, "robot_loop: %s\n", e.what());
    return 2;
  }
  return 0;
}
