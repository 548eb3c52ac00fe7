// The report's figures: the plots that show heights (Fig. 6) show the ground under the feet.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "model/robot.hpp"
#include "render/figure.hpp"
#include "render/plot.hpp"
#include "report/figures.hpp"
#include "report/report.hpp"
#include "sim/run.hpp"
#include "sim/scenario.hpp"

namespace biped9::report {
namespace {

const FigureSpec& figure(const std::vector<FigureSpec>& figures, const std::string& slug) {
  const auto found = std::find_if(figures.begin(), figures.end(),
                                  [&](const FigureSpec& f) { return f.slug == slug; });
  if (found == figures.end()) throw std::runtime_error("no figure " + slug);
  return *found;
}

// On the stairs, each path plot's first series is the ground's profile over the x extent of the
// paths (its corners, risers as two points), drawn in the frames' ground colour, and Fig. 6a
// reaches 5 cm below the lowest tread.
TEST(Figures, PathPlotsShowTheGroundUnderTheFeet) {
  const model::Robot robot = model::Robot::table2();
  const sim::Scenario stairs = sim::find_scenario(BIPED9_ASSETS "/scenarios/stairs.json");
  const std::vector<FigureSpec> figures = scenario_figures(sim::run_scenario(stairs, robot), robot);
  for (const char* slug : {"fig6-paths", "fig6-ankles"}) {
    const render::PlotSpec& p = figure(figures, slug).plot;
    ASSERT_GE(p.series.size(), 3u) << slug;
    const render::Series& ground = p.series.front();
    EXPECT_EQ(ground.name, "ground") << slug;
    ASSERT_TRUE(ground.color.has_value());
    EXPECT_EQ(ground.color->r, render::kGroundLine.r);
    EXPECT_EQ(ground.color->g, render::kGroundLine.g);
    EXPECT_EQ(ground.color->b, render::kGroundLine.b);
    double x0 = 1e9, x1 = -1e9;
    for (std::size_t i = 1; i < p.series.size(); ++i)
      for (double x : p.series[i].x) x0 = std::min(x0, x), x1 = std::max(x1, x);
    std::vector<double> xs, ys;
    for (const model::Vector2& q : stairs.ground.profile(x0, x1)) {
      xs.push_back(q.x());
      ys.push_back(q.y());
    }
    EXPECT_EQ(ground.x, xs) << slug;
    EXPECT_EQ(ground.y, ys) << slug;
    EXPECT_GE(ground.x.size(), 2u + 2 * 8) << slug;  // up 4 risers and down 4, two points each
  }
  const render::PlotSpec& paths = figure(figures, "fig6-paths").plot;
  ASSERT_TRUE(paths.y_range.has_value());
  const std::vector<double>& y = paths.series.front().y;
  EXPECT_EQ(paths.y_range->min, *std::min_element(y.begin(), y.end()) - 0.05);
}

// Every figure of the gait scenarios' sections, at the report's plot size: no point of any
// series, nor any point along a segment between two (eight per segment), lies under the
// legend's box grown by the line's half width.
TEST(Figures, LegendsCoverNoData) {
  const model::Robot robot = model::Robot::table2();
  render::Font font(render::Font::default_path());
  for (const char* name : {"step", "walk", "jump", "run", "flight"}) {
    const std::vector<FigureSpec> figures =
        scenario_figures(sim::run_scenario(sim::find_scenario(name), robot), robot);
    for (const FigureSpec& f : figures) {
      const render::PlotLayout layout = render::layout_plot(f.plot, kPlotWidth, kPlotHeight, font);
      ASSERT_TRUE(layout.legend) << name << " " << f.slug;
      const float reach = 1.25f * kPlotHeight / 720.0f;
      const render::Rect& b = *layout.legend;
      const auto under = [&](const render::Vec2& q) {
        return q.x() >= b.x - reach && q.x() <= b.right() + reach && q.y() >= b.y - reach &&
               q.y() <= b.bottom() + reach;
      };
      for (const render::Series& s : f.plot.series)
        for (std::size_t i = 0; i < s.x.size(); ++i) {
          if (!std::isfinite(s.y[i]) || (f.plot.log_y && s.y[i] <= 0)) continue;
          const render::Vec2 q = layout.to_pixels(s.x[i], s.y[i]);
          ASSERT_FALSE(under(q)) << name << " " << f.slug << " " << s.name << " row " << i;
          if (i == 0 || !std::isfinite(s.y[i - 1]) || (f.plot.log_y && s.y[i - 1] <= 0)) continue;
          const render::Vec2 p = layout.to_pixels(s.x[i - 1], s.y[i - 1]);
          for (int k = 1; k < 8; ++k)
            ASSERT_FALSE(under(p + (q - p) * (k / 8.0f)))
                << name << " " << f.slug << " " << s.name << " segment " << i;
        }
    }
  }
}

}  // namespace
}  // namespace biped9::report
