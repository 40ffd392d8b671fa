// ROS map_server maps (YAML + image), read the way nav2_map_server's
// map_io.cpp (loadMapYaml / loadMapFromFile) reads them: the image through
// GraphicsMagick++ (map_image.hpp), nav2's per-pixel rules, the origin's yaw
// kept as the grid's rotation. And dispatch between ROS maps and OctoMaps.
#include "foresight/preprocess/map_source.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <new>
#include <sstream>
#include <vector>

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
  double origin_yaw_rad = 0.0;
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
  // nav2: the pose of the lower-left pixel; the image turns about it by yaw.
  p.origin_yaw_rad = reader.number(origin[2], "origin");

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

// nav2 map_io.cpp, per pixel: shade = the mean of red, green and blue on
// 0..1 (a grey image has three equal channels), in trinary mode with the
// alpha averaged in as a fourth channel when the image has alpha; occ =
// negate ? shade : 1 - shade; thresholds are strict. Scale mode: a pixel
// that is not opaque is unknown; between the thresholds nav2 stores a
// probability, which we keep as unknown. Raw mode: round(shade * 255) is the
// cell (0 free, 100 occupied, 1..99 probabilities and > 100 no information:
// unknown for us). Each shade is one division of exact integers, so 8-bit
// samples (scaled by 257) give the same doubles as 8-bit arithmetic.
CellState classify(const map_detail::Rgba16& px, bool has_alpha, const RosMapParameters& p) {
  const double colour_sum = static_cast<double>(px.red) + px.green + px.blue;
  if (p.mode == MapMode::kRaw) {
    const double value = std::round(colour_sum / (3.0 * 257.0));
    if (value == 0.0) return CellState::kFree;
    if (value == 100.0) return CellState::kOccupied;
    return CellState::kUnknown;
  }
  if (p.mode == MapMode::kScale && has_alpha && px.alpha != 65535) return CellState::kUnknown;

  const double shade = p.mode == MapMode::kTrinary && has_alpha ? (colour_sum + px.alpha) / (4.0 * 65535.0)
                                                                : colour_sum / (3.0 * 65535.0);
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
  LoadedMap out;
  out.source_path = yaml_path;
  out.image_path = p.image_path;
  out.content_hash = fnv1a64(image_bytes.data(), image_bytes.size(), fnv1a64(yaml_text));
  OccupancyGrid& grid = out.grid;
  std::size_t free_cells = 0;
  try {
    const map_detail::MapImage image = map_detail::MapImage::decode(
        reinterpret_cast<const std::uint8_t*>(image_bytes.data()), image_bytes.size(), kMaxMapPixels);
    grid.width_cells = image.width();
    grid.height_cells = image.height();
    grid.resolution_m = p.resolution_m;
    grid.origin_x_m = p.origin_x_m;
    grid.origin_y_m = p.origin_y_m;
    grid.origin_yaw_rad = p.origin_yaw_rad;
    grid.cells.assign(static_cast<std::size_t>(image.width()) * static_cast<std::size_t>(image.height()),
                      CellState::kUnknown);
    std::vector<map_detail::Rgba16> pixels;
    for (int row = 0; row < image.height(); ++row) {
      const int y = image.height() - 1 - row;  // image rows are top-first, grid rows bottom-first
      image.read_row(row, pixels);
      for (int x = 0; x < image.width(); ++x) {
        const CellState s = classify(pixels[static_cast<std::size_t>(x)], image.has_alpha(), p);
        grid.cells[grid.index(x, y)] = s;
        free_cells += s == CellState::kFree ? 1 : 0;
      }
    }
  } catch (const map_detail::MapImageError& e) {
    throw InputError(yaml_path, "image", p.image_path + ": " + e.what());
  } catch (const std::bad_alloc&) {
    throw InputError(yaml_path, "image", p.image_path + ": out of memory while decoding");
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
