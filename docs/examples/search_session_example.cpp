// How a robot's code finds a person with foresight::search::SearchSession
// (docs/finding.md). Copy the loop in main(): once per step, report the pose
// and the person detector's verdict, get back where to drive next (a graph
// node and its position in metres) and whether to do a 360° observation.
//
//   foresight compile data/find1/scenario.yaml -o find1.fsm
//   search_session_example find1.fsm [--method full|limited|one-step|greedy]
//                                    [--seed N] [--max-time SECONDS]
//
// A real robot has localisation, a person detector and a navigation stack.
// Here the world simulator (sim::World) plays the building and the person,
// and drive_toward() plays the navigation stack: the parts marked
// "simulation" are what you replace. Exit code 0 when the person is found,
// 1 when not within --max-time, 2 for bad arguments or an unreadable map.
#include <cstdint>
#include <cstdio>
#include <exception>
#include <string>

#include "foresight/runtime/core/artifact.hpp"
#include "foresight/runtime/search/search_episode.hpp"  // episode_world_options (simulation only)
#include "foresight/runtime/search/search_session.hpp"
#include "foresight/runtime/sim/world.hpp"  // simulation only

namespace {

using namespace foresight;
using namespace foresight::search;

int usage(const char* problem) {
  if (problem) std::fprintf(stderr, "search_session_example: %s\n", problem);
  std::fprintf(problem ? stderr : stdout,
               "usage: search_session_example COMPILED_MAP [--method full|limited|one-step|greedy] "
               "[--seed N] [--max-time SECONDS]\n");
  return problem ? 2 : 0;
}

// One search; returns the exit code. Throws ArtifactError for an unreadable
// map and SessionError for a map the session cannot use.
int run_search(const std::string& map_path, SelectorKind method, std::uint64_t seed, double max_time_s) {
  // 1. Load the compiled map (milliseconds) and start a search.
  const CompiledMap map = load_artifact(map_path);
  SearchSessionOptions options;
  options.selector = method;
  options.switch_to_greedy_after_s = 300.0;  // calibrate per environment (docs/finding.md)
  SearchSession session = SearchSession::create(map, options);
  const double dt_s = session.step_seconds();
  std::printf("%s search on %s: %zu nodes, one step = %.2f s, a rotation = %d steps\n", to_string(method),
              map_path.c_str(), map.node_count(), dt_s, session.rotation_steps());

  // Simulation: the building, the person and the robot's start.
  const sim::WorldOptions world_options = episode_world_options(map, session.hmm(), seed);
  sim::World world(map, map.person, seed, world_options);
  RobotPose pose = *world_options.robot_start;

  // 2. The robot's loop, once per step.
  Decision decision;
  while (world.time_s() <= max_time_s) {
    // Sense: localisation and the person detector. `rotated_last_step` says
    // how the last step was spent (the view it had: a 360° turn or the camera cone).
    Observation observation;
    observation.pose = pose;
    observation.elapsed_s = world.time_s();
    observation.rotated_last_step = decision.rotating();
    const sim::ViewMode view = observation.rotated_last_step ? sim::ViewMode::kFullRotation : sim::ViewMode::kCone;
    if (world.sees_person(pose, view)) observation.person = world.person().position();  // simulation

    // Decide.
    decision = session.step(observation);
    if (decision.finished) {
      std::printf("t = %6.1f s: person found at (%.2f, %.2f); robot at (%.2f, %.2f)\n", world.time_s(),
                  decision.person_position->x_m, decision.person_position->y_m, pose.x_m, pose.y_m);
      return 0;
    }
    if (decision.new_plan) {
      std::printf("t = %6.1f s: search location node %d at (%.2f, %.2f), %zu route nodes ahead%s\n", world.time_s(),
                  decision.target_node.value, decision.target_position.x_m, decision.target_position.y_m,
                  decision.route.size(), decision.switched_to_greedy ? " (greedy)" : "");
    }

    // Act: hand decision.path (the way to route[stop] along the edges' paths)
    // to the navigation stack, or turn in place once when decision.rotating().
    world.step();  // simulation: the person and the obstacles move meanwhile
    if (!decision.rotating()) {
      pose = drive_toward(pose, decision, map.parameters.robot.speed_mps * dt_s);  // simulation
    }
  }
  std::printf("not found within %.0f s\n", max_time_s);
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  std::string map_path;
  SelectorKind method = SelectorKind::kFull;
  std::uint64_t seed = 1;
  double max_time_s = 600.0;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string arg = argv[i];
      const bool has_value = i + 1 < argc;
      if (arg == "--help" || arg == "-h") return usage(nullptr);
      if (arg == "--method" && has_value) {
        method = selector_from_string(argv[++i]);
      } else if (arg == "--seed" && has_value) {
        seed = std::stoull(argv[++i]);
      } else if (arg == "--max-time" && has_value) {
        max_time_s = std::stod(argv[++i]);
      } else if (!arg.empty() && arg[0] != '-' && map_path.empty()) {
        map_path = arg;
      } else {
        return usage(("unexpected argument '" + arg + "'").c_str());
      }
    }
  } catch (const std::exception& e) {  // selector_from_string, stoull, stod
    return usage(e.what());
  }
  if (map_path.empty()) return usage("no compiled map given");
  try {
    return run_search(map_path, method, seed, max_time_s);
  } catch (const std::exception& e) {  // ArtifactError, std::invalid_argument
    std::fprintf(stderr, "search_session_example: %s\n", e.what());
    return 2;
  }
}
