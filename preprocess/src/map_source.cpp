// ROS map_server maps (YAML + PGM/PNG), read the way nav2_map_server's
// map_io.cpp (loadMapYaml / loadMapFromFile, ImageMagick per-pixel version)
// reads them, and dispatch between ROS maps and OctoMaps.
#include "foresight/preprocess/map_source.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "foresight/runtime/core/checksum.hpp"
#include "foresight/runtime/core/input_error.hpp"
#include "map_image.hpp"
#include "map_yaml.hpp"

namespace foresight {
namespace {

using map_detail::YamlMap;
using map_detail::YamlReader;

enum class MapMode { kTrinary, kScale, kRaw };

struct RosMapParameters {
  std::string image_path;
  double resolution_m = 0.0;
  double origin_x_m = 0.0;
  double origin_y_m = 0.0;
  bool negate = false;
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
  MapMode mode = MapMode::kTrinary;
};

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::string format_number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

double read_threshold(const YamlMap& map, const YamlReader& reader, const std::string& key, double fallback) {
  const YAML::Node* node = map.find(key);
  if (!node) return fallback;
  const double v = reader.number(*node, key);
  if (v < 0.0 || v > 1.0) reader.fail(key, "must be in [0, 1] (got " + node->Scalar() + ")", *node);
  return v;
}

RosMapParameters parse_map_yaml(const YAML::Node& root, const std::string& yaml_path) {
  const YamlReader reader(yaml_path, /*allow_quoted_numbers=*/true);
  if (!root.IsMap()) {
    reader.fail("", "expected a mapping with image, resolution and origin (got " + map_detail::describe(root) + ")",
                root);
  }
  const YamlMap map(root, "", reader);  // nav2 ignores unknown keys; so do we
  if (!map.has("image") && map.has("map")) {
    reader.fail("image", "required key is missing (this looks like a scenario file, not a ROS map YAML)", root);
  }
  RosMapParameters p;

  const YAML::Node& image = map.require("image", root);
  const std::string image_name = reader.string(image, "image");
  if (image_name.empty()) reader.fail("image", "must not be empty", image);
  p.image_path = map_detail::resolve_relative(yaml_path, image_name);

  const YAML::Node& resolution = map.require("resolution", root);
  p.resolution_m = reader.number(resolution, "resolution");
  if (!(p.resolution_m > 0.0)) {
    reader.fail("resolution", "must be > 0 (got " + resolution.Scalar() + ")", resolution);
  }

  const YAML::Node& origin = map.require("origin", root);
  if (!origin.IsSequence() || origin.size() != 3) {
    reader.fail("origin",
                "must be a list of 3 numbers [x, y, yaw] (got " +
                    (origin.IsSequence() ? std::to_string(origin.size()) + " elements" : map_detail::describe(origin)) +
                    ")",
                origin);
  }
  p.origin_x_m = reader.number(origin[0], "origin");
  p.origin_y_m = reader.number(origin[1], "origin");
  const double yaw = reader.number(origin[2], "origin");
  if (std::abs(yaw) > 1e-9) {
    reader.fail("origin", "yaw must be 0 (rotated maps are not supported; got " + origin[2].Scalar() + ")", origin[2]);
  }

  if (const YAML::Node* negate = map.find("negate")) {
    // nav2 reads an int (non-zero = true) and falls back to a bool.
    bool b = false;
    long long i = 0;
    if (negate->IsScalar() && YAML::convert<long long>::decode(*negate, i)) {
      p.negate = i != 0;
    } else if (negate->IsScalar() && YAML::convert<bool>::decode(*negate, b)) {
      p.negate = b;
    } else {
      reader.fail("negate", "must be 0, 1, true or false (got " + map_detail::describe(*negate) + ")", *negate);
    }
  }

  p.occupied_thresh = read_threshold(map, reader, "occupied_thresh", p.occupied_thresh);
  p.free_thresh = read_threshold(map, reader, "free_thresh", p.free_thresh);
  if (!(p.free_thresh < p.occupied_thresh)) {
    const YAML::Node* at = map.find("free_thresh");
    if (!at) at = map.find("occupied_thresh");
    reader.fail("free_thresh",
                "must be < occupied_thresh (got free_thresh " + format_number(p.free_thresh) + ", occupied_thresh " +
                    format_number(p.occupied_thresh) + ")",
                at ? *at : root);
  }

  if (const YAML::Node* mode = map.find("mode")) {
    const std::string m = lower(reader.string(*mode, "mode"));
    if (m == "trinary") {
      p.mode = MapMode::kTrinary;
    } else if (m == "scale") {
      p.mode = MapMode::kScale;
    } else if (m == "raw") {
      p.mode = MapMode::kRaw;
    } else {
      reader.fail("mode", "must be trinary, scale or raw (got " + map_detail::describe(*mode) + ")", *mode);
    }
  }
  return p;
}

// nav2 map_io.cpp, per pixel: shade = mean of R, G, B (grey: the grey value)
// on 0..1, in trinary mode with the opacity averaged in as a fourth channel
// when the image has alpha; occ = negate ? shade : 1 - shade; thresholds are
// strict. Scale mode: any transparency -> unknown; between the thresholds
// nav2 stores a probability, which we keep as unknown. Raw mode: the mean
// value itself is the cell (0 free, 100 occupied, 1..99 probabilities and
// > 100 no-information: unknown for us).
CellState classify(const std::uint8_t* px, const map_detail::MapImage& image, const RosMapParameters& p) {
  unsigned colour_sum = 0;
  for (int c = 0; c < image.colour_channels; ++c) colour_sum += px[c];
  const unsigned alpha = image.has_alpha ? px[image.colour_channels] : 255u;

  if (p.mode == MapMode::kRaw) {
    const long value = std::lround(static_cast<double>(colour_sum) / image.colour_channels);
    if (value == 0) return CellState::kFree;
    if (value == 100) return CellState::kOccupied;
    return CellState::kUnknown;
  }
  if (p.mode == MapMode::kScale && alpha != 255u) return CellState::kUnknown;

  double shade = 0.0;
  if (p.mode == MapMode::kTrinary && image.has_alpha) {
    shade = (colour_sum + alpha) / (255.0 * (image.colour_channels + 1));
  } else {
    shade = colour_sum / (255.0 * image.colour_channels);
  }
  const double occ = p.negate ? shade : 1.0 - shade;
  if (p.occupied_thresh < occ) return CellState::kOccupied;
  if (occ < p.free_thresh) return CellState::kFree;
  return CellState::kUnknown;
}

std::string extension_of(const std::string& path) { return lower(std::filesystem::path(path).extension().string()); }

}  // namespace

LoadedMap load_ros_map(const std::string& yaml_path) {
  const std::string yaml_text = map_detail::read_file_bytes(yaml_path, yaml_path, "");
  const YAML::Node root = map_detail::parse_yaml(yaml_text, yaml_path);
  RosMapParameters p;
  try {
    p = parse_map_yaml(root, yaml_path);
  } catch (const YAML::Exception& e) {  // defensive: the reader above should catch all
    throw InputError(yaml_path, "", "invalid map YAML: " + e.msg + map_detail::where(e.mark));
  }

  const std::string image_bytes = map_detail::read_file_bytes(p.image_path, yaml_path, "image");
  map_detail::MapImage image;
  try {
    image = map_detail::decode_map_image(reinterpret_cast<const std::uint8_t*>(image_bytes.data()), image_bytes.size(),
                                         kMaxMapPixels);
  } catch (const map_detail::MapImageError& e) {
    throw InputError(yaml_path, "image", p.image_path + ": " + e.what());
  } catch (const std::bad_alloc&) {
    throw InputError(yaml_path, "image", p.image_path + ": out of memory while decoding");
  }

  LoadedMap out;
  out.source_path = yaml_path;
  out.image_path = p.image_path;
  out.content_hash = fnv1a64(image_bytes.data(), image_bytes.size(), fnv1a64(yaml_text));

  OccupancyGrid& grid = out.grid;
  grid.width_cells = image.width;
  grid.height_cells = image.height;
  grid.resolution_m = p.resolution_m;
  grid.origin_x_m = p.origin_x_m;
  grid.origin_y_m = p.origin_y_m;
  grid.cells.assign(static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height),
                    CellState::kUnknown);
  const std::size_t stride = static_cast<std::size_t>(image.channels());
  std::size_t free_cells = 0;
  for (int row = 0; row < image.height; ++row) {
    const int y = image.height - 1 - row;  // image rows are top-first, grid rows bottom-first
    const std::uint8_t* src = image.samples.data() + static_cast<std::size_t>(row) * image.width * stride;
    for (int x = 0; x < image.width; ++x) {
      const CellState s = classify(src + static_cast<std::size_t>(x) * stride, image, p);
      grid.cells[grid.index(x, y)] = s;
      free_cells += s == CellState::kFree ? 1 : 0;
    }
  }
  if (free_cells == 0) {
    throw InputError(yaml_path, "image",
                     p.image_path +
                         ": no free cells (every pixel is occupied or unknown; check negate, mode "
                         "and the thresholds)");
  }
  return out;
}

LoadedMap load_map(const std::string& path, const OctomapProjection& projection) {
  const std::string ext = extension_of(path);
  if (ext == ".yaml" || ext == ".yml") return load_ros_map(path);
  if (ext == ".bt" || ext == ".ot") return load_octomap(path, projection);
  throw InputError(path, "",
                   "unsupported map file type '" + ext + "' (expected a ROS map .yaml/.yml or an OctoMap .bt/.ot)");
}

}  // namespace foresight
