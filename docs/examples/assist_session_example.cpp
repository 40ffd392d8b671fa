// How a robot's code finds a person, follows them and finds them again with
// foresight::assist::AssistSession (docs/assist.md). Copy the loop in
// main(): once per step, report the pose and the person detector's verdict,
// get back what to do (move along a path, turn 360°, wait) and in which mode.
//
//   foresight compile data/find1/scenario.yaml -o find1.fsm
//   foresight follow-train data/find1/scenario.yaml -o find1.fsq
//   assist_session_example find1.fsm find1.fsq [--seed N] [--minutes M]
//
// A real robot has localisation, a person detector and a navigation stack.
// Here the world simulator (sim::World) plays the building and the person,
// and drive_toward() plays the navigation stack: the parts marked
// "simulation" are what you replace. Exit code 0 after the run, 2 for bad
// arguments or unreadable files.
#include <cstdint>
#include <cstdio>
#include <exception>
#include <string>

#include "foresight/runtime/assist/assist_session.hpp"
#include "foresight/runtime/assist/assist_simulation.hpp"  // keep_visiting (simulation only)
#include "foresight/runtime/core/artifact.hpp"
#include "foresight/runtime/search/search_episode.hpp"  // episode_world_options (simulation only)
#include "foresight/runtime/sim/world.hpp"              // simulation only

namespace {

using namespace foresight;

int usage(const char* problem) {
  if (problem) std::fprintf(stderr, "assist_session_example: %s\n", problem);
  std::fprintf(problem ? stderr : stdout,
               "usage: assist_session_example COMPILED_MAP Q_TABLES [--seed N] [--minutes M]\n");
  return problem ? 2 : 0;
}

int run(const std::string& map_path, const std::string& tables_path, std::uint64_t seed, double minutes) {
  // 1. Load the compiled map and the Q-tables once, and start a session.
  //    (keep_visiting: the simulated person walks on for the whole run.)
  const CompiledMap map = assist::keep_visiting(load_artifact(map_path));
  assist::AssistSession session = assist::AssistSession::create(map, load_q_tables(tables_path));
  const double dt_s = session.step_seconds();

  // Simulation: the building, the person and the robot's start.
  const sim::WorldOptions world_options = search::episode_world_options(map, session.hmm(), seed);
  sim::World world(map, map.person, seed, world_options);
  RobotPose pose = *world_options.robot_start;

  // 2. The robot's loop, once per step.
  bool rotating = false;
  int seen_steps = 0, steps = 0;
  SessionMode mode = SessionMode::kSearching;
  while (world.time_s() < minutes * 60.0) {
    Observation observation;
    observation.pose = pose;                   // localisation
    observation.elapsed_s = world.time_s();    // the robot's clock since the start
    observation.rotated_last_step = rotating;  // how the last step was spent
    const sim::ViewMode view = rotating ? sim::ViewMode::kFullRotation : sim::ViewMode::kCone;
    if (world.sees_person(pose, view)) observation.person = world.person().position();  // simulation: the detector
    const Decision decision = session.step(observation);
    if (decision.mode != mode) {
      std::printf("%7.1f s  %-9s -> %s\n", world.time_s(), to_string(mode), to_string(decision.mode));
      mode = decision.mode;
    }
    seen_steps += observation.person ? 1 : 0;
    ++steps;
    // 3. Act: hand decision.path to the navigation stack, or turn in place.
    rotating = decision.kind == DecisionKind::kObserve;
    if (decision.kind == DecisionKind::kMove)
      pose = search::drive_toward(pose, decision, map.parameters.robot.speed_mps * dt_s);  // simulation
    world.step();  // simulation: the person and the obstacles move on
  }
  std::printf("with the person %.1f %% of %d steps, %zu mode changes\n", 100.0 * seen_steps / steps, steps,
              session.mode_changes().size());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::string map_path, tables_path;
  std::uint64_t seed = 1;
  double minutes = 20.0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") return usage(nullptr);
    if ((a == "--seed" || a == "--minutes") && i + 1 < argc) {
      try {
        if (a == "--seed")
          seed = std::stoull(argv[++i]);
        else
          minutes = std::stod(argv[++i]);
      } catch (const std::exception&) {
        return usage("--seed and --minutes take numbers");
      }
      if (!(minutes > 0.0)) return usage("--minutes must be > 0");
    } else if (map_path.empty()) {
      map_path = a;
    } else if (tables_path.empty()) {
      tables_path = a;
    } else {
      return usage(("unexpected argument '" + a + "'").c_str());
    }
  }
  if (tables_path.empty()) return usage("a compiled map and Q-tables are required");
  try {
    return run(map_path, tables_path, seed, minutes);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "assist_session_example: %s\n", e.what());
    return 2;
  }
}
