// PNG files through libpng, with settings chosen for speed on the renderer's flat images.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "render/image.hpp"

namespace biped9::render {

// Encodes `image` as an 8-bit RGB PNG into `out` (cleared first; its capacity is reused).
void encode_png(const Image& image, std::vector<std::uint8_t>& out);

// Encodes `image` into the file `path`, written under a temporary name and renamed into place
// (io/part_file.hpp); throws InputError naming the file and the reason.
void write_png(const Image& image, const std::string& path);

}  // namespace biped9::render
