#pragma once
// Keyword options of the Python sessions, one table per C++ options struct:
// each entry names a field, reads it and writes it, so the Python defaults
// are the C++ defaults (a default-constructed struct) by construction.
#include <functional>
#include <string>
#include <vector>

#include "bindings.hpp"

namespace foresight::python {

template <typename Options>
struct OptionField {
  const char* name;
  const char* doc;
  std::function<py::object(const Options&)> get;
  std::function<void(Options&, const py::handle&)> set;
};

// Writes `kwargs` into `options`; TypeError naming the session and listing
// the valid names for an unknown one.
template <typename Options>
void apply_options(const char* session, const std::vector<OptionField<Options>>& fields, const py::kwargs& kwargs,
                   Options& options) {
  for (const auto& [key, value] : kwargs) {
    const std::string name = py::str(key);
    bool known = false;
    for (const OptionField<Options>& f : fields) {
      if (name != f.name) continue;
      f.set(options, value);
      known = true;
    }
    if (!known) {
      std::string valid;
      for (const OptionField<Options>& f : fields) valid += (valid.empty() ? "" : ", ") + std::string(f.name);
      throw py::type_error(std::string(session) + ": unknown option '" + name + "' (options: " + valid + ")");
    }
  }
}

// {name: value} of every field of `options`.
template <typename Options>
py::dict options_dict(const std::vector<OptionField<Options>>& fields, const Options& options) {
  py::dict out;
  for (const OptionField<Options>& f : fields) out[f.name] = f.get(options);
  return out;
}

// "name: doc" lines for a docstring.
template <typename Options>
std::string options_doc(const std::vector<OptionField<Options>>& fields) {
  std::string out;
  for (const OptionField<Options>& f : fields) out += std::string("\n    ") + f.name + ": " + f.doc;
  return out;
}

// A field of plain type T reached through `member` (a pointer-to-member
// chain is spelled as a lambda returning a reference).
template <typename Options, typename T, typename Access>
OptionField<Options> field(const char* name, const char* doc, Access access) {
  return {name, doc, [access](const Options& o) { return py::cast(access(const_cast<Options&>(o))); },
          [access](Options& o, const py::handle& v) { access(o) = v.cast<T>(); }};
}

}  // namespace foresight::python
