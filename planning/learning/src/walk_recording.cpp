#include "foresight/planning/learning/walk_recording.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "foresight/planning/learning/view_edge.hpp"
#include "foresight/runtime/core/input_error.hpp"

namespace foresight {
namespace {

constexpr double kMaxAbsCoordinateM = 1e6;  // a map is never a thousand km across
constexpr double kMaxAbsTimeS = 1e12;

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

// Comma-separated fields, or, on a line without a comma, fields separated by
// runs of spaces and tabs (obsmat and the whitespace frame files).
std::vector<std::string_view> split_fields(std::string_view line) {
  std::vector<std::string_view> out;
  if (line.find(',') == std::string_view::npos) {
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
      const std::size_t from = i;
      while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
      if (i > from) out.push_back(line.substr(from, i - from));
    }
    if (out.empty()) out.emplace_back();
    return out;
  }
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    out.push_back(trim(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return out;
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  return out;
}

// The field as a number, or none.
std::optional<double> parse_number(std::string_view f) {
  double v = 0.0;
  const char* begin = f.data();
  const char* end = f.data() + f.size();
  if (begin != end && *begin == '+') ++begin;
  const auto [ptr, ec] = std::from_chars(begin, end, v);
  if (f.empty() || ec != std::errc() || ptr != end) return std::nullopt;
  return v;
}

// A header names columns: none of its fields is a number (a data row of
// any layout has at least the time or frame and the coordinates).
bool looks_like_header(const std::vector<std::string_view>& fields) {
  for (std::string_view f : fields) {
    if (parse_number(f)) return false;
  }
  return true;
}

// The data lines of a text, with their row numbers counted from 1 over every line.
class Lines {
 public:
  explicit Lines(std::string_view text) : text_(text) {}
  // The next line that is neither blank nor a '#' comment; false at the end.
  bool next(std::string_view& line, std::size_t& row) {
    while (start_ <= text_.size()) {
      const std::size_t newline = text_.find('\n', start_);
      line = trim(text_.substr(start_, newline == std::string_view::npos ? std::string_view::npos : newline - start_));
      start_ = newline == std::string_view::npos ? text_.size() + 1 : newline + 1;
      ++row_;
      if (line.empty() || line.front() == '#') continue;
      row = row_;
      return true;
    }
    return false;
  }

 private:
  std::string_view text_;
  std::size_t start_ = 0;
  std::size_t row_ = 0;
};

// Column indices of time (or frame), id, x, y.
struct Columns {
  std::array<std::size_t, 4> index{0, 1, 2, 3};
  std::size_t needed() const { return 1 + std::max({index[0], index[1], index[2], index[3]}); }
};

const std::array<std::string, 3> kTimeAliases{"t", "time", "time_s"};
const std::array<std::string, 2> kFrameAliases{"frame", "frame_id"};

// Whether a header names one of the aliases.
template <typename Aliases>
bool names_one_of(const std::vector<std::string_view>& fields, const Aliases& aliases) {
  for (std::string_view f : fields) {
    if (std::find(aliases.begin(), aliases.end(), lower(f)) != aliases.end()) return true;
  }
  return false;
}

// The columns a header names; `frames`: the first column is the frame, not the time.
Columns columns_from_header(const std::vector<std::string_view>& fields, const std::string& file, std::size_t row,
                            bool frames) {
  std::array<std::vector<std::string>, 4> aliases{
      {{}, {"person_id", "track_id", "id", "ped_id"}, {"x", "x_m"}, {"y", "y_m"}}};
  if (frames) {
    aliases[0].assign(kFrameAliases.begin(), kFrameAliases.end());
  } else {
    aliases[0].assign(kTimeAliases.begin(), kTimeAliases.end());
  }
  const std::array<const char*, 4> column_names{frames ? "frame" : "time", "id", "x", "y"};
  Columns c;
  std::array<bool, 4> found{false, false, false, false};
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const std::string name = lower(fields[i]);
    for (std::size_t k = 0; k < 4; ++k) {
      for (const std::string& alias : aliases[k]) {
        if (name != alias) continue;
        if (found[k]) {
          throw InputError(
              file, "row " + std::to_string(row) + ": header",
              "two columns name the " + std::string(column_names[k]) + " ('" + std::string(fields[i]) + "')");
        }
        found[k] = true;
        c.index[k] = i;
      }
    }
  }
  for (std::size_t k = 0; k < 4; ++k) {
    if (!found[k]) {
      throw InputError(file, "row " + std::to_string(row) + ": header",
                       "no " + std::string(column_names[k]) + " column (expected " +
                           (frames ? "frame,id,x,y" : "t,person_id,x,y") + "; see docs/habits.md)");
    }
  }
  return c;
}

double number(std::string_view field, const std::string& file, std::size_t row, const char* column, double limit) {
  const std::optional<double> v = parse_number(field);
  if (!v) {
    throw InputError(file, "row " + std::to_string(row) + ": " + column,
                     "'" + std::string(field.substr(0, 40)) + "' is not a number");
  }
  if (!std::isfinite(*v) || std::abs(*v) > limit) {
    throw InputError(file, "row " + std::to_string(row) + ": " + column,
                     "'" + std::string(field.substr(0, 40)) + "' is out of range (|value| <= " +
                         (limit >= 1e9 ? std::string("1e12") : std::string("1e6")) + ")");
  }
  return *v;
}

// A whole number written as one ("12", "7.0", "7.8000000e+02").
bool is_whole_number(std::string_view field) {
  const std::optional<double> v = parse_number(field);
  return v && std::isfinite(*v) && std::abs(*v) < 1e15 && std::floor(*v) == *v;
}

// Frame layouts number people with numbers, often written as "1.0000000e+00":
// a whole number becomes its digits, so that "1" and "1.0" are one person.
std::string person_id(std::string_view field) {
  if (!is_whole_number(field)) return std::string(field);
  return std::to_string(static_cast<long long>(*parse_number(field)));
}

// Each file's span as its tracks give it (an empty recording: its first
// file, or "", with an empty span).
std::map<std::string, RecordingSpan> spans_of_tracks(const WalkRecording& recording) {
  std::map<std::string, RecordingSpan> out;
  for (const RecordedTrack& t : recording.tracks) {
    if (t.samples.empty()) continue;  // a track's samples are in time order: front and back bound it
    auto [it, fresh] = out.emplace(t.file, RecordingSpan{t.samples.front().time_s, t.samples.back().time_s});
    it->second.first_s = std::min(it->second.first_s, t.samples.front().time_s);
    it->second.last_s = std::max(it->second.last_s, t.samples.back().time_s);
  }
  if (out.empty()) out.emplace(recording.files.empty() ? std::string() : recording.files.front(), RecordingSpan{});
  return out;
}

// Every sample position of a file's tracks.
std::vector<Point2> samples_of(const WalkRecording& recording, const std::string& file) {
  std::vector<Point2> out;
  for (const RecordedTrack& t : recording.tracks) {
    if (t.file != file) continue;
    for (const WalkSample& s : t.samples) out.push_back(s.position);
  }
  return out;
}

}  // namespace

const char* to_string(WalkLayout layout) {
  switch (layout) {
    case WalkLayout::kThor:
      return "thor";
    case WalkLayout::kGeneric:
      return "generic";
    case WalkLayout::kFrames:
      return "frames";
    case WalkLayout::kObsmat:
      return "obsmat";
  }
  return "?";
}

std::optional<WalkLayout> walk_layout_from_string(const std::string& name) {
  if (name == "auto") return std::nullopt;
  for (WalkLayout l : {WalkLayout::kThor, WalkLayout::kGeneric, WalkLayout::kFrames, WalkLayout::kObsmat}) {
    if (name == to_string(l)) return l;
  }
  throw std::invalid_argument("'" + name + "' must be auto, thor, generic, frames or obsmat");
}

WalkFileLayout detect_walk_layout(std::string_view text, const std::string& file, const WalkReadOptions& options) {
  constexpr std::size_t kFrameRowsChecked = 20;
  Lines lines(text);
  std::string_view line;
  std::size_t row = 0;
  if (!lines.next(line, row)) throw InputError(file, "", "no samples (expected rows of time, id, x, y)");
  const std::vector<std::string_view> first = split_fields(line);
  if (looks_like_header(first)) {
    if (names_one_of(first, kFrameAliases) && !names_one_of(first, kTimeAliases))
      return {WalkLayout::kFrames, true, "a header naming a frame column"};
    return {WalkLayout::kGeneric, true, "a header naming the columns"};
  }
  if (line.find(',') == std::string_view::npos && first.size() == 8)
    return {WalkLayout::kObsmat, true, "8 space-separated numbers a line"};
  bool frames = options.fps && first.size() == 4 && is_whole_number(first[0]);
  for (std::size_t checked = 1; frames && checked < kFrameRowsChecked && lines.next(line, row); ++checked) {
    const std::vector<std::string_view> fields = split_fields(line);
    frames = fields.size() == 4 && is_whole_number(fields[0]);
  }
  if (frames) return {WalkLayout::kFrames, true, "no header, 4 columns, whole numbers first, --fps"};
  return {WalkLayout::kThor, true, "no header, time in seconds first"};
}

WalkRecording parse_walk_csv(std::string_view text, const std::string& file, const WalkReadOptions& options) {
  WalkRecording out;
  out.files.push_back(file);
  WalkFileLayout layout;
  if (options.layout) {
    layout = WalkFileLayout{*options.layout, false, "--format"};
  } else {
    Lines probe(text);
    std::string_view unused;
    std::size_t unused_row = 0;
    // A file without data lines reads as no tracks (the caller's frame check names it).
    layout = probe.next(unused, unused_row) ? detect_walk_layout(text, file, options)
                                            : WalkFileLayout{WalkLayout::kThor, true, "no data line"};
  }
  out.layouts.push_back(layout);
  const bool frames = layout.layout == WalkLayout::kFrames || layout.layout == WalkLayout::kObsmat;
  double units_per_second = 1.0;  // the frame rate for frames, else seconds
  if (frames) {
    if (!options.fps) {
      throw InputError(file, "fps",
                       std::string("the ") + to_string(layout.layout) +
                           " layout counts time in frames: the frame rate is needed (--fps)");
    }
    if (!(*options.fps > 0.0 && std::isfinite(*options.fps) && *options.fps <= 1e6)) {
      throw InputError(file, "fps", "must be a number in (0, 1e6]");
    }
    units_per_second = *options.fps;
  }
  const char* time_column = frames ? "frame" : "time";
  std::map<std::string, std::size_t, std::less<>> track_of_id;
  Columns columns;
  if (layout.layout == WalkLayout::kObsmat) columns.index = {0, 1, 2, 4};  // frame ped_id x z y: y is the fifth
  const std::string expected = layout.layout == WalkLayout::kObsmat ? " (frame, ped_id, x, z, y)"
                               : frames                             ? " (frame, id, x, y)"
                                                                    : " (time, id, x, y)";
  bool first_line = true;
  Lines lines(text);
  std::string_view line;
  std::size_t row = 0;
  while (lines.next(line, row)) {
    const std::vector<std::string_view> fields = split_fields(line);
    if (first_line) {
      first_line = false;
      const bool header = looks_like_header(fields);
      if (layout.layout == WalkLayout::kGeneric && !header) {
        throw InputError(file, "row " + std::to_string(row) + ": header",
                         "the generic layout starts with a header naming t, person_id, x, y");
      }
      if (header && (layout.layout == WalkLayout::kGeneric || layout.layout == WalkLayout::kFrames)) {
        columns = columns_from_header(fields, file, row, layout.layout == WalkLayout::kFrames);
        continue;
      }
    }
    if (fields.size() < columns.needed()) {
      throw InputError(
          file, "row " + std::to_string(row),
          std::to_string(fields.size()) + " columns, expected at least " + std::to_string(columns.needed()) + expected);
    }
    if (++out.rows > kMaxWalkCsvRows) {
      throw InputError(file, "row " + std::to_string(row), "more than " + std::to_string(kMaxWalkCsvRows) + " rows");
    }
    const double t = number(fields[columns.index[0]], file, row, time_column, kMaxAbsTimeS) / units_per_second;
    const std::string_view id_field = fields[columns.index[1]];
    if (id_field.empty()) throw InputError(file, "row " + std::to_string(row) + ": id", "is empty");
    const std::string id = frames ? person_id(id_field) : std::string(id_field);
    const double x = number(fields[columns.index[2]], file, row, "x", kMaxAbsCoordinateM);
    const double y = number(fields[columns.index[3]], file, row, "y", kMaxAbsCoordinateM);
    auto it = track_of_id.find(id);
    if (it == track_of_id.end()) {
      it = track_of_id.emplace(id, out.tracks.size()).first;
      out.tracks.push_back(RecordedTrack{file, id, {}});
    }
    RecordedTrack& track = out.tracks[it->second];
    if (!track.samples.empty() && t < track.samples.back().time_s) {
      throw InputError(file, "row " + std::to_string(row) + ": " + time_column,
                       "goes backwards within track '" + id.substr(0, 40) + "'");
    }
    track.samples.push_back(WalkSample{t, Point2{x, y}});
  }
  out.spans.push_back(spans_of_tracks(out).begin()->second);
  out.extents.push_back(recorded_extent(samples_of(out, file)));
  return out;
}

std::vector<RecordingSpan> track_spans(const WalkRecording& recording) {
  std::map<std::string, RecordingSpan> by_file;
  for (std::size_t f = 0; f < recording.files.size() && f < recording.spans.size(); ++f) {
    by_file.emplace(recording.files[f], recording.spans[f]);
  }
  const std::map<std::string, RecordingSpan> fallback = spans_of_tracks(recording);  // files without a kept span
  std::vector<RecordingSpan> out;
  out.reserve(recording.tracks.size());
  for (const RecordedTrack& t : recording.tracks) {
    const auto kept = by_file.find(t.file);
    out.push_back(kept != by_file.end()    ? kept->second
                  : fallback.count(t.file) ? fallback.at(t.file)
                                           : RecordingSpan{});
  }
  return out;
}

std::vector<std::vector<double>> track_extents(const WalkRecording& recording) {
  std::map<std::string, std::vector<double>> by_file;
  for (std::size_t f = 0; f < recording.files.size() && f < recording.extents.size(); ++f) {
    by_file.emplace(recording.files[f], recording.extents[f]);
  }
  std::vector<std::vector<double>> out;
  out.reserve(recording.tracks.size());
  for (const RecordedTrack& t : recording.tracks) {
    auto it = by_file.find(t.file);
    if (it == by_file.end()) it = by_file.emplace(t.file, recorded_extent(samples_of(recording, t.file))).first;
    out.push_back(it->second);
  }
  return out;
}

WalkRecording read_walk_csv(const std::vector<std::string>& paths, const WalkReadOptions& options) {
  WalkRecording all;
  for (const std::string& path : paths) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, "", "cannot open the trajectory file");
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) throw InputError(path, "", "cannot read the trajectory file");
    WalkRecording one = parse_walk_csv(text.str(), path, options);
    all.files.push_back(path);
    all.layouts.push_back(one.layouts.front());
    all.spans.push_back(one.spans.front());
    all.extents.push_back(std::move(one.extents.front()));
    all.rows += one.rows;
    for (RecordedTrack& t : one.tracks) all.tracks.push_back(std::move(t));
  }
  return all;
}

}  // namespace foresight
