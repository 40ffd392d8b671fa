#include "foresight/runtime/robot/loop_options.hpp"

namespace foresight::robot {

const char* to_string(SessionKind kind) {
  switch (kind) {
    case SessionKind::kSearch:
      return "search";
    case SessionKind::kFollow:
      return "follow";
    case SessionKind::kAssist:
      return "assist";
  }
  return "?";
}

bool parse_session_kind(const std::string& name, SessionKind& out) {
  for (SessionKind kind : {SessionKind::kSearch, SessionKind::kFollow, SessionKind::kAssist}) {
    if (name == to_string(kind)) {
      out = kind;
      return true;
    }
  }
  return false;
}

bool parse_selector_kind(const std::string& name, search::SelectorKind& out) {
  using search::SelectorKind;
  for (SelectorKind kind : {SelectorKind::kGreedy, SelectorKind::kOneStep, SelectorKind::kLimited, SelectorKind::kFull,
                            SelectorKind::kPomcp}) {
    if (name == search::to_string(kind)) {
      out = kind;
      return true;
    }
  }
  return false;
}

}  // namespace foresight::robot
