#pragma once
// A learned tabular policy (dissertation 3.4, 4.3.2, 5.4.2): one value Q(s, a)
// per state-action pair, for states that are dense indices 0..S-1 and where
// every state has its own number of actions 0..A(s)-1 (a graph node has as
// many move actions as neighbours). The state space itself (relative grid
// offsets in chapter 4, (robot node, predicted node) in chapter 5) is the
// caller's business; the manifest of the file says which one a table uses.
//
// Storage: per-state offsets into one flat array of f64 values, so a lookup is
// two loads and a robot decision is a scan over A(s) values.
//
// Files (docs/q-table-format.md): several named tables plus a key/value
// manifest, versioned and CRC-32 checksummed, written atomically; the loader
// rejects a wrong magic, a wrong version, truncation and any flipped byte with
// a QTableFileError whose code names the failure.
#include <cstddef>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace foresight {

class QTable {
 public:
  // An empty table (0 states).
  QTable() = default;
  // One row per entry of action_counts, every value = initial_value. Throws
  // std::invalid_argument for a negative action count.
  QTable(const std::vector<int>& action_counts, double initial_value);

  int state_count() const { return static_cast<int>(offsets_.size()) - 1; }
  int action_count(int state) const {
    return static_cast<int>(offsets_[static_cast<std::size_t>(state) + 1] - offsets_[static_cast<std::size_t>(state)]);
  }
  std::size_t pair_count() const { return values_.size(); }

  // Index of (state, action) in values(); requires 0 <= action < action_count(state).
  std::size_t pair_index(int state, int action) const {
    return offsets_[static_cast<std::size_t>(state)] + static_cast<std::size_t>(action);
  }
  double value(int state, int action) const { return values_[pair_index(state, action)]; }
  void set_value(int state, int action, double v) { values_[pair_index(state, action)] = v; }

  // The action with the highest value; ties go to the lowest index (so a fresh
  // table picks action 0). -1 for a state without actions. NaN values never win.
  int greedy_action(int state) const;

  // Raw access for the learner and the file writer: values of state s are
  // values()[offsets()[s] .. offsets()[s + 1]).
  const std::vector<std::size_t>& offsets() const { return offsets_; }
  const std::vector<double>& values() const { return values_; }
  std::vector<double>& mutable_values() { return values_; }

  friend bool operator==(const QTable& a, const QTable& b) {
    return a.offsets_ == b.offsets_ && a.values_ == b.values_;
  }
  friend bool operator!=(const QTable& a, const QTable& b) { return !(a == b); }

 private:
  std::vector<std::size_t> offsets_{0};  // size state_count() + 1, offsets_[0] == 0
  std::vector<double> values_;
};

// ---- files ------------------------------------------------------------------

constexpr std::uint32_t kQTableFormatVersion = 1;

struct NamedQTable {
  std::string name;  // unique within a file, e.g. the start destination
  QTable table;
};

struct QTableFile {
  // Free-form description: state space, actions, learning parameters, seeds.
  // Suggested keys: "state_space", "actions", "alpha", "gamma", "lambda",
  // "epsilon_schedule", "episodes", "seed", "map_source_hash".
  std::map<std::string, std::string> manifest;
  std::vector<NamedQTable> tables;  // in file order

  // The table called `name`, or nullptr.
  const QTable* find(const std::string& name) const;
};

enum class QTableFileErrorCode {
  kCannotOpen,
  kNotAQTableFile,  // wrong magic
  kWrongVersion,
  kTruncated,
  kChecksumMismatch,
  kMalformed,  // checksum fine but contents inconsistent (a writer bug)
  kCannotWrite,
};

class QTableFileError : public std::runtime_error {
 public:
  QTableFileError(QTableFileErrorCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
  QTableFileErrorCode code() const { return code_; }

 private:
  QTableFileErrorCode code_;
};

// The file as bytes, and back. decode_q_tables throws QTableFileError (never
// kCannotOpen / kCannotWrite); `source` (a path) starts every message.
// encode throws QTableFileError(kCannotWrite) for duplicate or empty table names.
std::string encode_q_tables(const QTableFile& file);
QTableFile decode_q_tables(const std::string& bytes, const std::string& source);

// Atomic write (temp file + rename); throws QTableFileError(kCannotWrite).
void save_q_tables(const QTableFile& file, const std::string& path);
// Throws QTableFileError; the message starts with the path.
QTableFile load_q_tables(const std::string& path);

}  // namespace foresight
