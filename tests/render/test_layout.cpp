// Layout at every size: the frames' camera keeps the whole figure of every built-in scenario, at
// every frame time, inside the viewport that the header and the legend leave free; no text of
// a frame or a plot overlaps another (their boxes, as the painter records them, are disjoint)
// at sizes from the smallest to the largest the commands allow, the axes' tick labels included
// for a range as narrow as 1e6 + k · 1e-7.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "io/csv.hpp"
#include "model/robot.hpp"
#include "render/animation.hpp"
#include "render/figure.hpp"
#include "render/plot.hpp"
#include "render/trajectory.hpp"
#include "sim/run.hpp"
#include "sim/scenario.hpp"

namespace biped9 {
namespace {

render::Font& font() {
  static render::Font f(render::Font::default_path());
  return f;
}

bool inside(const render::Vec2& p, const render::Rect& r, float margin) {
  return p.x() >= r.x + margin && p.x() <= r.right() - margin && p.y() >= r.y + margin &&
         p.y() <= r.bottom() - margin;
}

// Image sizes: the README's (report 320×180, render 1280×720), the extremes --width and
// --height allow (1 to 8192) and shapes between.
const std::vector<std::pair<int, int>>& sizes() {
  static const std::vector<std::pair<int, int>> s = {
      {320, 180}, {1280, 720}, {640, 360},  {1920, 1080}, {180, 320},  {64, 64},
      {1, 1},     {8192, 64},  {64, 8192},  {8192, 8192}, {300, 1200}, {4096, 256},
      {200, 150}, {100, 700},  {1000, 100}, {2, 8192},    {8192, 2},   {480, 480}};
  return s;
}

// Every pair of `boxes` disjoint; every box inside the width × height image when `in_image`.
void expect_disjoint(const std::vector<render::Rect>& boxes, int width, int height, bool in_image,
                     const std::string& what) {
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const render::Rect& a = boxes[i];
    if (in_image) {
      EXPECT_TRUE(a.x >= 0 && a.y >= 0 && a.right() <= width && a.bottom() <= height)
          << what << " " << width << "x" << height << ": text " << i << " leaves the image";
    }
    for (std::size_t j = i + 1; j < boxes.size(); ++j)
      EXPECT_FALSE(render::overlap(a, boxes[j]))
          << what << " " << width << "x" << height << ": texts " << i << " and " << j << " at ("
          << a.x << ", " << a.y << ", " << a.width << ", " << a.height << ") and (" << boxes[j].x
          << ", " << boxes[j].y << ", " << boxes[j].width << ", " << boxes[j].height << ")";
  }
}

// Every built-in scenario but the torso's (its frames centre the torso's CoM), at the report's
// 10 fps and at each size: every point of the figure projects inside the viewport, by the
// margin, and the viewport is clear of the header and the legend.
TEST(Layout, EveryFrameOfEveryScenarioShowsTheWholeRobot) {
  const model::Robot robot = model::Robot::table2();
  for (const std::string& name : sim::builtin_scenarios()) {
    const sim::Scenario scenario = sim::find_scenario(name);
    if (scenario.kind == sim::ScenarioKind::torso) continue;
    const sim::ScenarioRun run = sim::run_scenario(scenario, robot);
    const render::Trajectory trajectory =
        render::Trajectory::from_table(io::CsvTable::parse(sim::csv_text(run), name));
    const std::size_t n = render::frame_count(trajectory.t_end() - trajectory.t_begin(), 10);
    for (const auto& [width, height] : sizes()) {
      render::FrameInput in;
      in.robot = &robot;
      in.ground = &scenario.ground;
      in.legend_push = trajectory.has_push();
      in.point = trajectory.at(trajectory.t_begin());
      const render::FrameLayout layout = render::frame_layout(font(), width, height, in);
      EXPECT_FALSE(render::overlap(layout.viewport, layout.header_box)) << name;
      EXPECT_FALSE(render::overlap(layout.viewport, layout.legend_box)) << name;
      const float margin =
          std::min(render::kFrameMargin * layout.u,
                   0.25f * std::min(layout.viewport.width, layout.viewport.height));
      for (std::size_t k = 0; k < n; ++k) {
        in.point = trajectory.at(trajectory.t_begin() + static_cast<double>(k) / 10);
        const render::Camera cam = render::frame_camera(layout, in);
        for (const model::Vector2& p : render::figure_points(robot, in.point.q))
          ASSERT_TRUE(inside(cam.to_pixels(p), layout.viewport, margin - 1e-3f))
              << name << " " << width << "x" << height << " t = " << in.point.t << ": (" << p.x()
              << ", " << p.y() << ") m at " << cam.to_pixels(p).transpose();
      }
    }
  }
}

// A frame with every kind of text: the time, the phase, a legend with the ghost and the push,
// both contact forces' magnitudes, the ground's scale.
render::FrameInput busy_frame(const model::Robot& robot) {
  render::FrameInput in;
  in.robot = &robot;
  in.point.t = 12.345;
  in.point.q << 0.8, 1.08, 0.04, 0.35, -0.25, -0.1, -0.3, -0.6, 0.45;
  in.point.phase = render::Phase::double_support;
  in.point.wrench = std::array<render::Wrench, 2>{render::Wrench{60, 480, -9}, {-40, 420, 5}};
  in.point.push = model::Vector2(-120, 30);
  in.ghost = in.point;
  in.ghost->q(0) += 0.3;
  in.ghost_label = "walk_b2d";
  in.legend_push = true;
  return in;
}

TEST(Layout, FrameTextNeverOverlapsTextAtAnySize) {
  const model::Robot robot = model::Robot::table2();
  const render::FrameInput in = busy_frame(robot);
  for (const auto& [width, height] : sizes()) {
    render::Painter painter(font());
    render::draw_frame(painter, width, height, in);
    expect_disjoint(painter.text_boxes(), width, height, true, "frame");
  }
  // At the sizes the README uses, both header and legend are shown, beside the figure.
  for (const auto& [width, height] : {std::pair{320, 180}, {640, 360}, {1280, 720}}) {
    const render::FrameLayout layout = render::frame_layout(font(), width, height, in);
    EXPECT_TRUE(layout.header && layout.legend) << width << "x" << height;
    render::Painter painter(font());
    render::draw_frame(painter, width, height, in);
    EXPECT_GE(painter.text_boxes().size(), 2u + 6u) << width << "x" << height;
  }
}

render::PlotSpec busy_plot(std::vector<double> x) {
  render::PlotSpec spec;
  spec.title = "Fig. 8a: toe forces";
  spec.x_label = "t (s)";
  spec.y_label = "force (N)";
  for (int k = 0; k < 3; ++k) {
    std::vector<double> y;
    for (std::size_t i = 0; i < x.size(); ++i) y.push_back(std::sin(0.1 * i + k) * 400 + 400);
    spec.series.push_back({"series " + std::to_string(k + 1), x, std::move(y), std::nullopt});
  }
  const double mid = x[x.size() / 2];
  spec.phases = {{x.front(), mid, render::Phase::single1},
                 {mid, x.back(), render::Phase::double_support}};
  return spec;
}

void expect_plot_text_disjoint(const render::PlotSpec& spec, const std::string& what) {
  for (const auto& [width, height] : sizes()) {
    render::Painter painter(font());
    const render::PlotLayout layout = render::layout_plot(spec, width, height, font());
    render::draw_plot(painter, spec, layout, height);
    expect_disjoint(painter.text_boxes(), width, height, false, what);
  }
}

TEST(Layout, PlotTextNeverOverlapsTextAtAnySize) {
  std::vector<double> x;
  for (int i = 0; i < 200; ++i) x.push_back(0.01 * i);
  expect_plot_text_disjoint(busy_plot(x), "plot");
}

// x = 1e6 + k · 1e-7 (and other narrow ranges far from zero): ticks fewer, or labels left
// blank, until no two labels overlap; the first tick keeps its label.
TEST(Layout, TickLabelsOfANarrowRangeNeverOverprint) {
  for (const auto& [base, step] :
       {std::pair{1e6, 1e-7}, {1e6, 1e-3}, {-3e8, 1e-2}, {123.456, 1e-12}, {1e-3, 1e-14}}) {
    std::vector<double> x;
    for (int k = 0; k <= 20; ++k) x.push_back(base + k * step);
    const std::string what = "x = " + std::to_string(base) + " + k " + std::to_string(step);
    expect_plot_text_disjoint(busy_plot(x), what);
    render::Painter painter(font());
    render::PlotSpec spec = busy_plot(x);
    spec.title.clear();
    spec.x_label.clear();
    spec.y_label.clear();
    spec.series.resize(1);
    spec.phases.clear();
    const render::PlotLayout layout = render::layout_plot(spec, 1280, 720, font());
    render::draw_plot(painter, spec, layout, 720);
    std::size_t below = 0;  // the x tick labels
    for (const render::Rect& r : painter.text_boxes()) below += r.y > layout.area.bottom();
    EXPECT_GE(below, 1u) << what;
  }
}

// A million points across 1280 pixels: a few vertices per pixel column (the first, lowest,
// highest and last point of each), not per point; every column's lowest and highest point is a
// vertex of the line drawn.
TEST(Layout, DenseSeriesCostsPerPixelColumnNotPerPoint) {
  render::PlotSpec spec;
  std::vector<double> x, y;
  for (int i = 0; i < 1'000'000; ++i) {
    x.push_back(1e-5 * i);
    y.push_back(std::sin(0.37 * i) + 0.1 * std::sin(1e-4 * i));
  }
  spec.series.push_back({"dense", x, y, std::nullopt});
  render::Painter painter(font());
  const render::PlotLayout layout = render::layout_plot(spec, 1280, 720, font());
  render::draw_plot(painter, spec, layout, 720);
  const std::size_t columns = static_cast<std::size_t>(layout.area.width) + 1;
  EXPECT_LT(painter.vertices().size(), 6 * 4 * columns + 20000);
  // The extremes of column 100 (x = area.x + 100 … + 101 px) among the segments' endpoints.
  float low = 1e9f, high = -1e9f;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const render::Vec2 q = layout.to_pixels(x[i], y[i]);
    if (std::floor(q.x()) != std::floor(layout.area.x) + 100) continue;
    low = std::min(low, q.y());
    high = std::max(high, q.y());
  }
  bool has_low = false, has_high = false;
  for (const render::Vertex& v : painter.vertices())
    if (v.kind == static_cast<float>(render::kCapsule))
      for (int e = 0; e < 2; ++e) {
        has_low = has_low ||
                  (v.shape[2 * e] >= std::floor(layout.area.x) + 100 &&
                   v.shape[2 * e] < std::floor(layout.area.x) + 101 && v.shape[2 * e + 1] == low);
        has_high = has_high ||
                   (v.shape[2 * e] >= std::floor(layout.area.x) + 100 &&
                    v.shape[2 * e] < std::floor(layout.area.x) + 101 && v.shape[2 * e + 1] == high);
      }
  EXPECT_TRUE(has_low && has_high);
}

// The largest image draws: no glyph atlas fills, whatever the frame and the plot ask.
TEST(Layout, LargestImageDrawsEveryText) {
  const model::Robot robot = model::Robot::table2();
  render::Font f(render::Font::default_path());
  render::Painter painter(f);
  EXPECT_NO_THROW(render::draw_frame(painter, render::Renderer::kMaxSize,
                                     render::Renderer::kMaxSize, busy_frame(robot)));
  std::vector<double> x;
  for (int i = 0; i < 50; ++i) x.push_back(0.01 * i);
  const render::PlotSpec spec = busy_plot(x);
  EXPECT_NO_THROW(render::draw_plot(
      painter, spec,
      render::layout_plot(spec, render::Renderer::kMaxSize, render::Renderer::kMaxSize, f),
      render::Renderer::kMaxSize));
  EXPECT_GT(f.pages(), 1u);
}

}  // namespace
}  // namespace biped9
