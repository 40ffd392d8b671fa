#include "foresight/runtime/core/decision.hpp"

namespace foresight {

const char* to_string(DecisionKind kind) {
  switch (kind) {
    case DecisionKind::kMove:
      return "move";
    case DecisionKind::kObserve:
      return "observe";
    case DecisionKind::kWait:
      return "wait";
  }
  return "?";
}

const char* to_string(SessionMode mode) {
  switch (mode) {
    case SessionMode::kSearching:
      return "searching";
    case SessionMode::kFollowing:
      return "following";
    case SessionMode::kRefinding:
      return "refinding";
  }
  return "?";
}

const char* to_string(GiveUpReason reason) {
  switch (reason) {
    case GiveUpReason::kNone:
      return "";
    case GiveUpReason::kTimeLimit:
      return "time_limit";
    case GiveUpReason::kPersonLost:
      return "person_lost";
  }
  return "?";
}

}  // namespace foresight
