// Frame sequences: one frame per 1/fps of trajectory time, each the PNG of the frame drawn at
// its time; the same input writes the same bytes; a failed run leaves none of its frames.
#include <gtest/gtest.h>

#include "render/animation.hpp"
#include "render/figure.hpp"
#include "render/png.hpp"
#include "render/renderer.hpp"
#include "sim/input_error.hpp"
#include "support/gait_csv.hpp"
#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

namespace biped9 {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(Animation, FrameCountAndNames) {
  EXPECT_EQ(render::frame_count(0.0, 30), 1u);
  EXPECT_EQ(render::frame_count(0.2, 30), 7u);  // 0, 1/30, …, 6/30
  EXPECT_EQ(render::frame_count(1.0, 30), 31u);
  EXPECT_EQ(render::frame_count(0.999, 30), 30u);
  EXPECT_EQ(render::frame_name(42), "frame_00042.png");
}

TEST(Animation, EachFrameIsTheTrajectoryAtItsTime) {
  test::TempDir dir;
  const std::string csv = (dir.path() / "walk.csv").string();
  test::write_gait_csv(csv, test::synthetic_walk(0.3, 0.001));
  const render::Trajectory walk = render::Trajectory::read(csv);
  const model::Robot robot = model::Robot::table2();
  render::AnimationOptions options;
  options.width = 320;
  options.height = 180;
  options.fps = 20;
  const fs::path out = dir.path() / "frames";
  ASSERT_EQ(render::render_animation(robot, walk, &walk, options, out.string()), 7u);

  std::vector<std::string> expected;
  for (std::size_t k = 0; k < 7; ++k) expected.push_back(render::frame_name(k));
  EXPECT_EQ(names_in(out), expected);

  // Frame 5 is the PNG of the frame drawn by hand at t = 5 / 20 s.
  render::Renderer renderer(320, 180);
  const std::vector<render::Footprint> prints = render::footprints(robot, walk);
  render::FrameInput in{&robot, walk.at(0.25), &prints, walk.at(0.25), options.ghost_label};
  render::draw_frame(renderer.painter(), 320, 180, in);
  render::Image image;
  renderer.render(render::kFrameBackground, image);
  std::vector<std::uint8_t> png;
  render::encode_png(image, png);
  const std::string bytes(png.begin(), png.end());
  EXPECT_EQ(test::slurp(out / render::frame_name(5)), bytes);

  // Again into another directory: the same bytes, frame by frame.
  const fs::path again = dir.path() / "again";
  render::render_animation(robot, walk, &walk, options, again.string());
  for (const std::string& name : expected)
    EXPECT_EQ(test::slurp(again / name), test::slurp(out / name)) << name;
}

TEST(Animation, FailedRunLeavesNoFrames) {
  test::TempDir dir;
  const std::string csv = (dir.path() / "walk.csv").string();
  test::write_gait_csv(csv, test::synthetic_walk(0.3, 0.01));
  const render::Trajectory walk = render::Trajectory::read(csv);
  render::AnimationOptions options;
  options.width = 160;
  options.height = 90;

  // Frame 4 cannot be written (a directory holds its temporary name): frames 0–3, written
  // before it, are removed again.
  const fs::path out = dir.path() / "frames";
  fs::create_directories(out / render::part_path(render::frame_name(4)));
  EXPECT_THROW(
      render::render_animation(model::Robot::table2(), walk, nullptr, options, out.string()),
      InputError);
  EXPECT_EQ(names_in(out), std::vector<std::string>{render::part_path(render::frame_name(4))});

  // An output path below a regular file cannot be created.
  const fs::path blocked = fs::path(dir.file("plain", "x")) / "frames";
  EXPECT_THROW(
      render::render_animation(model::Robot::table2(), walk, nullptr, options, blocked.string()),
      InputError);
}

}  // namespace
}  // namespace biped9
