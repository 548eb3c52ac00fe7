#include "cli/image_options.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>

namespace biped9::cli {
namespace {

int parse_size(const po::variables_map& vm, const std::string& option, ImageSizeLimits limits) {
  const std::string& text = vm[option].as<std::string>();
  const double x = parse_number(option, text);
  if (x != std::floor(x) || x < limits.min || x > limits.max)
    throw InputError("--" + option + ": '" + text + "' is not a whole number from " +
                     std::to_string(limits.min) + " to " + std::to_string(limits.max));
  return static_cast<int>(x);
}

}  // namespace

void add_image_size_options(po::options_description& options, ImageSize defaults,
                            ImageSizeLimits limits, const std::string& what) {
  const std::string range =
      ", pixels, " + std::to_string(limits.min) + " to " + std::to_string(limits.max);
  options.add_options()(
      "width",
      po::value<std::string>()->default_value(std::to_string(defaults.width))->value_name("W"),
      (what + " width" + range).c_str())(
      "height",
      po::value<std::string>()->default_value(std::to_string(defaults.height))->value_name("H"),
      (what + " height" + range).c_str());
}

ImageSize image_size_from(const po::variables_map& vm, ImageSizeLimits limits) {
  return {parse_size(vm, "width", limits), parse_size(vm, "height", limits)};
}

void require_extension(const std::string& option, const std::string& file,
                       const std::string& extension, const std::string& why) {
  // The file name's tail, not path::extension(): ".png" is a name without an extension to it.
  const std::string name = std::filesystem::path(file).filename().string();
  const bool ends =
      name.size() >= extension.size() &&
      std::equal(extension.begin(), extension.end(),
                 name.end() - static_cast<std::ptrdiff_t>(extension.size()),
                 [](char e, char c) { return std::tolower(static_cast<unsigned char>(c)) == e; });
  if (!ends)
    throw InputError("--" + option + ": '" + file + "' does not end in " + extension + " (" + why +
                     ")");
  if (name.size() == extension.size())
    throw InputError("--" + option + ": '" + file + "' has no name before " + extension);
}

}  // namespace biped9::cli
