// --width W --height H, shared by the commands that write images (render, plot, report).
#pragma once

#include "cli/args.hpp"
#include "render/renderer.hpp"

namespace biped9::cli {

struct ImageSize {
  int width, height;  // pixels
};

// The sizes a command accepts, pixels; --help states them.
struct ImageSizeLimits {
  int min = 1, max = render::Renderer::kMaxSize;
};

void add_image_size_options(po::options_description& options, ImageSize defaults = {1280, 720},
                            ImageSizeLimits limits = {}, const std::string& what = "image");
// Whole numbers from limits.min to limits.max; throws InputError naming the option.
ImageSize image_size_from(const po::variables_map& vm, ImageSizeLimits limits = {});

// Throws InputError naming `option` unless `file` ends in `extension` (".png", lower case; in any
// case: "A.PNG" is a PNG) with a name before it; `why` closes the message ("it is a PNG").
void require_extension(const std::string& option, const std::string& file,
                       const std::string& extension, const std::string& why);

}  // namespace biped9::cli
