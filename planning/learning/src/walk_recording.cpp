#include "foresight/planning/learning/walk_recording.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <system_error>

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

std::vector<std::string_view> split_fields(std::string_view line) {
  std::vector<std::string_view> out;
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

// A header names columns: none of its fields is a number (a data row of
// either layout has at least the time and the coordinates).
bool looks_like_header(const std::vector<std::string_view>& fields) {
  for (std::string_view f : fields) {
    double v = 0.0;
    const char* begin = f.data();
    const char* end = f.data() + f.size();
    if (begin != end && *begin == '+') ++begin;
    const auto [ptr, ec] = std::from_chars(begin, end, v);
    if (!f.empty() && ec == std::errc() && ptr == end) return false;
  }
  return true;
}

// Column indices of time, id, x, y.
struct Columns {
  std::array<std::size_t, 4> index{0, 1, 2, 3};
  std::size_t needed() const { return 1 + std::max({index[0], index[1], index[2], index[3]}); }
};

constexpr std::array<const char*, 4> kColumnNames{"time", "id", "x", "y"};

Columns columns_from_header(const std::vector<std::string_view>& fields, const std::string& file, std::size_t row) {
  const std::array<std::vector<std::string>, 4> aliases{
      {{"t", "time", "time_s"}, {"person_id", "track_id", "id"}, {"x", "x_m"}, {"y", "y_m"}}};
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
              "two columns name the " + std::string(kColumnNames[k]) + " ('" + std::string(fields[i]) + "')");
        }
        found[k] = true;
        c.index[k] = i;
      }
    }
  }
  for (std::size_t k = 0; k < 4; ++k) {
    if (!found[k]) {
      throw InputError(file, "row " + std::to_string(row) + ": header",
                       "no " + std::string(kColumnNames[k]) + " column (expected t,person_id,x,y; see docs/habits.md)");
    }
  }
  return c;
}

double number(std::string_view field, const std::string& file, std::size_t row, const char* column, double limit) {
  double v = 0.0;
  const char* begin = field.data();
  const char* end = field.data() + field.size();
  if (begin != end && *begin == '+') ++begin;
  const auto [ptr, ec] = std::from_chars(begin, end, v);
  if (field.empty() || ec != std::errc() || ptr != end) {
    throw InputError(file, "row " + std::to_string(row) + ": " + column,
                     "'" + std::string(field.substr(0, 40)) + "' is not a number");
  }
  if (!std::isfinite(v) || std::abs(v) > limit) {
    throw InputError(file, "row " + std::to_string(row) + ": " + column,
                     "'" + std::string(field.substr(0, 40)) + "' is out of range (|value| <= " +
                         (limit >= 1e9 ? std::string("1e12") : std::string("1e6")) + ")");
  }
  return v;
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

}  // namespace

WalkRecording parse_walk_csv(std::string_view text, const std::string& file) {
  WalkRecording out;
  out.files.push_back(file);
  std::map<std::string, std::size_t, std::less<>> track_of_id;
  Columns columns;
  bool layout_known = false;
  std::size_t row = 0;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t newline = text.find('\n', start);
    const std::string_view line =
        trim(text.substr(start, newline == std::string_view::npos ? std::string_view::npos : newline - start));
    start = newline == std::string_view::npos ? text.size() + 1 : newline + 1;
    ++row;
    if (line.empty() || line.front() == '#') continue;
    const std::vector<std::string_view> fields = split_fields(line);
    if (!layout_known) {
      layout_known = true;
      if (looks_like_header(fields)) {
        columns = columns_from_header(fields, file, row);
        continue;
      }
    }
    if (fields.size() < columns.needed()) {
      throw InputError(file, "row " + std::to_string(row),
                       std::to_string(fields.size()) + " columns, expected at least " +
                           std::to_string(columns.needed()) + " (time, id, x, y)");
    }
    if (++out.rows > kMaxWalkCsvRows) {
      throw InputError(file, "row " + std::to_string(row), "more than " + std::to_string(kMaxWalkCsvRows) + " rows");
    }
    const double t = number(fields[columns.index[0]], file, row, "time", kMaxAbsTimeS);
    const std::string_view id = fields[columns.index[1]];
    if (id.empty()) throw InputError(file, "row " + std::to_string(row) + ": id", "is empty");
    const double x = number(fields[columns.index[2]], file, row, "x", kMaxAbsCoordinateM);
    const double y = number(fields[columns.index[3]], file, row, "y", kMaxAbsCoordinateM);
    auto it = track_of_id.find(id);
    if (it == track_of_id.end()) {
      it = track_of_id.emplace(std::string(id), out.tracks.size()).first;
      out.tracks.push_back(RecordedTrack{file, std::string(id), {}});
    }
    RecordedTrack& track = out.tracks[it->second];
    if (!track.samples.empty() && t < track.samples.back().time_s) {
      throw InputError(file, "row " + std::to_string(row) + ": time",
                       "goes backwards within track '" + std::string(id.substr(0, 40)) + "'");
    }
    track.samples.push_back(WalkSample{t, Point2{x, y}});
  }
  out.spans.push_back(spans_of_tracks(out).begin()->second);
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

WalkRecording read_walk_csv(const std::vector<std::string>& paths) {
  WalkRecording all;
  for (const std::string& path : paths) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, "", "cannot open the trajectory file");
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) throw InputError(path, "", "cannot read the trajectory file");
    WalkRecording one = parse_walk_csv(text.str(), path);
    all.files.push_back(path);
    all.spans.push_back(one.spans.front());
    all.rows += one.rows;
    for (RecordedTrack& t : one.tracks) all.tracks.push_back(std::move(t));
  }
  return all;
}

}  // namespace foresight
