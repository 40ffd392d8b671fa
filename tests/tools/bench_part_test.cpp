// The shared part of sharded benches: doubles that read back bit-exact, and
// the canonical arguments.
#include "bench_part.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

namespace foresight::cli {
namespace {

using json = nlohmann::ordered_json;

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(BenchPart, DoublesRoundTripBitExactThroughTheText) {
  std::vector<double> values = {0.0,
                                -0.0,
                                1.0 / 3.0,
                                0.1,
                                1e-310,  // subnormal
                                std::numeric_limits<double>::min(),
                                std::numeric_limits<double>::max(),
                                std::numeric_limits<double>::epsilon(),
                                123456789.123456789,
                                std::nextafter(1.0, 2.0)};
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> uniform(0.0, 3600.0);
  for (int i = 0; i < 2000; ++i) values.push_back(uniform(rng));
  for (int i = 0; i < 200; ++i) {
    std::uint64_t bits = rng();
    double v = 0.0;
    std::memcpy(&v, &bits, sizeof v);
    if (std::isfinite(v)) values.push_back(v);
  }
  json a = json::array();
  for (const double v : values) a.push_back(exact_number(v));
  const json back = json::parse(a.dump());
  ASSERT_EQ(back.size(), values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    EXPECT_TRUE(same_bits(read_exact_number(back[i], "p", "f"), values[i])) << values[i];
  }
}

TEST(BenchPart, NonFiniteDoublesAreNamed) {
  EXPECT_EQ(exact_number(std::nan("")), "nan");
  EXPECT_EQ(exact_number(HUGE_VAL), "inf");
  EXPECT_EQ(exact_number(-HUGE_VAL), "-inf");
  EXPECT_TRUE(std::isnan(read_exact_number("nan", "p", "f")));
  EXPECT_EQ(read_exact_number("-inf", "p", "f"), -HUGE_VAL);
  EXPECT_THROW(read_exact_number("1.5", "p", "f"), std::exception);
}

TEST(BenchPart, CanonicalArgumentsAreSortedAndLeaveOutWhatDoesNotChangeResults) {
  namespace po = boost::program_options;
  po::options_description d;
  d.add_options()("runs", po::value<std::string>()->default_value("100"))("seed", po::value<std::string>())(
      "threads", po::value<std::string>())("json", "")("zeta", "")("list", po::value<std::vector<std::string>>());
  add_shard_options(d);
  const char* argv[] = {"x",      "--seed", "3",      "--threads", "2",       "--json", "--zeta",
                        "--list", "a",      "--list", "b",         "--shard", "1/2"};
  po::variables_map vm;
  po::store(po::parse_command_line(static_cast<int>(std::size(argv)), argv, d), vm);
  const json args = canonical_arguments(vm);
  EXPECT_EQ(args.dump(), R"({"list":["a","b"],"runs":"100","seed":"3","zeta":""})");
}

}  // namespace
}  // namespace foresight::cli
