// Colours and pixel-space geometry of the render layer. Pixel coordinates: x to the right, y
// down, (0, 0) the top-left corner of the image, pixel (i, j) covering [i, i+1) × [j, j+1).
#pragma once

#include <cstdint>

#include <Eigen/Core>

namespace biped9::render {

using Vec2 = Eigen::Vector2f;  // a point in pixels

// Straight (not premultiplied) RGBA, each channel in [0, 1].
struct Color {
  float r = 0, g = 0, b = 0, a = 1;

  // From 8-bit sRGB values, e.g. rgb8(0x2f, 0x6d, 0xb5).
  static constexpr Color rgb8(std::uint8_t r8, std::uint8_t g8, std::uint8_t b8, float alpha = 1) {
    return {r8 / 255.0f, g8 / 255.0f, b8 / 255.0f, alpha};
  }
  constexpr Color with_alpha(float alpha) const { return {r, g, b, alpha}; }
  // This colour scaled towards black by amount (0 keeps it).
  constexpr Color darker(float amount) const {
    return {r * (1 - amount), g * (1 - amount), b * (1 - amount), a};
  }
};

// An axis-aligned rectangle in pixels.
struct Rect {
  float x = 0, y = 0, width = 0, height = 0;
  float right() const { return x + width; }
  float bottom() const { return y + height; }
  bool operator==(const Rect&) const = default;
};

}  // namespace biped9::render
