// PNGs and WebP stills read back through libpng and libwebp: the render layer's files byte for
// byte in pixels, and a file that is not one refused with its name.
#include <gtest/gtest.h>

#include "io/input_error.hpp"
#include "io/part_file.hpp"
#include "render/png.hpp"
#include "render/webp.hpp"
#include "report/png_read.hpp"
#include "support/temp_dir.hpp"

namespace biped9::report {
namespace {

TEST(PngRead, ReadsWhatTheRendererWrites) {
  test::TempDir dir;
  render::Image a;
  a.resize(37, 11);
  for (std::size_t i = 0; i < a.rgb.size(); ++i) a.rgb[i] = static_cast<std::uint8_t>(i * 7 % 251);
  const std::string file = (dir.path() / "a.png").string();
  render::write_png(a, file);
  const render::Image b = read_png(file);
  EXPECT_EQ(b.width, 37);
  EXPECT_EQ(b.height, 11);
  EXPECT_EQ(b.rgb, a.rgb);
}

TEST(PngRead, ReadsTheWebpStillsTheRendererWrites) {
  test::TempDir dir;
  render::Image a;
  a.resize(37, 11);
  for (std::size_t i = 0; i < a.rgb.size(); ++i) a.rgb[i] = static_cast<std::uint8_t>(i * 7 % 251);
  std::vector<std::uint8_t> bytes;
  render::encode_webp(a, bytes);
  const std::string file = (dir.path() / "a.webp").string();
  io::write_file(file, bytes);
  const render::Image b = read_image(file);
  EXPECT_EQ(b.width, 37);
  EXPECT_EQ(b.height, 11);
  EXPECT_EQ(b.rgb, a.rgb);
  const std::string bad = dir.file("x.webp", "not a webp");
  try {
    read_image(bad);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
  }
}

TEST(PngRead, RefusesAFileThatIsNotAPng) {
  test::TempDir dir;
  const std::string file = dir.file("x.png", "not a png");
  try {
    read_png(file);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_png((dir.path() / "missing.png").string()), InputError);
}

}  // namespace
}  // namespace biped9::report
