// Reading image files (a baseline report's frames and plots): PNG through libpng, WebP stills
// through libwebp.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "render/image.hpp"

namespace biped9::report {

// Any PNG libpng reads (grey, palette, RGBA, 16-bit), converted to 8-bit RGB (alpha composited
// on white). Throws InputError naming the file and libpng's message.
render::Image read_png(const std::string& path);

// A WebP still (lossless or lossy) as 8-bit RGB; alpha is dropped, as the report's stills are
// opaque. Throws InputError naming the file and what is wrong.
render::Image read_webp(const std::string& path);

// read_webp for a name ending in .webp, else read_png.
render::Image read_image(const std::string& path);

// The same for a file's bytes, NAME (its path) naming it in messages and choosing the decoder.
render::Image decode_image(const std::vector<std::uint8_t>& bytes, const std::string& name);

}  // namespace biped9::report
