// The report's figures: the plots that show heights (Fig. 6) show the ground under the feet.
#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "model/robot.hpp"
#include "render/figure.hpp"
#include "report/figures.hpp"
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

}  // namespace
}  // namespace biped9::report
