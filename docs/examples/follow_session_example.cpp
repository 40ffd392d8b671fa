// Foresighted following on the robot (docs/following.md): load the compiled
// map and the Q-tables once, start when the person sets off, then call
// FollowSession::update once per update period with the robot pose and the
// person detection (or none) and hand the returned goal to the robot's own
// navigation stack.
//
// This example closes the loop in a tiny simulation instead of a robot: the
// person walks straight from the start destination to the map's node
// nearest the other end, the robot "drives" to each returned goal within one
// period, and the detector sees the person when they are within 10 m.
//
//   follow_session_example follow.fsm follow.fsq --start office [--steps 80]
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <string>

#include "foresight/runtime/follow/follow_session.hpp"

int main(int argc, char** argv) {
  if (argc >= 2 && std::string(argv[1]) == "--help") {
    std::cout << "usage: follow_session_example COMPILED.fsm POLICY.fsq --start DESTINATION [--steps N]\n";
    return 0;
  }
  if (argc < 5 || std::string(argv[3]) != "--start") {
    std::cerr << "usage: follow_session_example COMPILED.fsm POLICY.fsq --start DESTINATION [--steps N]\n";
    return 2;
  }
  const int steps = argc >= 7 ? std::atoi(argv[6]) : 80;
  try {
    foresight::follow::FollowSession session = foresight::follow::FollowSession::load(argv[1], argv[2]);
    session.start(argv[4]);
    const foresight::CompiledMap& map = session.map();
    // Where the person starts and where they walk to (the farthest destination).
    foresight::Point2 person{}, goal{};
    double farthest = -1.0;
    for (const foresight::Destination& d : map.destinations) {
      const foresight::Point2 p = map.nodes[d.node.index()].position;
      if (d.name == argv[4]) person = p;
    }
    for (const foresight::Destination& d : map.destinations) {
      const foresight::Point2 p = map.nodes[d.node.index()].position;
      if (foresight::distance_m(p, person) > farthest) {
        farthest = foresight::distance_m(p, person);
        goal = p;
      }
    }
    foresight::sim::RobotPose robot{person.x_m, person.y_m, 0.0};
    bool rotating = false;
    int moves = 0, observations = 0;
    foresight::NodeId predicted;
    for (int k = 0; k < steps; ++k) {
      // The person takes a 1.2 m step toward the goal along free cells (stops at walls).
      const double d = foresight::distance_m(person, goal);
      if (d > 0.1) {
        const foresight::Point2 next{person.x_m + (goal.x_m - person.x_m) * std::min(1.0, 1.2 / d),
                                     person.y_m + (goal.y_m - person.y_m) * std::min(1.0, 1.2 / d)};
        if (map.node_at(next.x_m, next.y_m).valid()) person = next;
      }
      // Report the step: pose, time, the detection if any, whether the robot turned.
      foresight::Observation observation;
      observation.pose = robot;
      observation.elapsed_s = k * session.step_seconds();
      observation.rotated_last_step = rotating;
      if (foresight::distance_m(person, robot.position()) < 10.0) observation.person = person;
      const foresight::Decision decision = session.step(observation);
      rotating = decision.kind == foresight::DecisionKind::kObserve;
      predicted = decision.prediction.node;
      observations += rotating ? 1 : 0;
      if (decision.kind == foresight::DecisionKind::kMove) {
        // A navigation stack would follow decision.path (from the robot        // path) to decision.target_position;
        // here the robot just gets there.
        robot.heading_rad =
            std::atan2(decision.target_position.y_m - robot.y_m, decision.target_position.x_m - robot.x_m);
        robot.x_m = decision.target_position.x_m;
        robot.y_m = decision.target_position.y_m;
        ++moves;
      }
    }
    std::cout << "followed for " << steps << " steps: " << moves << " moves, " << observations
              << " observation steps, robot at node " << map.node_at(robot.x_m, robot.y_m).value
              << ", predicted person node " << predicted.value << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "follow_session_example: " << e.what() << "\n";
    return 2;
  }
}
