#include "foresight/runtime/core/q_table.hpp"

#include <cstring>
#include <fstream>
#include <iterator>
#include <set>

#include "core/binary_container.hpp"
#include "core/byte_stream.hpp"
#include "foresight/runtime/core/artifact.hpp"

namespace foresight {
namespace {

using detail::ByteReader;
using detail::ByteWriter;
using detail::MalformedPayload;

const detail::ContainerKind kQTableKind = {
    {'F', 'S', 'I', 'G', 'H', 'T', 'Q', 'T'},   kQTableFormatVersion,      kQTableFormatVersion,
    "not a foresight Q-table file (bad magic)", "Q-table format version ", "; retrain the policy"};

}  // namespace

QTable::QTable(const std::vector<int>& action_counts, double initial_value) {
  offsets_.reserve(action_counts.size() + 1);
  std::size_t total = 0;
  for (int n : action_counts) {
    if (n < 0) throw std::invalid_argument("QTable: negative action count");
    total += static_cast<std::size_t>(n);
    offsets_.push_back(total);
  }
  values_.assign(total, initial_value);
}

int QTable::greedy_action(int state) const {
  const std::size_t begin = offsets_[static_cast<std::size_t>(state)];
  const std::size_t end = offsets_[static_cast<std::size_t>(state) + 1];
  int best = -1;
  double best_value = 0.0;
  for (std::size_t i = begin; i < end; ++i) {
    const double v = values_[i];
    if (v != v) continue;              // NaN
    if (best < 0 || v > best_value) {  // strict: the first maximum wins
      best = static_cast<int>(i - begin);
      best_value = v;
    }
  }
  if (best < 0 && end > begin) best = 0;  // all NaN: still a valid action
  return best;
}

const QTable* QTableFile::find(const std::string& name) const {
  for (const auto& t : tables) {
    if (t.name == name) return &t.table;
  }
  return nullptr;
}

std::string encode_q_tables(const QTableFile& file) {
  if (!detail::host_is_little_endian()) {
    throw QTableFileError(QTableFileErrorCode::kCannotWrite, "big-endian hosts are not supported");
  }
  std::set<std::string> names;
  ByteWriter w;
  w.put<std::uint64_t>(file.manifest.size());
  for (const auto& [k, v] : file.manifest) {
    w.put_string(k);
    w.put_string(v);
  }
  w.put<std::uint64_t>(file.tables.size());
  for (const auto& named : file.tables) {
    if (named.name.empty()) throw QTableFileError(QTableFileErrorCode::kCannotWrite, "Q-table with an empty name");
    if (!names.insert(named.name).second) {
      throw QTableFileError(QTableFileErrorCode::kCannotWrite, "duplicate Q-table name '" + named.name + "'");
    }
    const QTable& t = named.table;
    std::vector<std::uint32_t> counts(static_cast<std::size_t>(t.state_count()));
    for (int s = 0; s < t.state_count(); ++s)
      counts[static_cast<std::size_t>(s)] = static_cast<std::uint32_t>(t.action_count(s));
    w.put_string(named.name);
    w.put_array(counts);
    w.put_array(t.values());
  }
  return detail::wrap_container(kQTableKind, w.bytes());
}

QTableFile decode_q_tables(const std::string& bytes, const std::string& source) {
  using Code = QTableFileErrorCode;
  const detail::OpenedContainer c = detail::open_container(kQTableKind, bytes, source);
  switch (c.status) {
    case detail::ContainerStatus::kOk:
      break;
    case detail::ContainerStatus::kBadMagic:
      throw QTableFileError(Code::kNotAQTableFile, c.message);
    case detail::ContainerStatus::kWrongVersion:
      throw QTableFileError(Code::kWrongVersion, c.message);
    case detail::ContainerStatus::kTruncated:
      throw QTableFileError(Code::kTruncated, c.message);
    case detail::ContainerStatus::kChecksumMismatch:
      throw QTableFileError(Code::kChecksumMismatch, c.message);
  }
  try {
    ByteReader r(c.payload, c.payload_size);
    QTableFile file;
    const std::size_t n_manifest = r.get_count(8);
    for (std::size_t i = 0; i < n_manifest; ++i) {
      std::string k = r.get_string();
      std::string v = r.get_string();
      if (!file.manifest.emplace(std::move(k), std::move(v)).second) throw MalformedPayload("duplicate manifest key");
    }
    const std::size_t n_tables = r.get_count(20);
    std::set<std::string> names;
    file.tables.reserve(n_tables);
    for (std::size_t i = 0; i < n_tables; ++i) {
      NamedQTable named;
      named.name = r.get_string();
      if (named.name.empty() || !names.insert(named.name).second)
        throw MalformedPayload("empty or duplicate table name");
      const auto counts = r.get_array<std::uint32_t>();
      std::vector<int> action_counts(counts.size());
      std::size_t total = 0;
      for (std::size_t s = 0; s < counts.size(); ++s) {
        if (counts[s] > 0x7fffffffu) throw MalformedPayload("action count out of range");
        action_counts[s] = static_cast<int>(counts[s]);
        total += counts[s];
      }
      auto values = r.get_array<double>();
      if (values.size() != total)
        throw MalformedPayload("table '" + named.name + "': value count != sum of action counts");
      named.table = QTable(action_counts, 0.0);
      named.table.mutable_values() = std::move(values);
      file.tables.push_back(std::move(named));
    }
    if (!r.at_end()) throw MalformedPayload("trailing bytes after the last table");
    return file;
  } catch (const MalformedPayload& e) {
    throw QTableFileError(Code::kMalformed, source + ": malformed payload: " + e.what());
  }
}

void save_q_tables(const QTableFile& file, const std::string& path) {
  std::string bytes;
  try {
    bytes = encode_q_tables(file);
  } catch (const QTableFileError& e) {
    throw QTableFileError(e.code(), path + ": " + e.what());
  }
  try {
    write_file_atomically(path, bytes);
  } catch (const ArtifactError& e) {
    throw QTableFileError(QTableFileErrorCode::kCannotWrite, e.what());
  }
}

QTableFile load_q_tables(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw QTableFileError(QTableFileErrorCode::kCannotOpen, path + ": cannot open Q-table file");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return decode_q_tables(bytes, path);
}

}  // namespace foresight
