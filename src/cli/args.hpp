// Command-line plumbing shared by the subcommands: option parsing on Boost.Program_options
// (values may start with '-', as in `--q -0.1,1.1,…`), vectors as comma-separated numbers,
// and one error line with exit status 2 for bad input.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <boost/program_options.hpp>

#include "io/input_error.hpp"

namespace biped9::cli {

namespace po = boost::program_options;

// A subcommand: its name, one line for the command list, and its entry point.
struct Command {
  const char* name;
  std::string summary;
  std::function<int(const std::vector<std::string>& args)> run;
};

// The value of an option that names a file or folder (--csv, --out, …): parse_options refuses
// it empty, naming the option.
class PathValue : public po::typed_value<std::string> {
 public:
  PathValue() : po::typed_value<std::string>(nullptr) {}
};
inline po::typed_value<std::string>* path_value() {
  return new PathValue;
}

// Parses `args` against `options`; returns false after printing --help. Unknown options,
// stray positionals, missing values and empty paths (path_value) throw InputError.
// POSITIONAL, when given, names the words that are not options; they are read as the options
// of HIDDEN (not shown by --help).
bool parse_options(const std::string& command, const std::string& usage,
                   const po::options_description& options, const std::vector<std::string>& args,
                   po::variables_map& vm, const po::options_description* hidden = nullptr,
                   const po::positional_options_description* positional = nullptr);

// "a,b,c" with exactly `size` finite numbers; `option` names the option in the error.
Eigen::VectorXd parse_vector(const std::string& option, const std::string& text, int size);
// One finite number; `option` names the option in the error.
double parse_number(const std::string& option, const std::string& text);
// A limit or a value for --help and messages, shortest form ("0.001", "100", "1e-06").
std::string format_number(double x);

}  // namespace biped9::cli
