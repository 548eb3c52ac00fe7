// Text: UTF-8 decodes to code points, and a glyph renders as its FreeType bitmap, texel for
// pixel, at the pen position (upright or turned a quarter to read upwards), with nothing
// outside its box.
#include <gtest/gtest.h>

#include "render/pixels.hpp"
#include "render/renderer.hpp"

namespace biped9 {
namespace {

TEST(Text, DecodesUtf8) {
  EXPECT_EQ(render::decode_utf8("a\u03c8\u2212\U0001d70f"), U"a\u03c8\u2212\U0001d70f");
  EXPECT_EQ(render::decode_utf8("x\xffy"), U"x\ufffdy");  // not a lead byte
  EXPECT_EQ(render::decode_utf8("\xce"), U"\ufffd");      // truncated sequence
  EXPECT_EQ(render::decode_utf8("\xe2\x88"
                                "a"),
            U"\ufffd\ufffda");  // bad continuation
}

// Renders "H" at the pen (100, 100), black on white, and checks every pixel of the image
// against the glyph's bitmap mapped by `texel_of` (pixel → bitmap column, row).
template <class Map>
void expect_glyph(bool vertical, Map texel_of) {
  render::Renderer renderer(200, 200);
  const int size = 40;
  renderer.painter().text({100, 100}, "H",
                          {size, render::Color::rgb8(0, 0, 0), render::HAlign::left,
                           render::VAlign::baseline, vertical});
  render::Image image;
  renderer.render(render::Color::rgb8(255, 255, 255), image);

  render::Font& font = renderer.font();
  const render::Glyph& g = font.glyph(U'H', size);
  ASSERT_GT(g.width, 10);
  ASSERT_GT(g.height, 20);
  int inked = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const auto [col, row] = texel_of(g, x, y);
      int expected = 255;
      if (col >= 0 && col < g.width && row >= 0 && row < g.height)
        expected =
            255 - font.atlas()[(g.atlas_y + row) * render::Font::kAtlasSize + g.atlas_x + col];
      const int value = image.at(x, y)[0];
      ASSERT_NEAR(value, expected, 1) << "pixel " << x << ", " << y;
      inked += value < 128;
    }
  EXPECT_GT(inked, 100);
}

TEST(Text, GlyphIsItsBitmapAtThePen) {
  expect_glyph(false, [](const render::Glyph& g, int x, int y) {
    return std::array<int, 2>{x - (100 + g.left), y - (100 - g.top)};
  });
}

TEST(Text, VerticalGlyphIsItsBitmapTurnedAQuarter) {
  // Baseline upwards: bitmap columns run up from row 100 − left, bitmap rows run right from
  // column 100 − top.
  expect_glyph(true, [](const render::Glyph& g, int x, int y) {
    return std::array<int, 2>{100 - g.left - 1 - y, x - (100 - g.top)};
  });
}

TEST(Text, AdvanceWidthIsTheSumOfAdvancesAndKerning) {
  render::Font font(render::Font::default_path());
  const float w =
      font.glyph(U'T', 20).advance + font.kerning(U'T', U'o', 20) + font.glyph(U'o', 20).advance;
  EXPECT_EQ(font.width("To", 20), w);
  EXPECT_GT(font.ascender(20), 0.0f);
  EXPECT_GT(font.descender(20), 0.0f);
}

}  // namespace
}  // namespace biped9
