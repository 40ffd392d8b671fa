#pragma once
// Recorded walks of people: text files of timestamped positions, one row per
// sample, read for learning habits (docs/habits.md).
//
// Four layouts (WalkLayout), chosen by WalkReadOptions::layout or detected
// from the file's first data lines (detect_walk_layout):
// * THÖR (no header): `time_s, track_id, x_m, y_m[, more columns]`; the
//   columns after the fourth (speed, heading) are ignored.
// * Generic (a header line naming the columns, in any order, extra columns
//   ignored): `t` (or `time`, `time_s`), `person_id` (or `track_id`, `id`,
//   `ped_id`), `x` (or `x_m`), `y` (or `y_m`).
// * Frames: `frame, id, x, y`, with or without a header (`frame` or
//   `frame_id` names the frame column); time = frame / fps.
// * ETH/UCY obsmat: whitespace-separated `frame ped_id x z y vx vz vy` in
//   world metres (z and the velocities are ignored); time = frame / fps.
// Fields are separated by commas, or by spaces and tabs on a line without a
// comma. Positions are metres in the map's frame. Blank lines and lines
// starting with '#' are skipped. Within one track the time must not go
// backwards (rows of different tracks may interleave). Every problem throws
// InputError(file, "row N: <column>", problem), N counted from 1 over the
// file's lines.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "foresight/runtime/core/point2.hpp"

namespace foresight {

struct WalkSample {
  double time_s = 0.0;
  Point2 position;
};

struct RecordedTrack {
  std::string file;                 // the CSV it came from
  std::string id;                   // the track (person) id as written in the file
  std::vector<WalkSample> samples;  // in time order
};

enum class WalkLayout { kThor, kGeneric, kFrames, kObsmat };

// The layout's name as --format spells it: thor, generic, frames, obsmat.
const char* to_string(WalkLayout layout);
// The layout a --format value names; empty for "auto" (detect); throws
// std::invalid_argument listing the names for anything else.
std::optional<WalkLayout> walk_layout_from_string(const std::string& name);

struct WalkReadOptions {
  std::optional<WalkLayout> layout;  // empty: detect from the file (detect_walk_layout)
  std::optional<double> fps;         // frames per second: the frame layouts need it
};

// How a file was read: its layout, and whether that was detected.
struct WalkFileLayout {
  WalkLayout layout = WalkLayout::kThor;
  bool detected = true;
  std::string reason;  // why, for the user: "a header naming t, person_id, x, y", ...
};

// The layout of a file from its first data lines: a header line naming the
// columns (no field a number) is generic, or frames when it names a frame
// column and no time; a comma-free line of 8 numbers is obsmat; with a
// frame rate given (options.fps), 4 fields whose first is a whole number on
// each of the first 20 data lines are frames; anything else is THÖR (so a
// file read as THÖR before frames were read still is, unless --fps says its
// first column counts frames). Throws InputError for a file with no data line.
WalkFileLayout detect_walk_layout(std::string_view text, const std::string& file, const WalkReadOptions& options = {});

// When a file's recording began and ended: its earliest and latest sample.
// A track that starts at the beginning was already under way (censored), and
// one that ends at the end was cut by the recording, not by the person.
struct RecordingSpan {
  double first_s = 0.0;
  double last_s = 0.0;
};

struct WalkRecording {
  std::vector<std::string> files;
  std::vector<WalkFileLayout> layouts;  // one per file, as it was read
  std::vector<RecordingSpan> spans;     // one per file, kept when tracks are filtered
  // One per file: the area it recorded (recorded_extent, view_edge.hpp),
  // kept when tracks are filtered.
  std::vector<std::vector<double>> extents;
  std::vector<RecordedTrack> tracks;  // by file, then by first appearance
  std::size_t rows = 0;
};

// Per track, the span of the file it came from: the kept span, or for a
// recording assembled without spans, the span of that file's tracks.
std::vector<RecordingSpan> track_spans(const WalkRecording& recording);
// Per track, the extent of its file: the kept one, or that of the file's tracks.
std::vector<std::vector<double>> track_extents(const WalkRecording& recording);

// Rows per file above which reading stops with an InputError (memory bound).
constexpr std::size_t kMaxWalkCsvRows = 20'000'000;

// Parses one file's text; `file` names it in errors and in the tracks.
// InputError also for a frame layout without options.fps, or an fps that is
// not a positive finite number.
WalkRecording parse_walk_csv(std::string_view text, const std::string& file, const WalkReadOptions& options = {});

// Reads and parses every file in order (tracks of different files stay apart
// even when their ids repeat). Throws InputError for a missing or unreadable file.
WalkRecording read_walk_csv(const std::vector<std::string>& paths, const WalkReadOptions& options = {});

}  // namespace foresight
