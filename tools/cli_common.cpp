#include "cli_common.hpp"

#include "foresight/render/encoding.hpp"

#include <boost/program_options/errors.hpp>
#include <iostream>

#include "foresight/runtime/core/artifact.hpp"
#include "foresight/runtime/core/input_error.hpp"

namespace foresight::cli {

int guarded(const std::string& command, std::ostream& err, const std::function<int()>& body) {
  try {
    return body();
  } catch (const InputError& e) {
    err << "foresight " << command << ": " << e.what() << "\n";
    return kExitBadInput;
  } catch (const ArtifactError& e) {
    err << "foresight " << command << ": " << e.what() << "\n";
    return e.code() == ArtifactErrorCode::kCannotWrite ? kExitFailure : kExitBadInput;
  } catch (const UsageError& e) {
    err << "foresight " << command << ": " << e.what() << " (see `foresight " << command << " --help`)\n";
    return kExitBadInput;
  } catch (const boost::program_options::error& e) {
    err << "foresight " << command << ": " << e.what() << " (see `foresight " << command << " --help`)\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    err << "foresight " << command << ": internal error: " << e.what() << "\n";
    return kExitFailure;
  }
}

boost::program_options::variables_map parse_with_input(const Args& args,
                                                       const boost::program_options::options_description& visible) {
  namespace po = boost::program_options;
  po::options_description all;
  all.add(visible).add_options()("input", po::value<std::string>());
  po::positional_options_description positional;
  positional.add("input", 1);
  po::variables_map vm;
  po::store(po::command_line_parser(args).options(all).positional(positional).run(), vm);
  return vm;
}

CompiledMap load_compiled(const std::string& path, const ResourceLimits& limits) { return load_artifact(path, limits); }

void StderrProgress::report(std::string_view stage, double fraction) {
  if (quiet_) return;
  if (fraction <= 0.0) {
    err_ << "[" << prefix_ << "] " << stage << " ..." << std::flush;
  } else if (fraction >= 1.0) {
    err_ << " done\n" << std::flush;
  }
}

void check_image_path(const std::string& path, const std::string& option) {
  try {
    (void)render::image_format_for(path);
  } catch (const std::invalid_argument&) {
    throw UsageError(option + ": '" + path + "' must end in .png or .svg");
  }
}

}  // namespace foresight::cli
