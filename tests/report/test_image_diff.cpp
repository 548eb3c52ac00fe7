// Pixel differences: equal within the tolerance, the count and the largest difference beyond
// it, and the diff image's colours (image_diff.cpp).
#include <gtest/gtest.h>

#include "report/image_diff.hpp"

namespace biped9::report {
namespace {

render::Image filled(int w, int h, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  render::Image im;
  im.resize(w, h);
  for (std::size_t i = 0; i < im.rgb.size(); i += 3) {
    im.rgb[i] = r;
    im.rgb[i + 1] = g;
    im.rgb[i + 2] = b;
  }
  return im;
}

TEST(ImageDiff, EqualImagesHaveNoDifference) {
  const render::Image a = filled(7, 5, 10, 200, 30);
  const ImageDiff d = diff_images(a, a, 0);
  EXPECT_TRUE(d.same_size);
  EXPECT_EQ(d.differing, 0u);
  EXPECT_EQ(d.max_difference, 0);
  // Luma (2·10 + 5·200 + 30) / 8 = 131, shown as 200 + 131 · 55 / 255 = 228.
  EXPECT_EQ(d.image.at(3, 2), (std::array<std::uint8_t, 3>{228, 228, 228}));
}

TEST(ImageDiff, CountsPixelsBeyondTheTolerance) {
  const render::Image a = filled(4, 3, 100, 100, 100);
  render::Image b = a;
  b.rgb[(1 * 4 + 2) * 3 + 1] = 109;  // pixel (2, 1), green off by 9
  b.rgb[(2 * 4 + 0) * 3 + 2] = 92;   // pixel (0, 2), blue off by 8: within tolerance 8
  const ImageDiff d = diff_images(a, b, 8);
  EXPECT_EQ(d.differing, 1u);
  EXPECT_EQ(d.max_difference, 9);
  EXPECT_EQ(d.image.at(2, 1), (std::array<std::uint8_t, 3>{128 + 4, 0, 0}));
  EXPECT_EQ(d.image.at(0, 2)[1], d.image.at(0, 2)[0]);  // grey: counted as equal
  EXPECT_EQ(diff_images(a, b, 7).differing, 2u);
}

TEST(ImageDiff, DifferentSizesGiveNoImage) {
  const ImageDiff d = diff_images(filled(4, 3, 0, 0, 0), filled(3, 4, 0, 0, 0), 8);
  EXPECT_FALSE(d.same_size);
  EXPECT_TRUE(d.image.rgb.empty());
}

}  // namespace
}  // namespace biped9::report
