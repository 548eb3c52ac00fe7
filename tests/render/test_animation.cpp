// Frame sequences: one frame per 1/fps of trajectory time, each the PNG (or lossless WebP still)
// of the frame drawn at its time; the animated WebP holds the same pixels, frame by frame, each
// shown for its rounded share of the time, whether encoded by WebPAnimEncoder or assembled from
// the stills; the same input writes the same bytes; a failed run leaves none of its files.
#include <gtest/gtest.h>

#include <random>

#include "io/input_error.hpp"
#include "io/part_file.hpp"
#include "render/animation.hpp"
#include "render/figure.hpp"
#include "render/png.hpp"
#include "render/renderer.hpp"
#include "render/webp.hpp"
#include "support/gait_csv.hpp"
#include "support/image_files.hpp"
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

// A synthetic walk of 0.3 s with rows every `dt`, through dir/walk.csv.
render::Trajectory synthetic_walk(const test::TempDir& dir, double dt) {
  const std::string csv = (dir.path() / "walk.csv").string();
  test::write_gait_csv(csv, test::synthetic_walk(0.3, dt));
  return render::Trajectory::read(csv);
}

render::AnimationOptions options_of(int width, int height, double fps) {
  render::AnimationOptions options;
  options.width = width;
  options.height = height;
  options.fps = fps;
  return options;
}

TEST(Animation, FrameCountAndNames) {
  EXPECT_EQ(render::frame_count(0.0, 30), 1u);
  EXPECT_EQ(render::frame_count(0.2, 30), 7u);  // 0, 1/30, …, 6/30
  EXPECT_EQ(render::frame_count(1.0, 30), 31u);
  EXPECT_EQ(render::frame_count(0.999, 30), 30u);
  EXPECT_EQ(render::frame_name(42), "frame_00042.png");
  EXPECT_EQ(render::frame_name(42, render::StillFormat::webp), "frame_00042.webp");
}

TEST(Animation, EachFrameIsTheTrajectoryAtItsTime) {
  test::TempDir dir;
  const render::Trajectory walk = synthetic_walk(dir, 0.001);
  const model::Robot robot = model::Robot::table2();
  const render::AnimationOptions options = options_of(320, 180, 20);
  const fs::path out = dir.path() / "frames";
  ASSERT_EQ(render::render_animation(robot, walk, &walk, options, {out.string(), ""}), 7u);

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
  render::render_animation(robot, walk, &walk, options, {again.string(), ""});
  for (const std::string& name : expected)
    EXPECT_EQ(test::slurp(again / name), test::slurp(out / name)) << name;
}

TEST(Animation, FailedRunLeavesNoFrames) {
  test::TempDir dir;
  const render::Trajectory walk = synthetic_walk(dir, 0.01);
  const render::AnimationOptions options = options_of(160, 90, 30);

  // Frame 4 cannot be written (a directory holds its temporary name): frames 0–3, written
  // before it, are removed again.
  const fs::path out = dir.path() / "frames";
  fs::create_directories(out / io::part_path(render::frame_name(4)));
  EXPECT_THROW(
      render::render_animation(model::Robot::table2(), walk, nullptr, options, {out.string(), ""}),
      InputError);
  EXPECT_EQ(names_in(out), std::vector<std::string>{io::part_path(render::frame_name(4))});

  // An output path below a regular file cannot be created.
  const fs::path blocked = fs::path(dir.file("plain", "x")) / "frames";
  EXPECT_THROW(render::render_animation(model::Robot::table2(), walk, nullptr, options,
                                        {blocked.string(), ""}),
               InputError);
}

TEST(Webp, FrameTimesAreTheAccumulatedTimeRoundedToMilliseconds) {
  // 1000 / 30 = 33.3 ms: the starts 0, 33.3, 66.7, 100, … round to 0, 33, 67, 100, …
  std::vector<long long> starts;
  for (std::size_t k = 0; k < 7; ++k) starts.push_back(render::frame_timestamp_ms(k, 30));
  EXPECT_EQ(starts, (std::vector<long long>{0, 33, 67, 100, 133, 167, 200}));
  // Five minutes at 30 fps end at 300 s sharp (33 ms a frame would end at 297 s).
  EXPECT_EQ(render::frame_timestamp_ms(9000, 30), 300000);
  EXPECT_EQ(render::frame_timestamp_ms(1, 16), 63);  // 62.5 ms, halves up
  EXPECT_EQ(render::frame_timestamp_ms(2, 16), 125);
  EXPECT_EQ(render::frame_timestamp_ms(7, 1000), 7);
  EXPECT_EQ(render::frame_timestamp_ms(2, 0.5), 4000);
}

// Images of noise (every pixel a random colour, nothing for a lossy coder to hide in) written
// through the pipeline into a WebP only.
std::vector<render::Image> noise_images(int count, int width, int height) {
  std::mt19937 random(7);
  std::vector<render::Image> out(count);
  for (render::Image& image : out) {
    image.resize(width, height);
    for (std::uint8_t& v : image.rgb) v = static_cast<std::uint8_t>(random());
  }
  return out;
}

std::string write_webp(const std::vector<const render::Image*>& frames, double fps,
                       const std::string& file) {
  render::AnimationWriter writer({"", file}, fps);
  for (const render::Image* frame : frames) {
    render::Image* image = writer.acquire();
    *image = *frame;
    writer.submit(image);
  }
  EXPECT_EQ(writer.finish(), frames.size());
  return test::slurp(file);
}

TEST(Animation, WebpIsLosslessAndMergesARepeatedFrame) {
  test::TempDir dir;
  const std::vector<render::Image> noise = noise_images(3, 37, 23);
  const auto webp = test::read_webp(
      write_webp({&noise[0], &noise[1], &noise[2]}, 30, (dir.path() / "noise.webp").string()));
  ASSERT_TRUE(webp.ok);
  EXPECT_EQ(webp.width, 37);
  EXPECT_EQ(webp.height, 23);
  EXPECT_EQ(webp.loop_count, 0u);  // forever
  ASSERT_EQ(webp.frame_count, 3u);
  ASSERT_EQ(webp.frames.size(), 3u);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(webp.frames[k], test::opaque_rgba(noise[k])) << k;
  EXPECT_EQ(webp.end_ms, (std::vector<int>{33, 67, 100}));

  // A frame equal to the one before it: libwebp shows the one frame for both durations.
  const auto merged = test::read_webp(write_webp({&noise[0], &noise[1], &noise[1], &noise[2]}, 30,
                                                 (dir.path() / "repeat.webp").string()));
  ASSERT_EQ(merged.frames.size(), 3u);
  EXPECT_EQ(merged.frames[1], test::opaque_rgba(noise[1]));
  EXPECT_EQ(merged.end_ms, (std::vector<int>{33, 100, 133}));
}

TEST(Animation, WebpHoldsThePngFramesExactly) {
  test::TempDir dir;
  const render::Trajectory walk = synthetic_walk(dir, 0.001);
  const model::Robot robot = model::Robot::table2();
  const render::AnimationOptions options = options_of(320, 180, 30);
  const fs::path frames = dir.path() / "frames", both = dir.path() / "both";
  const std::string file = (dir.path() / "walk.webp").string();
  ASSERT_EQ(render::render_animation(robot, walk, &walk, options, {frames.string(), ""}), 10u);
  ASSERT_EQ(render::render_animation(robot, walk, &walk, options,
                                     {both.string(), (dir.path() / "both.webp").string()}),
            10u);
  ASSERT_EQ(render::render_animation(robot, walk, &walk, options, {"", file}), 10u);

  const auto webp = test::read_webp(test::slurp(file));
  ASSERT_TRUE(webp.ok);
  EXPECT_EQ(webp.width, 320);
  EXPECT_EQ(webp.height, 180);
  EXPECT_EQ(webp.loop_count, 0u);
  ASSERT_EQ(webp.frames.size(), 10u);
  for (std::size_t k = 0; k < 10; ++k) {
    const render::Image png = test::read_png((frames / render::frame_name(k)).string());
    ASSERT_EQ(png.width, 320);
    EXPECT_TRUE(webp.frames[k] == test::opaque_rgba(png)) << "frame " << k;
    // Both at once: the same PNG bytes as the PNGs alone.
    EXPECT_EQ(test::slurp(both / render::frame_name(k)),
              test::slurp(frames / render::frame_name(k)))
        << k;
  }
  EXPECT_EQ(webp.end_ms, (std::vector<int>{33, 67, 100, 133, 167, 200, 233, 267, 300, 333}));
  // The same bytes with the PNGs or without, and again.
  EXPECT_EQ(test::slurp(dir.path() / "both.webp"), test::slurp(file));
  const std::string again = (dir.path() / "again.webp").string();
  render::render_animation(robot, walk, &walk, options, {"", again});
  EXPECT_EQ(test::slurp(again), test::slurp(file));
}

// A WebP still is lossless: noise (the worst case for a predictor) decodes to its pixels.
TEST(Webp, StillIsLossless) {
  for (const render::Image& image : noise_images(2, 37, 23)) {
    std::vector<std::uint8_t> bytes;
    render::encode_webp(image, bytes);
    const std::string file(bytes.begin(), bytes.end());
    EXPECT_EQ(file.substr(0, 4), "RIFF");
    EXPECT_EQ(file.substr(8, 8), "WEBPVP8L");
    EXPECT_EQ(test::read_webp_still(file), test::opaque_rgba(image));
  }
}

// WebP stills: each is the rendered frame exactly, as the PNG of the same frame is; the same
// input gives the same bytes.
TEST(Animation, WebpStillsHoldTheFramesExactly) {
  test::TempDir dir;
  const render::Trajectory walk = synthetic_walk(dir, 0.001);
  const model::Robot robot = model::Robot::table2();
  const render::AnimationOptions options = options_of(320, 180, 30);
  const fs::path pngs = dir.path() / "pngs", stills = dir.path() / "stills",
                 again = dir.path() / "again";
  ASSERT_EQ(render::render_animation(robot, walk, &walk, options, {pngs.string(), ""}), 10u);
  render::AnimationTimes times;
  ASSERT_EQ(render::render_animation(robot, walk, &walk, options,
                                     {stills.string(), "", render::StillFormat::webp}, &times),
            10u);
  EXPECT_GT(times.render_seconds, 0.0);
  EXPECT_GT(times.encode_seconds, 0.0);
  render::render_animation(robot, walk, &walk, options,
                           {again.string(), "", render::StillFormat::webp});
  for (std::size_t k = 0; k < 10; ++k) {
    const std::string name = render::frame_name(k, render::StillFormat::webp);
    const std::string still = test::slurp(stills / name);
    const std::vector<std::uint8_t> png =
        test::opaque_rgba(test::read_png((pngs / render::frame_name(k)).string()));
    ASSERT_EQ(png.size(), 320u * 180 * 4);
    EXPECT_TRUE(test::read_webp_still(still) == png) << "frame " << k;
    EXPECT_EQ(test::slurp(again / name), still) << "frame " << k;
  }
}

TEST(Animation, FailedWebpRunLeavesNothing) {
  test::TempDir dir;
  const render::Trajectory walk = synthetic_walk(dir, 0.01);
  const model::Robot robot = model::Robot::table2();
  const render::AnimationOptions options = options_of(160, 90, 30);

  // Frame 4's PNG cannot be written: neither the PNGs before it nor the WebP remain.
  const fs::path out = dir.path() / "frames";
  fs::create_directories(out / io::part_path(render::frame_name(4)));
  const std::string file = (dir.path() / "walk.webp").string();
  EXPECT_THROW(render::render_animation(robot, walk, nullptr, options, {out.string(), file}),
               InputError);
  EXPECT_EQ(names_in(out), std::vector<std::string>{io::part_path(render::frame_name(4))});
  EXPECT_EQ(names_in(dir.path()), (std::vector<std::string>{"frames", "walk.csv"}));

  // A WebP in a folder that does not exist, or where a folder is: refused before any frame.
  for (const std::string& bad : {(dir.path() / "none" / "walk.webp").string(), out.string()}) {
    try {
      render::render_animation(robot, walk, nullptr, options, {"", bad});
      ADD_FAILURE() << bad;
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(bad + ": cannot be written (", 0), 0u) << e.what();
    }
  }
  EXPECT_EQ(names_in(dir.path()), (std::vector<std::string>{"frames", "walk.csv"}));
}

}  // namespace
}  // namespace biped9
