#pragma once
// Little-endian binary encoding for the artifact. The reader bounds-checks
// every read, so a malformed payload throws instead of reading past the end.
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace foresight::detail {

class ByteWriter {
 public:
  template <typename T>
  void put(T value) {
    static_assert(std::is_arithmetic_v<T>);
    const auto* p = reinterpret_cast<const char*>(&value);
    bytes_.append(p, sizeof(T));
  }
  void put_string(const std::string& s) {
    put<std::uint32_t>(static_cast<std::uint32_t>(s.size()));
    bytes_.append(s);
  }
  template <typename T>
  void put_array(const std::vector<T>& values) {
    static_assert(std::is_arithmetic_v<T>);
    put<std::uint64_t>(values.size());
    if (!values.empty()) bytes_.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
  }
  // Run-length encoded: u64 count, u64 runs, runs x (T value, u32 length). For
  // per-cell tables, whose rows hold long runs of one value (free space, one node).
  template <typename T>
  void put_runs(const std::vector<T>& values) {
    static_assert(std::is_arithmetic_v<T>);
    put<std::uint64_t>(values.size());
    const std::size_t count_at = bytes_.size();
    put<std::uint64_t>(0);
    std::uint64_t runs = 0;
    for (std::size_t i = 0; i < values.size();) {
      std::size_t j = i + 1;
      while (j < values.size() && values[j] == values[i] && j - i < 0xFFFFFFFFu) ++j;
      put<T>(values[i]);
      put<std::uint32_t>(static_cast<std::uint32_t>(j - i));
      ++runs;
      i = j;
    }
    std::memcpy(&bytes_[count_at], &runs, sizeof(runs));
  }
  std::string& bytes() { return bytes_; }

 private:
  std::string bytes_;
};

struct MalformedPayload : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class ByteReader {
 public:
  ByteReader(const char* data, std::size_t size) : data_(data), size_(size) {}

  template <typename T>
  T get() {
    static_assert(std::is_arithmetic_v<T>);
    need(sizeof(T));
    T value;
    std::memcpy(&value, data_ + pos_, sizeof(T));
    pos_ += sizeof(T);
    return value;
  }
  std::string get_string() {
    const auto n = get<std::uint32_t>();
    need(n);
    std::string s(data_ + pos_, n);
    pos_ += n;
    return s;
  }
  template <typename T>
  std::vector<T> get_array() {
    const auto n = get<std::uint64_t>();
    if (n > (size_ - pos_) / sizeof(T)) throw MalformedPayload("array length exceeds section");
    std::vector<T> values(static_cast<std::size_t>(n));
    if (n) std::memcpy(values.data(), data_ + pos_, n * sizeof(T));
    pos_ += n * sizeof(T);
    return values;
  }
  // The inverse of ByteWriter::put_runs, run by run: `run(value, length)`
  // for each, `expected` values in all (the caller knows how many, so a
  // corrupt count cannot make it allocate).
  template <typename T, typename Run>
  void get_runs(std::size_t expected, Run run) {
    static_assert(std::is_arithmetic_v<T>);
    if (get<std::uint64_t>() != expected) throw MalformedPayload("run-length table size mismatch");
    const std::size_t runs = get_count(sizeof(T) + sizeof(std::uint32_t));
    std::size_t seen = 0;
    for (std::size_t r = 0; r < runs; ++r) {
      const T value = get<T>();
      const auto length = get<std::uint32_t>();
      if (length == 0 || length > expected - seen) throw MalformedPayload("bad run length");
      run(value, length);
      seen += length;
    }
    if (seen != expected) throw MalformedPayload("run-length table size mismatch");
  }
  // A count that must be plausible given the bytes left (each item >= min_item_bytes).
  std::size_t get_count(std::size_t min_item_bytes) {
    const auto n = get<std::uint64_t>();
    if (min_item_bytes > 0 && n > (size_ - pos_) / min_item_bytes) throw MalformedPayload("count exceeds section");
    return static_cast<std::size_t>(n);
  }
  // The same for a u32 count (lists inside a section).
  std::size_t get_count32(std::size_t min_item_bytes) {
    const auto n = get<std::uint32_t>();
    if (min_item_bytes > 0 && n > (size_ - pos_) / min_item_bytes) throw MalformedPayload("count exceeds section");
    return static_cast<std::size_t>(n);
  }
  bool at_end() const { return pos_ == size_; }

 private:
  void need(std::size_t n) const {
    if (n > size_ - pos_) throw MalformedPayload("read past end of section");
  }
  const char* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

}  // namespace foresight::detail
