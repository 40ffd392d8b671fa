// Which detection range a RobotLoop should assume by default
// (robot/detection_range.hpp, docs/ros.md "The detection range"): runs the
// loop at 10 Hz with the stand-in robot of robot/loop_simulation.hpp against
// a person standing at each destination, from seeded robot starts, for every
// pair of (assumed range, the detector's real range), and prints one JSON
// object: found episodes and search times per pair. Needs no ROS; run by
// scripts/calibrate-detection-range.sh on the calibration maps.
//
// usage: detection_range_calibration <compiled.fsm> <assumed,...> <detector,...> <starts> <limit_s> <seed>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "foresight/runtime/core/artifact.hpp"
#include "foresight/runtime/robot/loop_simulation.hpp"
#include "foresight/runtime/robot/robot_loop.hpp"
#include "foresight/runtime/search/search_episode.hpp"
#include "foresight/runtime/sim/rng.hpp"

namespace {

std::vector<double> numbers(const std::string& list) {
  std::vector<double> out;
  std::stringstream in(list);
  for (std::string item; std::getline(in, item, ',');) out.push_back(std::stod(item));
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace foresight;
  if (argc != 7) {
    std::fprintf(stderr, "usage: %s <compiled.fsm> <assumed,...> <detector,...> <starts> <limit_s> <seed>\n", argv[0]);
    return 2;
  }
  try {
    const CompiledMap map = load_artifact(argv[1]);
    const std::vector<double> assumed = numbers(argv[2]), detectors = numbers(argv[3]);
    const int starts = std::atoi(argv[4]);
    const double limit_s = std::stod(argv[5]);
    const auto seed = static_cast<std::uint64_t>(std::stoull(argv[6]));
    std::printf("{\"artifact\": \"%s\", \"nodes\": %zu, \"limit_s\": %.1f, \"episodes_per_pair\": %zu, \"pairs\": [",
                argv[1], map.node_count(), limit_s, map.destinations.size() * static_cast<std::size_t>(starts));
    bool first = true;
    for (double assumed_m : assumed) {
      for (double detector_m : detectors) {
        int found = 0, episodes = 0;
        double found_s = 0.0, worst_s = 0.0;
        robot::SimulatedRobotOptions sim;
        sim.detect_m = detector_m;
        robot::RobotLoopOptions options;
        options.detection_range_m = assumed_m;
        options.max_duration_s = limit_s;
        robot::RobotLoop loop = robot::RobotLoop::create(map, options);
        for (const Destination& d : map.destinations) {
          for (int k = 0; k < starts; ++k) {
            loop.reset();
            const RobotPose start =
                search::episode_robot_start(map, sim::episode_seed(seed, static_cast<std::uint64_t>(k)));
            const robot::LoopEpisodeResult r =
                robot::run_loop_episode(loop, start, map.nodes[d.node.index()].position, limit_s + 1.0, sim);
            ++episodes;
            if (r.found) {
              ++found;
              found_s += r.elapsed_s;
              worst_s = std::max(worst_s, r.elapsed_s);
            }
          }
        }
        std::printf(
            "%s{\"assumed_m\": %.2f, \"detector_m\": %.2f, \"episodes\": %d, \"found\": %d, "
            "\"mean_found_s\": %.2f, \"worst_found_s\": %.2f}",
            first ? "" : ", ", assumed_m, detector_m, episodes, found, found ? found_s / found : 0.0, worst_s);
        std::fflush(stdout);
        std::fprintf(stderr, "detection_range_calibration: assumed %.1f m, detector %.1f m: %d/%d found\n", assumed_m,
                     detector_m, found, episodes);
        first = false;
      }
    }
    std::printf("]}\n");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "detection_range_calibration: %s\n", e.what());
    return 2;
  }
  return 0;
}
