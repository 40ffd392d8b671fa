// QTable lookups and the Q-table file: round trip, and rejection of a wrong
// magic, a wrong version, truncation and every flipped byte.
#include "foresight/runtime/core/q_table.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include "foresight/runtime/core/checksum.hpp"
#include "test_paths.hpp"

namespace foresight {
namespace {

namespace fs = std::filesystem;

QTableFile small_file() {
  QTableFile f;
  f.manifest = {{"state_space", "robot_node x predicted_node"}, {"alpha", "0.1"}, {"seed", "42"}};
  QTable a({3, 1, 0, 2}, 0.0);
  a.set_value(0, 1, -2.5);
  a.set_value(0, 2, 7.25);
  a.set_value(1, 0, 1e300);
  a.set_value(3, 1, -0.0);
  QTable b({9}, -1.0);
  b.set_value(0, 4, 10000.0);
  f.tables = {{"desk", a}, {"coffee", b}};
  return f;
}

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

QTableFileErrorCode decode_error(const std::string& bytes) {
  try {
    decode_q_tables(bytes, "test");
  } catch (const QTableFileError& e) {
    return e.code();
  }
  ADD_FAILURE() << "decoded without error";
  return QTableFileErrorCode::kCannotOpen;
}

// Rewrites the CRC so that only the field under test is wrong.
void fix_crc(std::string& bytes) {
  std::uint32_t crc = crc32(bytes.data(), 24);
  crc = crc32(bytes.data() + 28, 4, crc);
  crc = crc32(bytes.data() + 32, bytes.size() - 32, crc);
  std::memcpy(&bytes[24], &crc, 4);
}

TEST(QTableTest, LayoutAndLookups) {
  QTable t({3, 1, 0, 2}, 0.5);
  EXPECT_EQ(t.state_count(), 4);
  EXPECT_EQ(t.pair_count(), 6u);
  EXPECT_EQ(t.action_count(0), 3);
  EXPECT_EQ(t.action_count(2), 0);
  EXPECT_EQ(t.pair_index(3, 1), 5u);
  EXPECT_DOUBLE_EQ(t.value(3, 1), 0.5);
  t.set_value(1, 0, -3.0);
  EXPECT_DOUBLE_EQ(t.values()[3], -3.0);
  EXPECT_THROW(QTable({2, -1}, 0.0), std::invalid_argument);
  EXPECT_EQ(QTable().state_count(), 0);
}

TEST(QTableTest, GreedyActionTiesGoToTheLowestIndex) {
  QTable t({4, 3, 0, 2}, 0.0);
  EXPECT_EQ(t.greedy_action(0), 0) << "all equal";
  t.set_value(0, 1, 2.0);
  t.set_value(0, 3, 2.0);
  EXPECT_EQ(t.greedy_action(0), 1) << "tie between 1 and 3";
  t.set_value(0, 3, 2.0000001);
  EXPECT_EQ(t.greedy_action(0), 3);
  t.set_value(1, 0, -5.0);
  t.set_value(1, 1, -1.0);
  t.set_value(1, 2, -1.0);
  EXPECT_EQ(t.greedy_action(1), 1) << "negative values";
  EXPECT_EQ(t.greedy_action(2), -1) << "no actions";
  t.set_value(3, 0, std::numeric_limits<double>::quiet_NaN());
  t.set_value(3, 1, -7.0);
  EXPECT_EQ(t.greedy_action(3), 1) << "NaN never wins";
}

TEST(QTableTest, FileRoundTrip) {
  const std::string dir = test::make_temp_dir("qtable");
  const std::string path = dir + "/policy.fsq";
  const QTableFile original = small_file();
  save_q_tables(original, path);
  const QTableFile loaded = load_q_tables(path);
  EXPECT_EQ(loaded.manifest, original.manifest);
  ASSERT_EQ(loaded.tables.size(), 2u);
  EXPECT_EQ(loaded.tables[0].name, "desk");
  EXPECT_EQ(loaded.tables[1].name, "coffee");
  EXPECT_EQ(loaded.tables[0].table, original.tables[0].table);
  EXPECT_EQ(loaded.tables[1].table, original.tables[1].table);
  ASSERT_NE(loaded.find("coffee"), nullptr);
  EXPECT_EQ(loaded.find("coffee")->greedy_action(0), 4);
  EXPECT_EQ(loaded.find("printer"), nullptr);
  EXPECT_TRUE(std::signbit(loaded.tables[0].table.value(3, 1))) << "bit-exact f64";
  // Deterministic bytes, no temporary file left behind.
  EXPECT_EQ(read_all(path), encode_q_tables(original));
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir)) files += entry.is_regular_file();
  EXPECT_EQ(files, 1);
  // An empty file (no tables, no manifest) round-trips too.
  const QTableFile empty = decode_q_tables(encode_q_tables(QTableFile{}), "empty");
  EXPECT_TRUE(empty.tables.empty());
  EXPECT_TRUE(empty.manifest.empty());
}

TEST(QTableTest, EveryFlippedByteIsRejected) {
  const std::string good = encode_q_tables(small_file());
  for (std::size_t i = 0; i < good.size(); ++i) {
    for (unsigned char mask : {0x01, 0x80, 0xFF}) {
      std::string bad = good;
      bad[i] = static_cast<char>(static_cast<unsigned char>(bad[i]) ^ mask);
      const QTableFileErrorCode code = decode_error(bad);
      if (i < 8) {
        EXPECT_EQ(code, QTableFileErrorCode::kNotAQTableFile) << "byte " << i;
      } else if (i < 12) {
        EXPECT_EQ(code, QTableFileErrorCode::kWrongVersion) << "byte " << i;
      } else if (i >= 16 && i < 24) {
        EXPECT_EQ(code, QTableFileErrorCode::kTruncated) << "byte " << i;
      } else {
        EXPECT_EQ(code, QTableFileErrorCode::kChecksumMismatch) << "byte " << i;
      }
    }
  }
}

TEST(QTableTest, TruncationIsRejected) {
  const std::string good = encode_q_tables(small_file());
  for (std::size_t n = 0; n < good.size(); ++n) {
    const QTableFileErrorCode code = decode_error(good.substr(0, n));
    if (n < 8) {
      EXPECT_EQ(code, QTableFileErrorCode::kNotAQTableFile) << n;
    } else {
      EXPECT_EQ(code, QTableFileErrorCode::kTruncated) << n;
    }
  }
  EXPECT_EQ(decode_error(good + "x"), QTableFileErrorCode::kTruncated) << "padded";
}

TEST(QTableTest, WrongVersionAndWrongMagicAreNamed) {
  std::string v2 = encode_q_tables(small_file());
  const std::uint32_t version = kQTableFormatVersion + 1;
  std::memcpy(&v2[8], &version, 4);
  fix_crc(v2);
  try {
    decode_q_tables(v2, "policy.fsq");
    FAIL();
  } catch (const QTableFileError& e) {
    EXPECT_EQ(e.code(), QTableFileErrorCode::kWrongVersion);
    EXPECT_NE(std::string(e.what()).find("policy.fsq: Q-table format version 2"), std::string::npos) << e.what();
  }
  // A compiled map artifact is not a Q-table file.
  std::string map_like = encode_q_tables(small_file());
  std::memcpy(&map_like[0], "FSIGHTMP", 8);
  EXPECT_EQ(decode_error(map_like), QTableFileErrorCode::kNotAQTableFile);
}

TEST(QTableTest, InconsistentPayloadWithValidChecksumIsMalformed) {
  // Drop the last value (8 bytes) and fix up the sizes and the CRC: the value
  // count no longer matches the action counts.
  std::string bytes = encode_q_tables(small_file());
  bytes.resize(bytes.size() - 8);
  const std::uint64_t payload = bytes.size() - 32;
  std::memcpy(&bytes[16], &payload, 8);
  // The last table's values are `u64 count` + 8 remaining f64: set count = 8.
  const std::size_t len_pos = bytes.size() - 8 * 8 - 8;
  std::uint64_t n;
  std::memcpy(&n, &bytes[len_pos], 8);
  ASSERT_EQ(n, 9u);
  n = 8;
  std::memcpy(&bytes[len_pos], &n, 8);
  fix_crc(bytes);
  EXPECT_EQ(decode_error(bytes), QTableFileErrorCode::kMalformed);
}

TEST(QTableTest, WriterAndLoaderErrors) {
  QTableFile dup = small_file();
  dup.tables[1].name = "desk";
  EXPECT_THROW(encode_q_tables(dup), QTableFileError);
  QTableFile unnamed = small_file();
  unnamed.tables[0].name.clear();
  EXPECT_THROW(encode_q_tables(unnamed), QTableFileError);
  try {
    load_q_tables("/nonexistent/policy.fsq");
    FAIL();
  } catch (const QTableFileError& e) {
    EXPECT_EQ(e.code(), QTableFileErrorCode::kCannotOpen);
  }
  try {
    save_q_tables(small_file(), "/nonexistent/dir/policy.fsq");
    FAIL();
  } catch (const QTableFileError& e) {
    EXPECT_EQ(e.code(), QTableFileErrorCode::kCannotWrite);
  }
}

}  // namespace
}  // namespace foresight
