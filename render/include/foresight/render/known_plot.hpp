#pragma once
// The picture of one chapter-4 episode (like the dissertation's Fig. 8/9):
// the map with its 0.6 m grid, the designated locations, the person's
// trajectory and the learned robot's cells step by step, and for comparison
// the direct follower's path. Two panels: (a) up to `split_step` (e.g. when
// the person has finished a loop round the obstacle), (b) the whole episode.
// PNG or SVG (Cairo) by the file extension.
#include <string>
#include <vector>

#include "foresight/runtime/core/occupancy_grid.hpp"
#include "foresight/runtime/core/point2.hpp"

namespace foresight {

struct KnownEpisodePicture {
  OccupancyGrid map;
  double cell_m = 0.6;
  std::vector<std::pair<std::string, Point2>> locations;
  int destination = -1;        // index into locations, highlighted
  std::vector<Point2> person;  // per step
  std::vector<Point2> robot;   // learned robot, per step (cell centres)
  std::vector<Point2> direct;  // direct follower, per step
  int split_step = 0;          // last step of panel (a)
  std::string title_a, title_b, caption;
};

// Throws std::invalid_argument for an empty map or trajectory, a bad split
// step or extension; ArtifactError when the file cannot be written (no
// partial file is left).
void render_known_episode(const KnownEpisodePicture& picture, const std::string& path);

}  // namespace foresight
