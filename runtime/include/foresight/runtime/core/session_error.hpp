#pragma once
// The one error every session (search::SearchSession, follow::FollowSession,
// assist::AssistSession) throws for what its caller can fix: an observation
// it cannot act on (a NaN or infinite pose, time running backwards, a person
// outside the map, a node that is not on the map), options out of range, or
// tables and models made for another map. what() is one line,
// "<session>: <field>: <problem>", and the problem names the value.
// Derived from std::invalid_argument, so code that catches the standard
// exception keeps working.
#include <stdexcept>
#include <string>

namespace foresight {

class SessionError : public std::invalid_argument {
 public:
  // `session` names the thrower ("SearchSession"), `field` the input
  // ("observation.elapsed_s", "options.lost_after_s"); empty fields are left out.
  SessionError(std::string session, std::string field, std::string problem);

  const std::string& session() const { return session_; }
  const std::string& field() const { return field_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string session_, field_, problem_;
};

}  // namespace foresight
