// Map compilation and artifact loading benchmarks (Google Benchmark).
//
// Measures the targets (find1 end to end < 0.1 s, every shared map < 10 s,
// loading a find1 artifact < 10 ms) and how compile time grows
// with map area (find1 tiled into one bigger building) and with node count
// (find1 at smaller node spacings). Targets are emitted as the `target_s`
// counter and only reported, never asserted: scripts/run-benchmarks.sh turns
// the JSON output into docs/benchmarks.md.
//
// Counters (all per iteration): cells, width_cells, height_cells,
// resolution_m, area_m2, free_area_m2, nodes, edges, components (walkable
// regions), human_components, regions_split (graph_quality), iters (timed
// iterations per repetition) and the compile stages from
// CompileReport::stage_seconds as stage<i>_<name>_s (numbered so that the
// alphabetical JSON order is the compile order); stage<n>_other_s is the rest
// of the wall time (map loading, artifact assembly).
#include <benchmark/benchmark.h>

#include "bench_context.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <map>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include <unistd.h>

#include "foresight/preprocess/compile_map.hpp"
#include "foresight/preprocess/map_source.hpp"
#include "foresight/preprocess/scenario.hpp"
#include "foresight/runtime/core/artifact.hpp"
#include "foresight/runtime/core/occupancy_grid.hpp"
#include "foresight/runtime/core/progress.hpp"

namespace fs = std::filesystem;

namespace foresight {
namespace {

// Targets from the issue, in seconds.
constexpr double kFind1CompileTarget_s = 0.1;
constexpr double kSharedMapCompileTarget_s = 10.0;  // every map, the largest included
constexpr double kArtifactLoadTarget_s = 0.010;

// Width of the door opened through the shared walls of two tiles.
constexpr double kTileDoorWidth_m = 1.0;
// Walls thicker than this (per tile side) are not opened.
constexpr int kMaxTileWallCells = 4;

const std::string kSourceDir = FORESIGHT_SOURCE_DIR;
const std::string kSharedMapsDir = FORESIGHT_SHARED_MAPS_DIR;

std::string find1_scenario_path() { return kSourceDir + "/data/find1/scenario.yaml"; }
std::string find1_map_path() { return kSourceDir + "/data/find1/map.yaml"; }

std::string counter_safe(const std::string& s) {
  std::string out;
  for (char c : s) out += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return out;
}

// Accumulates CompileReport stage times and wall time over iterations and
// writes them as counters averaged over iterations.
class CompileCounters {
 public:
  void add(const CompileReport& report, double wall_s) {
    double staged_s = 0.0;
    for (std::size_t i = 0; i < report.stage_seconds.size(); ++i) {
      const auto& [name, s] = report.stage_seconds[i];
      const std::string key = "stage" + std::to_string(i + 1) + "_" + counter_safe(name) + "_s";
      stages_[key] += s;
      staged_s += s;
      stage_count_ = std::max(stage_count_, report.stage_seconds.size());
    }
    other_s_ += std::max(0.0, wall_s - staged_s);
    quality_ = report.quality;
  }
  void write(benchmark::State& state, const CompiledMap& map) const {
    for (const auto& [key, s] : stages_)
      state.counters[key] = benchmark::Counter(s, benchmark::Counter::kAvgIterations);
    state.counters["stage" + std::to_string(stage_count_ + 1) + "_other_s"] =
        benchmark::Counter(other_s_, benchmark::Counter::kAvgIterations);
    const OccupancyGrid& g = map.grid;
    std::size_t free_cells = 0;
    for (CellState c : g.cells) free_cells += c == CellState::kFree ? 1 : 0;
    state.counters["cells"] = static_cast<double>(g.cell_count());
    state.counters["width_cells"] = g.width_cells;
    state.counters["height_cells"] = g.height_cells;
    state.counters["resolution_m"] = g.resolution_m;
    state.counters["area_m2"] = static_cast<double>(g.cell_count()) * g.resolution_m * g.resolution_m;
    state.counters["free_area_m2"] = static_cast<double>(free_cells) * g.resolution_m * g.resolution_m;
    state.counters["nodes"] = static_cast<double>(map.nodes.size());
    state.counters["edges"] = static_cast<double>(map.edges.size());
    state.counters["components"] = map.component_count;
    state.counters["human_components"] = quality_.human_components;
    state.counters["regions_split"] = quality_.regions_with_split_graph;
    state.counters["iters"] = static_cast<double>(state.iterations());
  }

 private:
  std::map<std::string, double> stages_;
  std::size_t stage_count_ = 0;
  double other_s_ = 0.0;
  GraphQuality quality_;
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Runs `compile` (returning a CompiledMap, filling the report) once per iteration.
template <class Compile>
void run_compile(benchmark::State& state, Compile&& compile) {
  CompileCounters counters;
  CompiledMap last;
  try {
    for (auto _ : state) {
      CompileReport report;
      const auto t0 = std::chrono::steady_clock::now();
      CompiledMap map = compile(report);
      counters.add(report, seconds_since(t0));
      benchmark::DoNotOptimize(map.nodes.data());
      last = std::move(map);
    }
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  counters.write(state, last);
}

// ---------------------------------------------------------------------------
// 1. find1 end to end (scenario YAML -> CompiledMap).

void BM_CompileFind1(benchmark::State& state) {
  const std::string path = find1_scenario_path();
  NullProgress progress;
  run_compile(state, [&](CompileReport& report) { return compile_file(path, CompileOptions{}, progress, &report); });
  state.counters["target_s"] = kFind1CompileTarget_s;
}

// ---------------------------------------------------------------------------
// 2. Shared real building maps.

constexpr double kSmallestBuilding_m2 = 4.0;

struct SharedMap {
  std::string name;  // folder, or folder.stem when a folder holds several maps
  std::string path;
  std::size_t cells = 0;
};

std::vector<SharedMap> discover_shared_maps() {
  std::vector<SharedMap> maps;
  std::error_code ec;
  if (!fs::is_directory(kSharedMapsDir, ec)) return maps;
  std::vector<fs::path> yamls;
  for (fs::recursive_directory_iterator it(kSharedMapsDir, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->is_regular_file() && it->path().extension() == ".yaml") yamls.push_back(it->path());
  }
  std::sort(yamls.begin(), yamls.end());
  std::map<std::string, int> per_folder;
  for (const auto& p : yamls) ++per_folder[p.parent_path().filename().string()];
  for (const auto& p : yamls) {
    const std::string folder = p.parent_path().filename().string();
    SharedMap m;
    m.name = per_folder[folder] > 1 ? folder + "." + p.stem().string() : folder;
    m.path = p.string();
    try {
      const OccupancyGrid grid = load_map(m.path, OctomapProjection{}).grid;
      m.cells = grid.cell_count();
      // A loader fixture (nav2's 1 x 1 m test map) is not a building: nobody fits, nothing to compile.
      const double area_m2 = static_cast<double>(m.cells) * grid.resolution_m * grid.resolution_m;
      if (area_m2 < kSmallestBuilding_m2) {
        std::fprintf(stderr, "compile_bench: skipping %s: %.1f m2, a fixture rather than a building\n", m.path.c_str(),
                     area_m2);
        continue;
      }
    } catch (const std::exception& e) {
      std::fprintf(stderr, "compile_bench: skipping %s: %s\n", m.path.c_str(), e.what());
      continue;
    }
    maps.push_back(std::move(m));
  }
  return maps;
}

void compile_shared_map(benchmark::State& state, const SharedMap& m) {
  NullProgress progress;
  state.SetLabel(fs::relative(m.path, kSharedMapsDir).string());
  run_compile(state, [&](CompileReport& report) { return compile_file(m.path, CompileOptions{}, progress, &report); });
}

// ---------------------------------------------------------------------------
// 3. Loading a compiled find1 artifact with the runtime loader.

void BM_LoadArtifactFind1(benchmark::State& state) {
  const fs::path path =
      fs::temp_directory_path() / ("foresight_compile_bench_find1_" + std::to_string(::getpid()) + ".fmap");
  try {
    NullProgress progress;
    save_artifact(compile_file(find1_scenario_path(), CompileOptions{}, progress), path.string());
    std::size_t nodes = 0;
    for (auto _ : state) {
      CompiledMap map = load_artifact(path.string());
      nodes = map.nodes.size();
      benchmark::DoNotOptimize(map.nodes.data());
    }
    state.counters["nodes"] = static_cast<double>(nodes);
    state.counters["bytes"] = static_cast<double>(fs::file_size(path));
    state.counters["iters"] = static_cast<double>(state.iterations());
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
  }
  std::error_code ec;
  fs::remove(path, ec);
  state.counters["target_s"] = kArtifactLoadTarget_s;
}

// ---------------------------------------------------------------------------
// 4a. Growth with area: find1 tiled nx x ny into one building.

// Wall cells from an edge of the tile inward, along a row (dx != 0) or a
// column (dy != 0); -1 if the line never reaches free space within the limit.
int wall_thickness(const OccupancyGrid& g, int x, int y, int dx, int dy) {
  for (int k = 0; k <= kMaxTileWallCells; ++k) {
    const int cx = x + k * dx, cy = y + k * dy;
    if (!g.in_bounds(cx, cy)) return -1;
    if (g.at(cx, cy) == CellState::kFree) return k;
    if (g.at(cx, cy) != CellState::kOccupied) return -1;
  }
  return -1;
}

// Start of the run of `width` consecutive positions (rows or columns) where
// both opposite edges are thin walls backed by free space, nearest the middle;
// -1 if none.
int door_position(const OccupancyGrid& g, bool horizontal_join, int width) {
  const int n = horizontal_join ? g.height_cells : g.width_cells;
  std::vector<bool> ok(static_cast<std::size_t>(n), false);
  for (int i = 0; i < n; ++i) {
    const int a = horizontal_join ? wall_thickness(g, g.width_cells - 1, i, -1, 0)    // right edge
                                  : wall_thickness(g, i, g.height_cells - 1, 0, -1);  // top edge
    const int b = horizontal_join ? wall_thickness(g, 0, i, 1, 0)                     // left edge
                                  : wall_thickness(g, i, 0, 0, 1);                    // bottom edge
    ok[static_cast<std::size_t>(i)] = a > 0 && b > 0;
  }
  int best = -1;
  for (int s = 0; s + width <= n; ++s) {
    bool all = true;
    for (int k = 0; k < width && all; ++k) all = ok[static_cast<std::size_t>(s + k)];
    if (all && (best < 0 || std::abs(2 * s + width - n) < std::abs(2 * best + width - n))) best = s;
  }
  return best;
}

OccupancyGrid tile_grid(const OccupancyGrid& tile, int nx, int ny) {
  OccupancyGrid out = tile;
  out.width_cells = tile.width_cells * nx;
  out.height_cells = tile.height_cells * ny;
  out.cells.assign(static_cast<std::size_t>(out.width_cells) * static_cast<std::size_t>(out.height_cells),
                   CellState::kOccupied);
  for (int ty = 0; ty < ny; ++ty)
    for (int tx = 0; tx < nx; ++tx)
      for (int y = 0; y < tile.height_cells; ++y)
        for (int x = 0; x < tile.width_cells; ++x)
          out.cells[out.index(tx * tile.width_cells + x, ty * tile.height_cells + y)] = tile.at(x, y);

  const int door = std::max(1, static_cast<int>(std::ceil(kTileDoorWidth_m / tile.resolution_m - 1e-9)));
  const int row = door_position(tile, true, door), col = door_position(tile, false, door);
  // Clear the wall cells between the free cells of two neighbouring tiles.
  auto open = [&](int x0, int y0, int dx, int dy) {
    for (int cx = x0, cy = y0; out.in_bounds(cx, cy) && out.at(cx, cy) != CellState::kFree; cx += dx, cy += dy)
      out.cells[out.index(cx, cy)] = CellState::kFree;
  };
  for (int ty = 0; ty < ny; ++ty)
    for (int tx = 0; tx < nx; ++tx) {
      const int x0 = tx * tile.width_cells, y0 = ty * tile.height_cells;
      if (tx + 1 < nx && row >= 0) {
        for (int k = 0; k < door; ++k) {
          const int y = y0 + row + k;
          int x = x0 + tile.width_cells - 1;
          while (out.at(x, y) != CellState::kFree) --x;  // last free cell of the left tile
          open(x + 1, y, 1, 0);
        }
      }
      if (ty + 1 < ny && col >= 0) {
        for (int k = 0; k < door; ++k) {
          const int x = x0 + col + k;
          int y = y0 + tile.height_cells - 1;
          while (out.at(x, y) != CellState::kFree) --y;  // last free cell of the lower tile
          open(x, y + 1, 0, 1);
        }
      }
    }
  return out;
}

void BM_CompileTiledFind1(benchmark::State& state) {
  const int nx = static_cast<int>(state.range(0)), ny = static_cast<int>(state.range(1));
  LoadedMap map;
  try {
    const LoadedMap tile = load_map(find1_map_path(), OctomapProjection{});
    map.grid = tile_grid(tile.grid, nx, ny);
    map.source_path = tile.source_path;
    map.content_hash = tile.content_hash;
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  const Scenario scenario = default_scenario(find1_map_path());
  NullProgress progress;
  run_compile(state,
              [&](CompileReport& report) { return compile_map(map, scenario, CompileOptions{}, progress, &report); });
  state.counters["tiles_x"] = nx;
  state.counters["tiles_y"] = ny;
}

// ---------------------------------------------------------------------------
// 4b. Growth with node count: find1 at smaller node spacings.

void BM_CompileFind1NodeSpacing(benchmark::State& state, double spacing_m) {
  Scenario scenario;
  LoadedMap map;
  try {
    scenario = load_scenario(find1_scenario_path());
    map = load_map(scenario.map_path, OctomapProjection{});
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  scenario.parameters.graph.node_spacing_m = spacing_m;
  NullProgress progress;
  run_compile(state,
              [&](CompileReport& report) { return compile_map(map, scenario, CompileOptions{}, progress, &report); });
  state.counters["node_spacing_m"] = spacing_m;
}

std::string format_spacing(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", s);
  return buf;
}

void register_benchmarks() {
  benchmark::RegisterBenchmark("BM_CompileFind1", BM_CompileFind1)->Unit(benchmark::kMillisecond)->UseRealTime();

  benchmark::RegisterBenchmark("BM_LoadArtifactFind1", BM_LoadArtifactFind1)
      ->Unit(benchmark::kMicrosecond)
      ->UseRealTime();

  const std::vector<SharedMap> shared = discover_shared_maps();
  if (shared.empty()) {
    benchmark::RegisterBenchmark("BM_CompileLargestSharedMap",
                                 [](benchmark::State& state) {
                                   for (auto _ : state) {
                                   }
                                   state.SkipWithError(("no loadable *.yaml map under " + kSharedMapsDir).c_str());
                                 })
        ->Iterations(1)
        ->Repetitions(1);
  } else {
    const auto largest = std::max_element(shared.begin(), shared.end(),
                                          [](const SharedMap& a, const SharedMap& b) { return a.cells < b.cells; });
    const SharedMap big = *largest;
    benchmark::RegisterBenchmark("BM_CompileLargestSharedMap",
                                 [big](benchmark::State& state) {
                                   compile_shared_map(state, big);
                                   state.counters["target_s"] = kSharedMapCompileTarget_s;
                                 })
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime()
        ->Iterations(1);
    // Every shared map. No fixed iteration count: Google Benchmark starts with
    // one iteration and repeats only maps that take less than --benchmark_min_time,
    // so the slow ones run once per repetition and the fast ones average out noise.
    for (const SharedMap& m : shared) {
      benchmark::RegisterBenchmark(("BM_CompileSharedMap/" + m.name).c_str(),
                                   [m](benchmark::State& state) {
                                     compile_shared_map(state, m);
                                     state.counters["target_s"] = kSharedMapCompileTarget_s;
                                   })
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
    }
  }

  benchmark::RegisterBenchmark("BM_CompileTiledFind1", BM_CompileTiledFind1)
      ->ArgNames({"x", "y"})
      ->Args({1, 1})
      ->Args({2, 1})
      ->Args({2, 2})
      ->Args({3, 2})
      ->Args({4, 2})
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();

  for (double s : {3.0, 2.0, 1.5, 1.0, 0.75, 0.5}) {
    benchmark::RegisterBenchmark(("BM_CompileFind1NodeSpacing/" + format_spacing(s)).c_str(),
                                 [s](benchmark::State& state) { BM_CompileFind1NodeSpacing(state, s); })
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
  }
}

}  // namespace
}  // namespace foresight

int main(int argc, char** argv) {
  return foresight::bench::benchmark_main(argc, argv, [] {
    benchmark::AddCustomContext("foresight_compile_threads", std::to_string(foresight::CompileOptions{}.threads));
    benchmark::AddCustomContext("foresight_shared_maps_dir", foresight::kSharedMapsDir);
    benchmark::AddCustomContext("foresight_tile_door_width_m", std::to_string(foresight::kTileDoorWidth_m));
    foresight::register_benchmarks();
  });
}
