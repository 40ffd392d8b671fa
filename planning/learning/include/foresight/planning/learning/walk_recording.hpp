#pragma once
// Recorded walks of people: CSV files of timestamped positions, one row per
// sample, read for learning habits (docs/habits.md).
//
// Two layouts, told apart by the first line:
// * THÖR (no header): `time_s, track_id, x_m, y_m[, more columns]`; the
//   columns after the fourth (speed, heading) are ignored.
// * Generic (a header line naming the columns, in any order, extra columns
//   ignored): `t` (or `time`, `time_s`), `person_id` (or `track_id`, `id`),
//   `x` (or `x_m`), `y` (or `y_m`).
// Positions are metres in the map's frame. Blank lines and lines starting
// with '#' are skipped. Within one track the time must not go backwards
// (rows of different tracks may interleave). Every problem throws
// InputError(file, "row N: <column>", problem), N counted from 1 over the
// file's lines.
#include <cstddef>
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

enum class WalkCsvLayout { kThor, kGeneric };

// When a file's recording began and ended: its earliest and latest sample.
// A track that starts at the beginning was already under way (censored), and
// one that ends at the end was cut by the recording, not by the person.
struct RecordingSpan {
  double first_s = 0.0;
  double last_s = 0.0;
};

struct WalkRecording {
  std::vector<std::string> files;
  std::vector<RecordingSpan> spans;   // one per file, kept when tracks are filtered
  std::vector<RecordedTrack> tracks;  // by file, then by first appearance
  std::size_t rows = 0;
};

// Per track, the span of the file it came from: the kept span, or for a
// recording assembled without spans, the span of that file's tracks.
std::vector<RecordingSpan> track_spans(const WalkRecording& recording);

// Rows per file above which reading stops with an InputError (memory bound).
constexpr std::size_t kMaxWalkCsvRows = 20'000'000;

// Parses one CSV's text; `file` names it in errors and in the tracks.
WalkRecording parse_walk_csv(std::string_view text, const std::string& file);

// Reads and parses every file in order (tracks of different files stay apart
// even when their ids repeat). Throws InputError for a missing or unreadable file.
WalkRecording read_walk_csv(const std::vector<std::string>& paths);

}  // namespace foresight
