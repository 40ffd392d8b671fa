#pragma once
// Loading an occupancy grid from a user's map files: ROS map_server YAML with
// an image (PGM, PPM, PBM, PNG, BMP, TIFF, JPEG or GIF, through
// GraphicsMagick++), read as nav2_map_server reads it, or an OctoMap
// (.bt/.ot) projected to 2D over a height band. Every problem with the input
// throws InputError naming the file, the field and the problem.
#include <cstdint>
#include <string>

#include "foresight/runtime/core/occupancy_grid.hpp"
#include "foresight/runtime/core/resource_limits.hpp"

namespace foresight {

// Images (and projected OctoMaps) above this many pixels are rejected before
// the grid is allocated (about 400 MB of grid work): ResourceLimits::max_grid_cells.
constexpr std::int64_t kMaxMapPixels = ResourceLimits{}.max_grid_cells;

struct LoadedMap {
  OccupancyGrid grid;
  std::string source_path;         // the YAML or OctoMap file
  std::string image_path;          // resolved image path (ROS maps)
  std::uint64_t content_hash = 0;  // FNV-1a over the YAML text and image bytes
};

// ROS map_server YAML: image, resolution, origin, negate, occupied_thresh,
// free_thresh, mode (trinary | scale | raw). Relative `image` paths resolve
// against the YAML's folder. The origin's yaw becomes grid.origin_yaw_rad.
LoadedMap load_ros_map(const std::string& yaml_path);

struct OctomapProjection {
  double z_min_m = 0.0;
  double z_max_m = 2.0;
  // Grid resolution; 0 = the octree's leaf resolution.
  double resolution_m = 0.0;
};

// A 2D cell is occupied if any occupied voxel in [z_min, z_max] overlaps it,
// free if only free voxels do, unknown otherwise.
LoadedMap load_octomap(const std::string& path, const OctomapProjection& projection);

// Dispatches on the extension: .yaml/.yml -> ROS, .bt/.ot -> OctoMap.
LoadedMap load_map(const std::string& path, const OctomapProjection& projection);

}  // namespace foresight
