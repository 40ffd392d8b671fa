// foresight._cli: one `foresight` command run in this process, for the
// package's compile() and benches (python/foresight/__init__.py), so that
// they take exactly what the CLI takes and return exactly its --json.
#include <iostream>
#include <sstream>

#include "bindings.hpp"
#include "commands.hpp"

namespace foresight::python {
namespace {

// Writes to two stream buffers: the captured text and, when asked, stderr
// (progress shows while the command runs).
class TeeBuffer : public std::streambuf {
 public:
  TeeBuffer(std::streambuf* a, std::streambuf* b) : a_(a), b_(b) {}

 protected:
  int overflow(int c) override {
    if (c == traits_type::eof()) return traits_type::not_eof(c);
    a_->sputc(static_cast<char>(c));
    if (b_) b_->sputc(static_cast<char>(c));
    return c;
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    a_->sputn(s, n);
    if (b_) b_->sputn(s, n);
    return n;
  }
  int sync() override { return b_ ? b_->pubsync() : 0; }

 private:
  std::streambuf* a_;
  std::streambuf* b_;
};

py::tuple run_cli(const std::vector<std::string>& args, bool echo_stderr) {
  std::ostringstream out, err_text;
  int code = 0;
  {
    py::gil_scoped_release release;
    TeeBuffer tee(err_text.rdbuf(), echo_stderr ? std::cerr.rdbuf() : nullptr);
    std::ostream err(&tee);
    code = cli::run_main(args, out, err);
    err.flush();
  }
  return py::make_tuple(code, py::bytes(out.str()), py::bytes(err_text.str()));
}

}  // namespace

void bind_cli(py::module_& m) {
  m.def("_cli", &run_cli, py::arg("args"), py::arg("echo_stderr") = false,
        "Runs `foresight ARGS...` in this process without the GIL: (exit code, stdout bytes, stderr bytes).");
}

}  // namespace foresight::python
