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
// With `fill_pages`, glyphs 300 px high are rasterized first until the atlas has started its
// third page, so that "H" lands there.
template <class Map>
void expect_glyph(bool vertical, Map texel_of, bool fill_pages = false) {
  render::Renderer renderer(200, 200);
  const int size = 40;
  for (char32_t c = U'A'; fill_pages && renderer.font().pages() < 3; ++c)
    renderer.font().glyph(c, 300);
  if (fill_pages) renderer.font().glyph(U'.', 300);  // the renderer uploads page 0 and 1 again
  renderer.painter().text({100, 100}, "H",
                          {size, render::Color::rgb8(0, 0, 0), render::HAlign::left,
                           render::VAlign::baseline, vertical});
  render::Image image;
  renderer.render(render::Color::rgb8(255, 255, 255), image);

  render::Font& font = renderer.font();
  const render::Glyph& g = font.glyph(U'H', size);
  EXPECT_EQ(g.page, fill_pages ? 2 : 0);
  ASSERT_GT(g.width, 10);
  ASSERT_GT(g.height, 20);
  int inked = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const auto [col, row] = texel_of(g, x, y);
      int expected = 255;
      if (col >= 0 && col < g.width && row >= 0 && row < g.height)
        expected =
            255 - font.atlas_page(static_cast<std::size_t>(
                      g.page))[(g.atlas_y + row) * render::Font::kAtlasSize + g.atlas_x + col];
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

// The atlas never fills: a glyph on a later page renders as its bitmap just the same.
TEST(Text, GlyphOnALaterAtlasPageIsItsBitmapAtThePen) {
  expect_glyph(
      false,
      [](const render::Glyph& g, int x, int y) {
        return std::array<int, 2>{x - (100 + g.left), y - (100 - g.top)};
      },
      true);
}

// Text at the largest size the renderer allows (8192 pixels high): every frame and plot text
// is rasterized without the atlas filling, each glyph inside its page.
TEST(Text, LargestImageSizeNeedsNoMoreThanTheAtlasHolds) {
  render::Font font(render::Font::default_path());
  render::Painter painter(font);
  for (const char* text : {"t = 0123456789.000 s", "single support 1", "double support", "flight",
                           "leg 1 leg 2 centre of mass contact force push on the torso",
                           "Fig. 8a: toe forces (N) \u2212\u00d710\u2070\u00b9\u00b2\u00b3"})
    for (const int size : {342, 273, 228, 205, 194, 182, 171, 160})
      painter.text({0, 0}, text, {size, render::Color{}});
  EXPECT_GT(font.pages(), 1u);
  for (const char32_t c : render::decode_utf8("t=0123456789.singlesupportdoubleflightFig")) {
    const render::Glyph& g = font.glyph(c, 342);
    EXPECT_LE(g.atlas_x + g.width, render::Font::kAtlasSize);
    EXPECT_LE(g.atlas_y + g.height, render::Font::kAtlasSize);
    EXPECT_LT(static_cast<std::size_t>(g.page), font.pages());
  }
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
