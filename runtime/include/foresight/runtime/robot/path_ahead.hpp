#pragma once
// The way still ahead on a decision's path while the robot drives it. A
// session decides once per step; between steps the loop hands the
// navigation stack the same path re-anchored where the robot now stands
// (first point at the robot, as Decision::path), and cut where it comes
// within the stand-off distance of the person.
#include <cstddef>
#include <vector>

#include "foresight/runtime/core/point2.hpp"

namespace foresight::robot {

// The segment [i, i + 1] of `path` nearest `position` among i >= from_segment
// (progress never goes back), the first on ties; 0 for a path of fewer than
// two points. from_segment past the last segment counts as the last.
std::size_t nearest_segment_from(const std::vector<Point2>& path, std::size_t from_segment, Point2 position);

// `position`, then the points of `path` after segment `segment`: the rest of
// the way from where the robot stands. {position} alone once the robot is
// at path.back() (within 1 cm) or the path has fewer than two points.
std::vector<Point2> path_from(const std::vector<Point2>& path, std::size_t segment, Point2 position);

// `path` up to where it first comes within standoff_m of `person`, ending at
// the point exactly standoff_m away; path[0] alone when it starts within;
// unchanged when it never comes that close or standoff_m <= 0.
std::vector<Point2> cut_at_standoff(const std::vector<Point2>& path, Point2 person, double standoff_m);

}  // namespace foresight::robot
