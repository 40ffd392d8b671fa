#pragma once
// Seeded person trajectories for chapter 4 (dissertation 4.4.2): polylines of
// straight 25 cm segments whose orientation relative to the destination is
// drawn uniformly from [0°, 60°].
//
// Two readings of "orientation relative to the destination", with δ the
// signed angle from the straight line (segment start -> current target) to
// the segment, counter-clockwise positive (the map frame is x right, y up):
//   kLiteral (default)  δ ~ U[0°, 60°]: the text's interval taken as it
//       stands, an orientation is a signed angle and nothing mentions a
//       random side. Every segment turns left of the target line, so the
//       path is a consistent counter-clockwise arc (it still closes in on
//       the target: cos δ >= 1/2).
//   kSymmetric          |δ| ~ U[0°, 60°], turned left or right with
//       probability 1/2 each (δ in [-60°, 60°]): a zig-zag whose sideways
//       steps average out. Same random draws, in the same order, as before
//       the option existed, so earlier results reproduce.
// Every segment is collision-checked for the person's disc every 3 cm
// against the occupancy map; a colliding draw is redrawn (up to 64 times),
// and only if all 64 collide is the interval widened by 15° at both ends
// for that segment (symmetric: [-75°, 75°], [-90°, 90°], ... up to ±180°;
// literal: [-15°, 75°], [-30°, 90°], ... until it covers the full circle),
// so a person can slide along an obstacle that blocks the straight line on
// either side; widening the literal interval on one end only could leave
// a person boxed in against an obstacle on their left. When the
// destination is within one segment the last, shorter segment ends exactly
// on it.
//
// Detours (4.4.5 "with cycles", Fig. 9/10): the person first walks a full
// loop around the obstacle on the left (the non-wall obstacle with the
// smallest centre x): through the four corners of its bounding box widened
// by a margin, starting at the corner nearest to the start, clockwise or
// counter-clockwise with probability 1/2, back to the first corner, then to
// the destination; each leg uses the same random segments.
//
// Every trajectory has its own random stream, so the sets do not depend on
// their size or order: training trajectory k of class c uses
// Rng(seed).split(0).split(c).split(k), test trajectory k of class c
// Rng(seed).split(1).split(c).split(k), detour trajectory k
// Rng(seed).split(2).split(k). The person's speed is drawn from the
// scenario's range per trajectory (the time step lasts cell / robot speed).
#include <cstdint>
#include <string>
#include <vector>

#include "foresight/planning/learning/known_world.hpp"
#include "foresight/runtime/core/point2.hpp"

namespace foresight {

struct KnownTrajectory {
  int from = 0;  // location indices
  int to = 0;
  bool detour = false;
  double speed_mps = 1.0;
  std::vector<Point2> points;    // points.front() = start location, back() = destination
  double detour_length_m = 0.0;  // arc length at which the loop round the obstacle ends (0 without)
  int widened_segments = 0;      // segments drawn from the widened interval (the fallback), see above
  double length_m() const;
};

// How a segment's drawn angle relates to the line to the target (see above).
enum class SegmentOrientation { kLiteral, kSymmetric };
const char* to_string(SegmentOrientation o);  // "literal", "symmetric"

struct KnownTrajectoryOptions {
  double segment_m = 0.25;
  double max_deviation_deg = 60.0;  // the interval's width: [0, max] (literal) or [-max, max] (symmetric)
  SegmentOrientation orientation = SegmentOrientation::kLiteral;
  double collision_step_m = 0.03;
  int training_per_class = 20;  // Fig. 7a: 20 per destination; Fig. 7b: 15 per pair
  int test_per_class = 5;
  double detour_fraction = 0.25;  // share of detour trajectories in the "with cycles" test set
  bool with_cycles = false;       // generate the detour set (Fig. 7a)
  double detour_margin_m = 0.45;  // loop corners this far outside the obstacle's box
  int max_segments = 600;
};

struct KnownTrajectorySets {
  std::vector<KnownTrajectory> training;
  std::vector<KnownTrajectory> test_basic;   // test_per_class per class, class by class
  std::vector<KnownTrajectory> test_detour;  // the extra 25 % of the "with cycles" set
  std::vector<Point2> detour_loop;           // the loop's corners (empty without detours)
};

// Throws std::invalid_argument for bad options or when a trajectory cannot be
// completed within max_segments (a destination the person cannot reach).
KnownTrajectorySets generate_known_trajectories(const KnownWorld& world, const KnownTrajectoryOptions& options,
                                                std::uint64_t seed);

// The bounding box corners of the obstacle on the left (in the grid's own
// frame), widened by `margin_m`, in world coordinates
// (counter-clockwise from the lower left); empty when the map has no
// obstacle apart from its walls.
std::vector<Point2> left_obstacle_loop(const OccupancyGrid& map, double margin_m);

}  // namespace foresight
