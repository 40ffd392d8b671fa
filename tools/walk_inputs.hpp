#pragma once
// Recorded walks given on the command line (learn-habits, find-bench
// --replay): read, checked against the map's frame, and turned into the
// simulator's replayable walks.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "foresight/planning/learning/walk_recording.hpp"
#include "foresight/runtime/core/compiled_map.hpp"
#include "foresight/runtime/sim/recorded_walks.hpp"

namespace foresight::cli {

// --format (auto, thor, generic, frames, obsmat) and --fps as the reader
// takes them; UsageError naming `format_option` or `fps_option` for a bad value.
WalkReadOptions walk_read_options(const std::string& format_option, const std::string& format,
                                  const std::string& fps_option, const std::optional<std::string>& fps);

// One line per file: "FILE: LAYOUT layout (detected: why)" or "(--format)".
std::string walk_layouts_report(const WalkRecording& recording);
// Per file, {file, layout, detected}: the JSON's "layouts".
nlohmann::ordered_json walk_layouts_json(const WalkRecording& recording);

// InputError(file, "x, y", ...) when more than half of a file's samples lie
// outside the map's free cells (a recording in another frame is the usual
// mistake), or when a file has no samples. Returns how many samples, over
// every file, lie outside the free cells.
std::size_t check_walks_in_frame(const WalkRecording& recording, const CompiledMap& map);

// The tracks whose first sample lies in [from_s, until_s) (a split of a
// recording by time: learn on the early tracks, replay the late ones).
// InputError naming the first file when no track is left.
WalkRecording tracks_starting_between(const WalkRecording& recording, double from_s, double until_s);
// The other tracks: those whose first sample lies outside [from_s, until_s)
// (learn on every block of a recording but one, replay that one). InputError
// as above.
WalkRecording tracks_starting_outside(const WalkRecording& recording, double from_s, double until_s);

// Every track with at least two samples and a positive duration, times
// rebased to its first sample. InputError naming the first file when none is left.
sim::RecordedWalks replayable_walks(const WalkRecording& recording);

}  // namespace foresight::cli
