// The painter's touched regions: the whole tiles under its triangles' bounding boxes (grown by
// a pixel, cut to clips and to the image), merged along rows and down columns.
#include <gtest/gtest.h>

#include "render/painter.hpp"

namespace biped9 {
namespace {

using render::PixelRect;

TEST(Painter, TouchedRegionsAreTheTilesUnderTheShapes) {
  render::Font font(render::Font::default_path());
  render::Painter p(font);
  // Capsule quads reach radius + 1 beyond the segment; the boxes grow by one more pixel.
  p.segment({10, 10}, {20, 10}, 4, {});     // [6, 24] × [6, 14]: tile (0, 0)
  p.segment({100, 10}, {100, 300}, 6, {});  // [95, 105] × [5, 305]: tiles (1, 0..4)
  p.disc({1000, 700}, 5, {});               // [993, 1007] × [693, 707]: tiles (15, 10..11)
  p.set_clip(render::Rect{0, 0, 500, 500});
  p.disc({800, 100}, 5, {});         // outside its clip: no tile
  p.rect({440, 440, 200, 200}, {});  // cut to [439, 500]²: tiles (6..7, 6..7)
  // Row 0: tiles 0–1 in one run; rows 1–4: tile 1, merged down; the last row cut at 720.
  EXPECT_EQ(render::touched_regions(p, 1280, 720),
            (std::vector<PixelRect>{
                {0, 0, 128, 64}, {64, 64, 128, 320}, {384, 384, 512, 512}, {960, 640, 1024, 720}}));
}

TEST(Painter, BackgroundFillsAreWholePixels) {
  render::Font font(render::Font::default_path());
  render::Painter p(font);
  p.fill_background({0.4f, 10.6f, 99.8f, 20.2f}, render::Color::rgb8(1, 2, 3, 0.5f));
  ASSERT_EQ(p.background_fills().size(), 1u);
  const render::BackgroundFill& f = p.background_fills()[0];
  EXPECT_EQ(f.x, 0);
  EXPECT_EQ(f.y, 11);
  EXPECT_EQ(f.width, 100);
  EXPECT_EQ(f.height, 20);
  EXPECT_EQ(f.color.a, 1.0f);
  p.clear();
  EXPECT_TRUE(p.background_fills().empty());
}

}  // namespace
}  // namespace biped9
