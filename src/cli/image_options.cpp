#include "cli/image_options.hpp"

#include <cmath>

#include "render/renderer.hpp"

namespace biped9::cli {
namespace {

int parse_size(const po::variables_map& vm, const std::string& option) {
  const std::string& text = vm[option].as<std::string>();
  const double x = parse_number(option, text);
  if (x != std::floor(x) || x < 1 || x > render::Renderer::kMaxSize)
    throw InputError("--" + option + ": '" + text + "' is not a whole number from 1 to " +
                     std::to_string(render::Renderer::kMaxSize));
  return static_cast<int>(x);
}

}  // namespace

void add_image_size_options(po::options_description& options) {
  options.add_options()("width", po::value<std::string>()->default_value("1280")->value_name("W"),
                        "image width, pixels")(
      "height", po::value<std::string>()->default_value("720")->value_name("H"),
      "image height, pixels");
}

ImageSize image_size_from(const po::variables_map& vm) {
  return {parse_size(vm, "width"), parse_size(vm, "height")};
}

}  // namespace biped9::cli
