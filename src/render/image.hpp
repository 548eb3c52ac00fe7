// An 8-bit RGB image in memory, rows top to bottom, 3 bytes per pixel, no row padding.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace biped9::render {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // width · height · 3 bytes

  void resize(int w, int h) {
    width = w;
    height = h;
    rgb.resize(static_cast<std::size_t>(w) * h * 3);
  }
  // The pixel in column x, row y (row 0 at the top).
  std::array<std::uint8_t, 3> at(int x, int y) const {
    const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 3;
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
};

}  // namespace biped9::render
