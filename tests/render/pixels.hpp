// Pixel checks for the render tests: colours as 8-bit triples, and a pixel under a point.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>

#include "render/color.hpp"
#include "render/image.hpp"

namespace biped9::test {

using Rgb = std::array<std::uint8_t, 3>;

// The 8-bit value a framebuffer stores for an opaque colour.
inline Rgb rgb_of(const render::Color& c) {
  const auto q = [](float v) { return static_cast<std::uint8_t>(std::lround(v * 255.0f)); };
  return {q(c.r), q(c.g), q(c.b)};
}

// `over` with alpha blended onto the opaque `under`: under + α (over − under), per channel.
inline std::array<double, 3> blend(const render::Color& over, const render::Color& under) {
  const Rgb a = rgb_of(over), b = rgb_of(under);
  std::array<double, 3> out;
  for (int i = 0; i < 3; ++i) out[i] = b[i] + over.a * (a[i] - b[i]);
  return out;
}

// The pixel containing point p (pixels, y down).
inline Rgb pixel_at(const render::Image& image, const render::Vec2& p) {
  return image.at(static_cast<int>(std::floor(p.x())), static_cast<int>(std::floor(p.y())));
}

}  // namespace biped9::test
