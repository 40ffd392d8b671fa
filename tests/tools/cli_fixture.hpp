#pragma once
// The fixture of the CLI tests: a scratch directory per test, `foresight`
// runs inside it, and the check every bad-input case shares (exit code 2,
// exactly one line on stderr naming the problem, nothing on stdout).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "test_paths.hpp"
#include "tools/cli_runner.hpp"

namespace foresight::test {

class CliFixture : public testing::Test {
 protected:
  explicit CliFixture(std::string tag) : tag_(std::move(tag)) {}
  void SetUp() override { dir_ = make_temp_dir(tag_); }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  CliRun run(const std::string& args) const { return run_cli(dir_, args); }
  // A file in the scratch directory (unquoted).
  std::string path(const std::string& name) const { return (std::filesystem::path(dir_) / name).string(); }
  // `data/<rel>` of the source tree, quoted for the shell.
  static std::string data_arg(const std::string& rel) { return "'" + source_dir() + "/data/" + rel + "'"; }

  void expect_usage_error(const std::string& args, const std::string& mention) const {
    const CliRun r = run(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(mention), std::string::npos) << "expected '" << mention << "' in: " << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }

  std::string dir_;

 private:
  std::string tag_;
};

}  // namespace foresight::test
