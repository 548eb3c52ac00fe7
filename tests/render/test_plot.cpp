// Plots: data land on the pixels of the layout's data-to-pixel map, on linear and log axes,
// with the phases shaded behind them and the background elsewhere; any image size draws.
#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

#include "render/figure.hpp"
#include "render/pixels.hpp"
#include "render/plot.hpp"

namespace biped9 {
namespace {

using test::pixel_at;
using test::rgb_of;

// Tall enough that the series' lines are 3.75 pixels wide: every sample of the pixel holding a
// point of the line is covered.
constexpr int kPlotWidth = 1000, kPlotHeight = 1080;

struct Rendered {
  render::PlotLayout layout;
  render::Image image;
};

Rendered render_spec(const render::PlotSpec& spec) {
  render::Renderer renderer(kPlotWidth, kPlotHeight);
  Rendered out;
  out.layout = render::layout_plot(spec, kPlotWidth, kPlotHeight, renderer.font());
  render::draw_plot(renderer.painter(), spec, out.layout, kPlotHeight);
  renderer.render(render::kPlotBackground, out.image);
  return out;
}

TEST(Plot, LayoutMapsTheRangesOntoTheDataArea) {
  render::PlotSpec spec;
  spec.series.push_back({"y", {0, 10}, {0, 25}, std::nullopt});
  spec.x_range = render::AxisRange{0, 10};
  spec.y_range = render::AxisRange{0, 25};
  render::Renderer renderer(kPlotWidth, kPlotHeight);
  const render::PlotLayout layout =
      render::layout_plot(spec, kPlotWidth, kPlotHeight, renderer.font());
  const render::Rect& a = layout.area;
  EXPECT_EQ(layout.to_pixels(0, 0), render::Vec2(a.x, a.bottom()));
  EXPECT_EQ(layout.to_pixels(10, 25), render::Vec2(a.right(), a.y));
  EXPECT_EQ(layout.to_pixels(5, 12.5), render::Vec2(a.x + 0.5f * a.width, a.y + 0.5f * a.height));
  EXPECT_GT(a.width, 0.8f * kPlotWidth);
  EXPECT_GT(a.height, 0.7f * kPlotHeight);

  // Default ranges: x the data's extent, y padded by 5 % of its span.
  spec.x_range.reset();
  spec.y_range.reset();
  const render::PlotLayout fit =
      render::layout_plot(spec, kPlotWidth, kPlotHeight, renderer.font());
  EXPECT_EQ(fit.x.min, 0.0);
  EXPECT_EQ(fit.x.max, 10.0);
  EXPECT_DOUBLE_EQ(fit.y.min, -1.25);
  EXPECT_DOUBLE_EQ(fit.y.max, 26.25);
}

TEST(Plot, KnownLineLandsOnTheExpectedPixels) {
  // y = 2x + 1 over [0, 10] × [0, 25]: a diagonal; points 5 units above and below it are clear
  // of the line, the grid (every 2 in x, 5 in y) and the legend (in an empty corner).
  render::PlotSpec spec;
  spec.title = "y = 2x + 1";
  spec.x_label = "x (m)";
  spec.y_label = "y (m)";
  std::vector<double> x, y;
  for (int i = 0; i <= 100; ++i) {
    x.push_back(0.1 * i);
    y.push_back(2 * x.back() + 1);
  }
  spec.series.push_back({"2x + 1", x, y, std::nullopt});
  spec.x_range = render::AxisRange{0, 10};
  spec.y_range = render::AxisRange{0, 25};
  const Rendered r = render_spec(spec);

  const test::Rgb line = rgb_of(render::kSeriesPalette[0]);
  for (const double xi : {1.3, 3.1, 4.7, 6.9, 8.3})
    EXPECT_EQ(pixel_at(r.image, r.layout.to_pixels(xi, 2 * xi + 1)), line) << "x = " << xi;
  for (const double xi : {3.1, 4.7, 6.9})
    for (const double dy : {-6.0, 6.0})
      EXPECT_EQ(pixel_at(r.image, r.layout.to_pixels(xi, 2 * xi + 1 + dy)),
                rgb_of(render::kPlotBackground))
          << "x = " << xi << ", dy = " << dy;
}

TEST(Plot, LogAxisMakesAnExponentialStraight) {
  // y = 10^x on a log axis over 4 decades: points between the decades are on a straight line.
  render::PlotSpec spec;
  spec.log_y = true;
  std::vector<double> x, y;
  for (int i = 0; i <= 400; ++i) {
    x.push_back(0.01 * i);
    y.push_back(std::pow(10.0, x.back()));
  }
  spec.series.push_back({"10^x", x, y, std::nullopt});
  spec.x_range = render::AxisRange{0, 4};
  spec.y_range = render::AxisRange{1, 1e4};
  spec.phases = {{0.0, 1.5, render::Phase::flight}, {1.5, 2.5, render::Phase::single1}};
  const Rendered r = render_spec(spec);

  // The line is straight in pixels: 10^x lands at the linear interpolation of the ends.
  const render::Vec2 start = r.layout.to_pixels(0, 1), end = r.layout.to_pixels(4, 1e4);
  for (const double xi : {0.7, 1.9, 3.3}) {
    const render::Vec2 p = r.layout.to_pixels(xi, std::pow(10.0, xi));
    const render::Vec2 straight = start + static_cast<float>(xi / 4) * (end - start);
    EXPECT_NEAR(p.x(), straight.x(), 1e-3);
    EXPECT_NEAR(p.y(), straight.y(), 1e-3);
    EXPECT_EQ(pixel_at(r.image, p), rgb_of(render::kSeriesPalette[0])) << "x = " << xi;
  }
  // Under the line, between the minor grid lines at 3 and 4: shaded in the single-support span,
  // background in flight.
  const test::Rgb flight = pixel_at(r.image, r.layout.to_pixels(1.1, 3.5));
  EXPECT_EQ(flight, rgb_of(render::kPlotBackground));
  const test::Rgb shaded = pixel_at(r.image, r.layout.to_pixels(2.1, 3.5));
  const std::array<double, 3> expected =
      test::blend(render::kLegColors[0].with_alpha(0.13f), render::kPlotBackground);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(shaded[c], expected[c], 1.0) << "channel " << c;
}

TEST(Plot, PhaseSpansTileTheRows) {
  using render::Phase;
  const std::vector<double> t = {0, 1, 2, 3, 4, 5};
  const std::vector<Phase> phase = {Phase::flight,  Phase::flight,         Phase::single1,
                                    Phase::single1, Phase::double_support, Phase::single2};
  const std::vector<render::PhaseSpan> spans = render::phase_spans(t, phase);
  ASSERT_EQ(spans.size(), 4u);
  EXPECT_EQ(spans[0].x_begin, 0.0);
  EXPECT_EQ(spans[0].x_end, 2.0);
  EXPECT_EQ(spans[1].phase, Phase::single1);
  EXPECT_EQ(spans[1].x_end, 4.0);
  EXPECT_EQ(spans[2].x_end, 5.0);
  EXPECT_EQ(spans[3].x_begin, 5.0);
  EXPECT_EQ(spans[3].x_end, 5.0);
}

// Images smaller than the margins' text (the y label, tick labels, title): the data area is
// empty, never inverted, and the plot is drawn, cut at the image's edges.
TEST(Plot, DrawsAtSizesTooSmallForItsMargins) {
  render::PlotSpec spec;
  spec.title = "a title";
  spec.x_label = "t (s)";
  spec.y_label = "angle (rad)";
  spec.series.push_back({"q1", {0, 1, 2}, {-0.5, 0.25, 1}, std::nullopt});
  spec.phases = {{0, 1, render::Phase::single1}, {1, 2, render::Phase::double_support}};
  for (const auto& [w, h] : std::vector<std::pair<int, int>>{
           {1, 1}, {64, 36}, {100, 50}, {250, 50}, {120, 720}, {1280, 60}, {1, 8192}}) {
    render::Renderer renderer(w, h);
    const render::PlotLayout layout = render::layout_plot(spec, w, h, renderer.font());
    EXPECT_GE(layout.area.width, 0.0f) << w << "x" << h;
    EXPECT_GE(layout.area.height, 0.0f) << w << "x" << h;
    render::Image image;
    ASSERT_NO_THROW(render::render_plot(renderer, spec, image)) << w << "x" << h;
    EXPECT_EQ(image.width, w);
    EXPECT_EQ(image.height, h);
  }
}

TEST(Plot, NothingToDrawIsRefused) {
  render::PlotSpec spec;
  spec.log_y = true;
  spec.series.push_back({"negative", {0, 1}, {-1, -2}, std::nullopt});
  render::Font font(render::Font::default_path());
  EXPECT_THROW(render::layout_plot(spec, kPlotWidth, kPlotHeight, font), std::invalid_argument);
  spec.series[0].y = {1};
  EXPECT_THROW(render::layout_plot(spec, kPlotWidth, kPlotHeight, font), std::invalid_argument);
}

}  // namespace
}  // namespace biped9
