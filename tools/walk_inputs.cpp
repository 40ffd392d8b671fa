#include "walk_inputs.hpp"

#include "foresight/runtime/core/input_error.hpp"

namespace foresight::cli {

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
