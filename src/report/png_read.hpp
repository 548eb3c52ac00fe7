// Reading PNG files (a baseline report's frames and plots) through libpng.
#pragma once

#include <string>

#include "render/image.hpp"

namespace biped9::report {

// Any PNG libpng reads (grey, palette, RGBA, 16-bit), converted to 8-bit RGB (alpha composited
// on white). Throws InputError naming the file and libpng's message.
render::Image read_png(const std::string& path);

}  // namespace biped9::report
