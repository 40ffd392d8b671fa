// decode_q_tables(): a Q-table file (.fsq) from bytes. As for the compiled
// map, an input the decoder rejects only for its payload size or CRC-32
// (kTruncated, kChecksumMismatch) is decoded a second time with the size and
// CRC it would need, so the payload decoder sees the mutations. Seeds:
// tests/fixtures/fuzz/q_table/seed (fuzz/make_seeds.py trains them).
// Bad input: QTableFileError, never kCannotOpen / kCannotWrite (q_table.hpp).
#include <cstddef>
#include <cstdint>
#include <string>

#include "foresight/runtime/core/checksum.hpp"
#include "foresight/runtime/core/q_table.hpp"
#include "fuzz_support.hpp"

namespace {

constexpr std::size_t kHeaderBytes = 32;  // docs/q-table-format.md

int decode(const std::string& bytes) {
  using foresight::QTableFileErrorCode;
  try {
    const foresight::QTableFile file = foresight::decode_q_tables(bytes, "input.fsq");
    for (const auto& t : file.tables) {
      if (t.table.offsets().empty() || t.table.offsets().back() != t.table.pair_count()) {
        foresight::fuzz::finding("decode_q_tables returned an inconsistent table");
      }
    }
    return -1;
  } catch (const foresight::QTableFileError& e) {
    foresight::fuzz::rejected(e);
    if (e.code() == QTableFileErrorCode::kCannotOpen || e.code() == QTableFileErrorCode::kCannotWrite) {
      foresight::fuzz::finding(std::string("decode_q_tables threw an unexpected code: ") + e.what());
    }
    return static_cast<int>(e.code());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using foresight::QTableFileErrorCode;
  std::string bytes(reinterpret_cast<const char*>(data), size);
  const int code = decode(bytes);
  if (bytes.size() < kHeaderBytes || (code != static_cast<int>(QTableFileErrorCode::kTruncated) &&
                                      code != static_cast<int>(QTableFileErrorCode::kChecksumMismatch))) {
    return 0;
  }
  foresight::fuzz::put_le(bytes, 16, bytes.size() - kHeaderBytes, 8);
  std::uint32_t crc = foresight::crc32(bytes.data(), 24);
  crc = foresight::crc32(bytes.data() + 28, 4, crc);
  crc = foresight::crc32(bytes.data() + kHeaderBytes, bytes.size() - kHeaderBytes, crc);
  foresight::fuzz::put_le(bytes, 24, crc, 4);
  (void)decode(bytes);
  return 0;
}
