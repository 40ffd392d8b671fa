#include "walk_inputs.hpp"

#include <stdexcept>

#include "bench_cli.hpp"
#include "cli_common.hpp"
#include "foresight/runtime/core/input_error.hpp"

namespace foresight::cli {

WalkReadOptions walk_read_options(const std::string& format_option, const std::string& format,
                                  const std::string& fps_option, const std::optional<std::string>& fps) {
  WalkReadOptions options;
  try {
    options.layout = walk_layout_from_string(format);
  } catch (const std::invalid_argument& e) {
    throw UsageError("--" + format_option + ": " + e.what());
  }
  if (fps) {
    options.fps = parse_non_negative(fps_option, *fps);
    if (!(*options.fps > 0.0)) throw UsageError("--" + fps_option + " must be > 0");
  }
  return options;
}

nlohmann::ordered_json walk_layouts_json(const WalkRecording& recording) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (std::size_t f = 0; f < recording.files.size() && f < recording.layouts.size(); ++f) {
    out.push_back({{"file", recording.files[f]},
                   {"layout", to_string(recording.layouts[f].layout)},
                   {"detected", recording.layouts[f].detected}});
  }
  return out;
}

std::string walk_layouts_report(const WalkRecording& recording) {
  std::string out;
  for (std::size_t f = 0; f < recording.files.size() && f < recording.layouts.size(); ++f) {
    const WalkFileLayout& l = recording.layouts[f];
    out += recording.files[f] + ": " + to_string(l.layout) + " layout (" +
           (l.detected ? "detected: " + l.reason : std::string("--format")) + ")\n";
  }
  return out;
}

std::size_t check_walks_in_frame(const WalkRecording& recording, const CompiledMap& map) {
  std::size_t all_outside = 0;
  for (const std::string& file : recording.files) {
    std::size_t total = 0, outside = 0;
    for (const RecordedTrack& t : recording.tracks) {
      if (t.file != file) continue;
      for (const WalkSample& s : t.samples) {
        ++total;
        const CellCoord c = map.grid.cell_of(s.position);
        if (!map.grid.in_bounds(c.x, c.y) || map.grid.at(c.x, c.y) != CellState::kFree) ++outside;
      }
    }
    if (total == 0) throw InputError(file, "", "no samples (expected rows of time, id, x, y)");
    if (2 * outside > total) {
      throw InputError(file, "x, y",
                       std::to_string(outside) + " of " + std::to_string(total) +
                           " samples lie outside the map's free space: is the recording in the map's frame?");
    }
    all_outside += outside;
  }
  return all_outside;
}

namespace {

// The tracks whose first sample lies inside [from_s, until_s) (or outside it).
WalkRecording tracks_by_start(const WalkRecording& recording, double from_s, double until_s, bool inside) {
  WalkRecording out;
  out.files = recording.files;
  out.spans = recording.spans;
  out.extents = recording.extents;
  out.layouts = recording.layouts;
  for (const RecordedTrack& t : recording.tracks) {
    if (t.samples.empty()) continue;
    const double start = t.samples.front().time_s;
    if ((start >= from_s && start < until_s) != inside) continue;
    out.rows += t.samples.size();
    out.tracks.push_back(t);
  }
  if (out.tracks.empty()) {
    throw InputError(recording.files.empty() ? std::string() : recording.files.front(), "time",
                     std::string(inside ? "no track starts between " : "every track starts between ") +
                         std::to_string(from_s) + " s and " + std::to_string(until_s) + " s");
  }
  return out;
}

}  // namespace

WalkRecording tracks_starting_between(const WalkRecording& recording, double from_s, double until_s) {
  return tracks_by_start(recording, from_s, until_s, true);
}

WalkRecording tracks_starting_outside(const WalkRecording& recording, double from_s, double until_s) {
  return tracks_by_start(recording, from_s, until_s, false);
}

sim::RecordedWalks replayable_walks(const WalkRecording& recording) {
  sim::RecordedWalks out;
  for (const RecordedTrack& t : recording.tracks) {
    if (t.samples.size() < 2 || !(t.samples.back().time_s > t.samples.front().time_s)) continue;
    sim::RecordedWalk w;
    for (const WalkSample& s : t.samples) {
      w.time_s.push_back(s.time_s - t.samples.front().time_s);
      w.positions.push_back(s.position);
    }
    out.walks.push_back(std::move(w));
  }
  if (out.walks.empty()) {
    throw InputError(recording.files.empty() ? std::string() : recording.files.front(), "",
                     "no track with two samples or more to replay");
  }
  return out;
}

}  // namespace foresight::cli
