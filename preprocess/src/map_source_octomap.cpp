// OctoMap (.bt binary, .ot full) projected to a 2D occupancy grid over a
// height band. OctoMap's readers recurse over the node stream without depth
// or length checks, so a broken file could make them read garbage forever;
// we walk the stream first (header, node structure, node count, depth <= 16)
// and hand OctoMap only files that are structurally sound.
#include <octomap/AbstractOcTree.h>
#include <octomap/OcTree.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <sstream>

#include "foresight/preprocess/map_source.hpp"
#include "foresight/runtime/core/checksum.hpp"
#include "foresight/runtime/core/input_error.hpp"
#include "map_yaml.hpp"

namespace foresight {
namespace {

constexpr int kTreeDepth = 16;       // OctoMap's fixed maximum depth
constexpr int kKeyCentre = 1 << 15;  // key of the voxel whose lower corner is 0
constexpr const char* kBinaryHeader = "# Octomap OcTree binary file";
constexpr const char* kFullHeader = "# Octomap OcTree file";

struct OctreeHeader {
  std::string id;
  double resolution_m = 0.0;
  std::uint64_t size = 0;
  std::size_t data_offset = 0;
};

class OctreeFileCheck {
 public:
  OctreeFileCheck(const std::string& path, const std::string& bytes) : path_(path), bytes_(bytes) {}

  [[noreturn]] void fail(const std::string& problem) const { throw InputError(path_, "", problem); }

  // The text header both formats share (after the first line): tokens `id`,
  // `size`, `res`, `# comment` lines, unknown keywords skipped, until `data`.
  OctreeHeader text_header(std::size_t pos) const {
    OctreeHeader h;
    bool have_res = false;
    while (true) {
      skip_space(pos);
      if (pos >= bytes_.size()) fail("OctoMap header is truncated (no 'data' line)");
      const std::string token = next_token(pos);
      if (token == "data") {
        pos = skip_line(pos);
        h.data_offset = pos;
        break;
      }
      if (token[0] == '#') {
        pos = skip_line(pos);
      } else if (token == "id") {
        skip_space(pos);
        h.id = next_token(pos);
      } else if (token == "res") {
        skip_space(pos);
        const std::string v = next_token(pos);
        char* end = nullptr;
        h.resolution_m = std::strtod(v.c_str(), &end);
        if (v.empty() || *end != '\0') fail("OctoMap header: res is not a number ('" + v + "')");
        have_res = true;
      } else if (token == "size") {
        skip_space(pos);
        const std::string v = next_token(pos);
        char* end = nullptr;
        h.size = std::strtoull(v.c_str(), &end, 10);
        if (v.empty() || *end != '\0' || v[0] == '-') {
          fail("OctoMap header: size is not a count ('" + v + "')");
        }
      } else {
        pos = skip_line(pos);  // OctoMap warns and skips unknown keywords
      }
    }
    if (h.id.empty()) fail("OctoMap header has no id");
    if (h.id == "1") h.id = "OcTree";  // OctoMap's deprecated id
    if (!have_res || !std::isfinite(h.resolution_m) || h.resolution_m <= 0.0) {
      fail("OctoMap header: res must be > 0");
    }
    return h;
  }

  // Binary (.bt) stream: per node two bytes, 2 bits per child (low bits
  // first): 1 = free leaf, 2 = occupied leaf, 3 = inner node (its bytes
  // follow, depth first, in child order), 0 = no child.
  void walk_binary(std::size_t& pos, int depth, std::uint64_t& nodes) const {
    if (bytes_.size() - pos < 2) fail("truncated OctoMap file (node data ends early)");
    const auto lo = static_cast<unsigned char>(bytes_[pos]);
    const auto hi = static_cast<unsigned char>(bytes_[pos + 1]);
    pos += 2;
    unsigned inner = 0;
    int children = 0;
    for (int i = 0; i < 8; ++i) {
      const unsigned bits = ((i < 4 ? lo : hi) >> (2 * (i % 4))) & 3u;
      if (bits == 0) continue;
      ++children;
      ++nodes;
      if (bits == 3) inner |= 1u << i;
    }
    if (inner != 0 && depth + 1 >= kTreeDepth) fail("corrupt OctoMap file (tree deeper than 16)");
    if (depth > 0 && children == 0) fail("corrupt OctoMap file (inner node without children)");
    for (int i = 0; i < 8; ++i) {
      if (inner & (1u << i)) walk_binary(pos, depth + 1, nodes);
    }
  }

  // Full (.ot) OcTree stream: per node a float log-odds, then one byte with a
  // bit per existing child; children follow depth first.
  void walk_full(std::size_t& pos, int depth, std::uint64_t& nodes) const {
    if (bytes_.size() - pos < sizeof(float) + 1) fail("truncated OctoMap file (node data ends early)");
    float value = 0.0f;
    std::memcpy(&value, bytes_.data() + pos, sizeof(float));
    if (!std::isfinite(value)) fail("corrupt OctoMap file (node value is not a number)");
    const auto children = static_cast<unsigned char>(bytes_[pos + sizeof(float)]);
    pos += sizeof(float) + 1;
    ++nodes;
    if (children != 0 && depth >= kTreeDepth) fail("corrupt OctoMap file (tree deeper than 16)");
    for (int i = 0; i < 8; ++i) {
      if (children & (1u << i)) walk_full(pos, depth + 1, nodes);
    }
  }

  bool starts_with(const char* prefix) const { return bytes_.compare(0, std::strlen(prefix), prefix) == 0; }
  std::size_t after_first_line() const {
    const std::size_t nl = bytes_.find('\n');
    return nl == std::string::npos ? bytes_.size() : nl + 1;
  }

 private:
  static bool space(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }
  void skip_space(std::size_t& pos) const {
    while (pos < bytes_.size() && space(bytes_[pos])) ++pos;
  }
  std::string next_token(std::size_t& pos) const {
    const std::size_t start = pos;
    while (pos < bytes_.size() && !space(bytes_[pos])) ++pos;
    return bytes_.substr(start, pos - start);
  }
  std::size_t skip_line(std::size_t pos) const {
    while (pos < bytes_.size() && bytes_[pos] != '\n') ++pos;
    return pos < bytes_.size() ? pos + 1 : pos;
  }

  const std::string& path_;
  const std::string& bytes_;
};

std::unique_ptr<octomap::OcTree> read_bt(const std::string& path, const std::string& bytes) {
  const OctreeFileCheck check(path, bytes);
  std::size_t pos = 0;
  std::uint64_t expected = 0;
  if (check.starts_with(kBinaryHeader)) {
    const OctreeHeader h = check.text_header(check.after_first_line());
    expected = h.size;
    pos = h.data_offset;
  } else {
    // OctoMap's legacy binary header: int32 tree type 3, double res, uint32 size.
    std::int32_t type = 0;
    double res = 0.0;
    std::uint32_t size = 0;
    if (bytes.size() < sizeof type + sizeof res + sizeof size) {
      check.fail("not an OctoMap .bt file (first line is not '" + std::string(kBinaryHeader) + "')");
    }
    std::memcpy(&type, bytes.data(), sizeof type);
    std::memcpy(&res, bytes.data() + sizeof type, sizeof res);
    std::memcpy(&size, bytes.data() + sizeof type + sizeof res, sizeof size);
    if (type != 3) {
      check.fail("not an OctoMap .bt file (first line is not '" + std::string(kBinaryHeader) + "')");
    }
    if (!std::isfinite(res) || res <= 0.0) check.fail("OctoMap header: res must be > 0");
    expected = size;
    pos = sizeof type + sizeof res + sizeof size;
  }
  if (expected > 0) {
    std::uint64_t nodes = 1;  // the root
    check.walk_binary(pos, 0, nodes);
    if (nodes != expected) {
      check.fail("corrupt OctoMap file (header says " + std::to_string(expected) + " nodes, data has " +
                 std::to_string(nodes) + ")");
    }
  }
  auto tree = std::make_unique<octomap::OcTree>(0.1);
  std::istringstream in(bytes, std::ios::in | std::ios::binary);
  if (!tree->readBinary(in)) check.fail("OctoMap could not read the binary tree");
  return tree;
}

std::unique_ptr<octomap::OcTree> read_ot(const std::string& path, const std::string& bytes) {
  const OctreeFileCheck check(path, bytes);
  if (!check.starts_with(kFullHeader)) {
    check.fail("not an OctoMap .ot file (first line is not '" + std::string(kFullHeader) + "')");
  }
  const OctreeHeader h = check.text_header(check.after_first_line());
  if (h.id != "OcTree") {
    check.fail("octree type '" + h.id + "' is not supported (need an occupancy 'OcTree')");
  }
  std::size_t pos = h.data_offset;
  std::uint64_t nodes = 0;
  check.walk_full(pos, 0, nodes);
  if (h.size != 0 && nodes != h.size) {
    check.fail("corrupt OctoMap file (header says " + std::to_string(h.size) + " nodes, data has " +
               std::to_string(nodes) + ")");
  }
  std::istringstream in(bytes, std::ios::in | std::ios::binary);
  std::unique_ptr<octomap::AbstractOcTree> abstract(octomap::AbstractOcTree::read(in));
  if (!abstract) check.fail("OctoMap could not read the tree");
  auto* tree = dynamic_cast<octomap::OcTree*>(abstract.get());
  if (!tree) check.fail("octree type '" + abstract->getTreeType() + "' is not an occupancy OcTree");
  abstract.release();
  return std::unique_ptr<octomap::OcTree>(tree);
}

// The key range [lo, lo + size) a leaf covers along one axis.
struct KeySpan {
  long lo = 0;
  long size = 1;
};
KeySpan leaf_span(octomap::key_type key, unsigned depth) {
  const long size = 1L << (kTreeDepth - static_cast<int>(depth));
  // The iterator's key of a node above the finest level is its centre key.
  return KeySpan{size > 1 ? static_cast<long>(key) - size / 2 : static_cast<long>(key), size};
}

}  // namespace

LoadedMap load_octomap(const std::string& path, const OctomapProjection& projection) {
  if (!std::isfinite(projection.z_min_m)) throw InputError(path, "--z-min", "must be a finite number");
  if (!std::isfinite(projection.z_max_m)) throw InputError(path, "--z-max", "must be a finite number");
  if (!(projection.z_min_m < projection.z_max_m)) {
    std::ostringstream out;
    out << "must be < --z-max (got z_min " << projection.z_min_m << ", z_max " << projection.z_max_m << ")";
    throw InputError(path, "--z-min", out.str());
  }
  if (!std::isfinite(projection.resolution_m) || projection.resolution_m < 0.0) {
    throw InputError(path, "--resolution", "must be >= 0 (0 = the octree's resolution)");
  }

  const std::string bytes = map_detail::read_file_bytes(path, path, "");
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  std::unique_ptr<octomap::OcTree> tree;
  try {
    if (ext == ".bt") {
      tree = read_bt(path, bytes);
    } else if (ext == ".ot") {
      tree = read_ot(path, bytes);
    } else {
      throw InputError(path, "", "unsupported OctoMap file type '" + ext + "' (expected .bt or .ot)");
    }
  } catch (const std::bad_alloc&) {
    throw InputError(path, "", "out of memory while reading the octree");
  }
  if (tree->size() == 0) throw InputError(path, "", "the octree is empty");

  // Bounding box of all leaves, exactly, in keys of the finest level.
  const double tree_res = tree->getResolution();
  long kmin[3] = {1L << 30, 1L << 30, 1L << 30};
  long kmax[3] = {-(1L << 30), -(1L << 30), -(1L << 30)};
  for (auto it = tree->begin_leafs(), end = tree->end_leafs(); it != end; ++it) {
    const octomap::OcTreeKey key = it.getKey();
    for (int a = 0; a < 3; ++a) {
      const KeySpan s = leaf_span(key[a], it.getDepth());
      kmin[a] = std::min(kmin[a], s.lo);
      kmax[a] = std::max(kmax[a], s.lo + s.size);  // exclusive
    }
  }
  const double min_x = (kmin[0] - kKeyCentre) * tree_res;
  const double min_y = (kmin[1] - kKeyCentre) * tree_res;
  const double max_x = (kmax[0] - kKeyCentre) * tree_res;
  const double max_y = (kmax[1] - kKeyCentre) * tree_res;

  const double res = projection.resolution_m > 0.0 ? projection.resolution_m : tree_res;
  const double eps = 1e-6;
  const double w = std::max(1.0, std::ceil((max_x - min_x) / res - eps));
  const double h = std::max(1.0, std::ceil((max_y - min_y) / res - eps));
  if (w * h > static_cast<double>(kMaxMapPixels)) {
    std::ostringstream out;
    out << "projected grid would be " << w << " x " << h << " cells, more than the limit of " << kMaxMapPixels
        << " (use a coarser resolution)";
    throw InputError(path, "--resolution", out.str());
  }

  LoadedMap result;
  result.source_path = path;
  result.content_hash = fnv1a64(bytes);
  OccupancyGrid& grid = result.grid;
  grid.width_cells = static_cast<int>(w);
  grid.height_cells = static_cast<int>(h);
  grid.resolution_m = res;
  grid.origin_x_m = min_x;
  grid.origin_y_m = min_y;
  grid.cells.assign(static_cast<std::size_t>(grid.width_cells) * grid.height_cells, CellState::kUnknown);

  // Leaves whose z extent overlaps the band (touching does not count).
  const double z_tol = eps * tree_res;
  const auto clamp_key = [](double k) { return std::clamp(k, 0.0, 65535.0); };
  const long kz_lo = static_cast<long>(clamp_key(std::floor(projection.z_min_m / tree_res + eps) + kKeyCentre));
  const long kz_hi = static_cast<long>(clamp_key(std::ceil(projection.z_max_m / tree_res - eps) - 1 + kKeyCentre));
  if (kz_lo <= kz_hi) {
    const octomap::OcTreeKey bbx_min(static_cast<octomap::key_type>(kmin[0]), static_cast<octomap::key_type>(kmin[1]),
                                     static_cast<octomap::key_type>(kz_lo));
    const octomap::OcTreeKey bbx_max(static_cast<octomap::key_type>(kmax[0] - 1),
                                     static_cast<octomap::key_type>(kmax[1] - 1),
                                     static_cast<octomap::key_type>(kz_hi));
    for (auto it = tree->begin_leafs_bbx(bbx_min, bbx_max), end = tree->end_leafs_bbx(); it != end; ++it) {
      const octomap::OcTreeKey key = it.getKey();
      const KeySpan sx = leaf_span(key[0], it.getDepth());
      const KeySpan sy = leaf_span(key[1], it.getDepth());
      const KeySpan sz = leaf_span(key[2], it.getDepth());
      const double z_lo = (sz.lo - kKeyCentre) * tree_res;
      const double z_hi = (sz.lo + sz.size - kKeyCentre) * tree_res;
      if (!(z_lo < projection.z_max_m - z_tol && z_hi > projection.z_min_m + z_tol)) continue;

      const bool occupied = tree->isNodeOccupied(*it);
      const double x_lo = (sx.lo - kKeyCentre) * tree_res - min_x;
      const double y_lo = (sy.lo - kKeyCentre) * tree_res - min_y;
      const int i0 = std::max(0, static_cast<int>(std::floor(x_lo / res + eps)));
      const int j0 = std::max(0, static_cast<int>(std::floor(y_lo / res + eps)));
      const int i1 =
          std::min(grid.width_cells - 1, static_cast<int>(std::ceil((x_lo + sx.size * tree_res) / res - eps)) - 1);
      const int j1 =
          std::min(grid.height_cells - 1, static_cast<int>(std::ceil((y_lo + sy.size * tree_res) / res - eps)) - 1);
      for (int j = j0; j <= j1; ++j) {
        for (int i = i0; i <= i1; ++i) {
          CellState& c = grid.cells[grid.index(i, j)];
          if (occupied) {
            c = CellState::kOccupied;
          } else if (c == CellState::kUnknown) {
            c = CellState::kFree;
          }
        }
      }
    }
  }

  if (std::none_of(grid.cells.begin(), grid.cells.end(), [](CellState c) { return c == CellState::kFree; })) {
    std::ostringstream out;
    out << "no free cells in the height band z = [" << projection.z_min_m << ", " << projection.z_max_m << "] m";
    throw InputError(path, "--z-min", out.str());
  }
  return result;
}

}  // namespace foresight
