#pragma once
// A progress sink that keeps every report, safe to call from several threads.
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "foresight/runtime/core/progress.hpp"

namespace foresight::test {

class RecordingProgress final : public ProgressSink {
 public:
  void report(std::string_view stage, double fraction) override {
    std::lock_guard<std::mutex> lock(mutex_);
    stages.emplace_back(stage);
    fractions.push_back(fraction);
  }
  std::vector<std::string> stages;
  std::vector<double> fractions;

 private:
  std::mutex mutex_;
};

}  // namespace foresight::test
