#include "foresight/runtime/core/session_error.hpp"

#include <utility>

namespace foresight {
namespace {

std::string message(const std::string& session, const std::string& field, const std::string& problem) {
  std::string out = session.empty() ? std::string("session") : session;
  if (!field.empty()) out += ": " + field;
  return out + ": " + problem;
}

}  // namespace

SessionError::SessionError(std::string session, std::string field, std::string problem)
    : std::invalid_argument(message(session, field, problem)),
      session_(std::move(session)),
      field_(std::move(field)),
      problem_(std::move(problem)) {}

}  // namespace foresight
