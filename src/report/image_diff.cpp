// Per pixel d = max over R, G, B of |a − b|. Diff image: a pixel with d > tolerance is
// (128 + d/2, 0, 0); any other is the current pixel's luma Y = (2 R + 5 G + B) / 8 mapped to
// 200 + Y · 55 / 255, a light grey that keeps the picture recognisable.
#include "report/image_diff.hpp"

#include <algorithm>
#include <cstdlib>

namespace biped9::report {

ImageDiff diff_images(const render::Image& current, const render::Image& baseline, int tolerance) {
  ImageDiff out;
  out.same_size = current.width == baseline.width && current.height == baseline.height;
  if (!out.same_size) return out;
  out.image.resize(current.width, current.height);
  for (std::size_t i = 0; i + 2 < current.rgb.size(); i += 3) {
    int d = 0;
    for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(current.rgb[i + c] - baseline.rgb[i + c]));
    out.max_difference = std::max(out.max_difference, d);
    std::uint8_t* px = &out.image.rgb[i];
    if (d > tolerance) {
      ++out.differing;
      px[0] = static_cast<std::uint8_t>(128 + d / 2);
      px[1] = px[2] = 0;
    } else {
      const int luma = (2 * current.rgb[i] + 5 * current.rgb[i + 1] + current.rgb[i + 2]) / 8;
      px[0] = px[1] = px[2] = static_cast<std::uint8_t>(200 + luma * 55 / 255);
    }
  }
  return out;
}

}  // namespace biped9::report
