// --width W --height H, shared by the commands that write images (render, plot).
#pragma once

#include "cli/args.hpp"

namespace biped9::cli {

struct ImageSize {
  int width, height;  // pixels
};

void add_image_size_options(po::options_description& options);
// Whole numbers from 1 to render::Renderer::kMaxSize; throws InputError naming the option.
ImageSize image_size_from(const po::variables_map& vm);

}  // namespace biped9::cli
