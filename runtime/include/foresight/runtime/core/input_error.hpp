#pragma once
// Errors for input a user can fix: a file, the field in it, and the problem.
// The CLI prints what() as one line and exits with code 2.
#include <stdexcept>
#include <string>

namespace foresight {

class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::string field, std::string problem)
      : std::runtime_error(format(file, field, problem)),
        file_(std::move(file)),
        field_(std::move(field)),
        problem_(std::move(problem)) {}

  const std::string& file() const { return file_; }
  const std::string& field() const { return field_; }
  const std::string& problem() const { return problem_; }

 private:
  static std::string format(const std::string& file, const std::string& field, const std::string& problem) {
    std::string out = file.empty() ? std::string("<input>") : file;
    if (!field.empty()) out += ": " + field;
    out += ": " + problem;
    return out;
  }
  std::string file_, field_, problem_;
};

}  // namespace foresight
