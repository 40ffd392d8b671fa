#pragma once
// Progress reporting for long work (compile, train, bench). Passed in, never
// global, so a library call stays silent unless the caller asks.
#include <string_view>

namespace foresight {

class ProgressSink {
 public:
  virtual ~ProgressSink() = default;
  // `fraction` in [0, 1] of the named stage.
  virtual void report(std::string_view stage, double fraction) = 0;
};

// A sink that drops everything; the default for library callers.
class NullProgress final : public ProgressSink {
 public:
  void report(std::string_view, double) override {}
};

}  // namespace foresight
