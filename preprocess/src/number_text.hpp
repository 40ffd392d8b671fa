#pragma once
// A number as the map compiler writes it in messages and report entries:
// ten significant digits, the stream's default (shortest) notation.
#include <sstream>
#include <string>

namespace foresight::detail {

inline std::string number_text(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

}  // namespace foresight::detail
