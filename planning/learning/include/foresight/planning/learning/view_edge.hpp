#pragma once
// Track ends at the edge of the recorded view (docs/habits.md, "Censoring";
// habit_learning.hpp step 2). A person who walks out of a camera's view ends
// their track there without having arrived anywhere; one who walks into it
// starts one. Neither end is evidence of a destination.
//
// The rule, for a track end (its last sample, or its first: then the walk
// is followed backwards):
// * walking: the person moved at least `walking_mps` on average over the
//   last `speed_window_s` (at least the last two samples); people arriving
//   somewhere slow down;
// * at the edge of the recorded area: within `margin_m` of its boundary,
//   and heading out, the walking direction leaving it within 2 margin_m
//   (at most 60 degrees off the boundary's normal). The recorded area of a
//   file is convex (a camera's
//   view of a floor is): the intersection of kExtentDirections half-planes,
//   each holding all but kExtentTrim of the file's samples, so that a few
//   stray samples (tracker noise beyond the view's edge) do not widen it;
// * where the map's free space goes on: every cell along the walking
//   direction, from the end to `depth_m` beyond the area, is a known free
//   cell. The person could have walked on, within the map, out of sight. A
//   wall, unknown space or the map's border before that is the map's
//   free-space boundary: an exit out of the mapped area, or a stop short of
//   a wall, and the end stays evidence.
// All three must hold for the end to be censored.
#include <optional>
#include <utility>
#include <vector>

#include "foresight/planning/learning/walk_recording.hpp"
#include "foresight/runtime/core/compiled_map.hpp"

namespace foresight {

struct ViewEdgeOptions {
  double walking_mps = 0.5;
  double speed_window_s = 1.0;
  double margin_m = 1.5;  // the smallest at which every calibration floor holds (calibrate-habit-clusters.sh)
  // An assumption, set after looking at THÖR experiment 1 (docs/habits.md, "Censoring at the edge of view").
  double depth_m = 3.0;
};

inline constexpr int kExtentDirections = 32;  // every 11.25 degrees
inline constexpr double kExtentTrim = 0.005;  // of the samples, beyond each half-plane

// The recorded area's half-planes: for direction k (angle 2 pi k / 32), the
// largest projection of the points onto it that all but kExtentTrim of them
// stay within. Empty for no points.
std::vector<double> recorded_extent(const std::vector<Point2>& points);

// The area a file recorded (recorded_extent).
class RecordedArea {
 public:
  explicit RecordedArea(std::vector<double> extent) : extent_(std::move(extent)) {}
  // How far p may go along the unit vector `direction` before leaving the
  // area (0 when outside it, or for an empty extent).
  double distance_to_exit_m(Point2 p, Point2 direction) const;
  // The distance from p to the area's boundary (0 outside, or for an empty extent).
  double distance_to_boundary_m(Point2 p) const;

 private:
  std::vector<double> extent_;
};

enum class TrackEnd { kStart, kEnd };

// The walking direction at the track end (unit vector; on from the end, or
// back out of the view from a start), or none when the person did not walk
// (the first rule) or the track has a single sample.
std::optional<Point2> walking_direction(const std::vector<WalkSample>& samples, TrackEnd which,
                                        const ViewEdgeOptions& options);

// Whether the track end (of `samples`, time-ordered, >= 1 sample) is one
// the rule above censors. Throws std::invalid_argument for bad options.
bool at_view_edge(const CompiledMap& map, const RecordedArea& area, const std::vector<WalkSample>& samples,
                  TrackEnd which, const ViewEdgeOptions& options);

}  // namespace foresight
