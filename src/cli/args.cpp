#include "cli/args.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>

namespace biped9::cli {

bool parse_options(const std::string& command, const std::string& usage,
                   const po::options_description& options, const std::vector<std::string>& args,
                   po::variables_map& vm, const po::options_description* hidden,
                   const po::positional_options_description* positional) {
  po::options_description all;
  all.add_options()("help,h", "show this help");
  all.add(options);
  // Long options only, so that a value such as "-0.1,1.1" is a value, never an option.
  const int style = po::command_line_style::allow_long |
                    po::command_line_style::long_allow_adjacent |
                    po::command_line_style::long_allow_next;
  const bool help = std::find(args.begin(), args.end(), "--help") != args.end() ||
                    std::find(args.begin(), args.end(), "-h") != args.end();
  if (help) {
    std::cout << "usage: biped9 " << command << " " << usage << "\n\n" << all;
    return false;
  }
  try {
    po::options_description parsed_options;
    parsed_options.add(all);
    if (hidden) parsed_options.add(*hidden);
    po::command_line_parser parser(args);
    parser.options(parsed_options).style(style);
    if (positional) parser.positional(*positional);
    const po::parsed_options parsed = parser.run();
    // Without a positional description Boost keeps a stray word as an option with no name.
    for (const po::option& o : parsed.options)
      if (o.string_key.empty())
        throw InputError(command + ": unexpected argument '" + o.original_tokens.front() + "'");
    po::store(parsed, vm);
    po::notify(vm);
    // An empty path names no file: "--out ''" would write nowhere, "--csv ''" read nothing.
    for (const auto& o : parsed_options.options()) {
      const std::string& name = o->long_name();
      if (dynamic_cast<const PathValue*>(o->semantic().get()) && vm.count(name) &&
          vm[name].as<std::string>().empty())
        throw InputError("--" + name + ": is empty, not a file or folder name");
    }
  } catch (const po::error& e) {
    throw InputError(command + ": " + e.what());
  }
  return true;
}

double parse_number(const std::string& option, const std::string& text) {
  double x = 0.0;
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (begin != end && *begin == '+') ++begin;
  const auto [ptr, ec] = std::from_chars(begin, end, x);
  if (ec == std::errc::result_out_of_range && ptr == end)
    throw InputError("--" + option + ": '" + text + "' is out of range");
  if (begin == end || ec != std::errc() || ptr != end)
    throw InputError("--" + option + ": '" + text + "' is not a number");
  if (!std::isfinite(x)) throw InputError("--" + option + ": '" + text + "' is not finite");
  return x;
}

std::string format_number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

Eigen::VectorXd parse_vector(const std::string& option, const std::string& text, int size) {
  std::vector<double> values;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    std::string item =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const auto first = item.find_first_not_of(" \t");
    const auto last = item.find_last_not_of(" \t");
    item = first == std::string::npos ? "" : item.substr(first, last - first + 1);
    values.push_back(parse_number(option, item));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (int(values.size()) != size)
    throw InputError("--" + option + ": expected " + std::to_string(size) + " comma-separated " +
                     "values, got " + std::to_string(values.size()));
  return Eigen::Map<Eigen::VectorXd>(values.data(), size);
}

}  // namespace biped9::cli
