// PNG output: libpng reads back exactly the rendered pixels, row 0 the image's top row; the same
// frame encodes to the same bytes.
#include <gtest/gtest.h>

#include "io/input_error.hpp"
#include "io/part_file.hpp"
#include "render/figure.hpp"
#include "render/pixels.hpp"
#include "render/png.hpp"
#include "render/renderer.hpp"
#include "support/image_files.hpp"
#include "support/temp_dir.hpp"

namespace biped9 {
namespace {

using test::read_png;

// A 64×48 image: the top-left 16×8 block red, a disc of text-like detail for entropy.
render::Image marked_image(render::Renderer& renderer) {
  renderer.painter().rect({0, 0, 16, 8}, render::Color::rgb8(255, 0, 0));
  renderer.painter().disc({40, 30}, 9.3f, render::Color::rgb8(20, 120, 200, 0.7f));
  renderer.painter().text({4, 44}, "Ag", {14, render::Color::rgb8(0, 0, 0)});
  render::Image image;
  renderer.render(render::Color::rgb8(250, 250, 250), image);
  return image;
}

TEST(Png, RoundTripGivesTheRenderedPixelsTopRowFirst) {
  render::Renderer renderer(64, 48);
  const render::Image image = marked_image(renderer);
  // The marks are where they were drawn: red at the top left, background at the bottom left.
  EXPECT_EQ(image.at(0, 0), (test::Rgb{255, 0, 0}));
  EXPECT_EQ(image.at(15, 7), (test::Rgb{255, 0, 0}));
  EXPECT_EQ(image.at(16, 0), (test::Rgb{250, 250, 250}));
  EXPECT_EQ(image.at(0, 8), (test::Rgb{250, 250, 250}));

  test::TempDir dir;
  const std::string path = (dir.path() / "marked.png").string();
  render::write_png(image, path);
  EXPECT_FALSE(std::filesystem::exists(io::part_path(path)));
  const render::Image back = read_png(path);
  EXPECT_EQ(back.width, 64);
  EXPECT_EQ(back.height, 48);
  EXPECT_EQ(back.rgb, image.rgb);
}

TEST(Png, SameFrameSameBytes) {
  const model::Robot robot = model::Robot::table2();
  std::vector<std::vector<std::uint8_t>> files;
  for (int run = 0; run < 2; ++run) {
    render::Renderer renderer(640, 360);
    render::FrameInput in;
    in.robot = &robot;
    in.point.t = 0.5;
    in.point.q << 0.1, 1.1, 0.0, 0.3, -0.5, 0.2, -0.3, -0.2, 0.1;
    in.point.phase = render::Phase::single2;
    in.point.wrench = std::array<render::Wrench, 2>{render::Wrench{}, {-30, 850, -40}};
    render::draw_frame(renderer.painter(), 640, 360, in);
    render::Image image;
    renderer.render(render::kFrameBackground, image);
    files.emplace_back();
    render::encode_png(image, files.back());
  }
  EXPECT_GT(files[0].size(), 8u);
  EXPECT_EQ(files[0], files[1]);
}

TEST(Png, UnwritablePathIsAnInputErrorAndLeavesNothing) {
  test::TempDir dir;
  render::Renderer renderer(64, 48);
  const render::Image image = marked_image(renderer);
  const std::string path = (dir.path() / "missing-dir" / "x.png").string();
  EXPECT_THROW(render::write_png(image, path), InputError);
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

}  // namespace
}  // namespace biped9
