// One renderer draws the figures of several scenarios, as a report's worker does: each figure
// comes out as a new renderer draws it, whatever was drawn before.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "model/robot.hpp"
#include "render/plot.hpp"
#include "report/figures.hpp"
#include "report/report.hpp"
#include "sim/run.hpp"
#include "sim/scenario.hpp"

namespace biped9::report {
namespace {

std::vector<FigureSpec> figures_of(const char* name, const model::Robot& robot) {
  return scenario_figures(sim::run_scenario(sim::find_scenario(name), robot), robot);
}

// The walk's figures, then the step's: before the stencil was cleared whole with each drawing,
// the step's hip and ankle paths, torques and momenta differed at the edge of the data area
// (up to 120 of 255 in 3 pixels).
TEST(SharedRenderer, DrawsEachFigureAsANewRendererDoes) {
  const model::Robot robot = model::Robot::table2();
  render::Renderer shared(kPlotWidth, kPlotHeight);
  render::Image image;
  for (const FigureSpec& f : figures_of("walk", robot)) render::render_plot(shared, f.plot, image);
  for (const FigureSpec& f : figures_of("step", robot)) {
    render::Image reused, fresh;
    render::render_plot(shared, f.plot, reused);
    render::Renderer renderer(kPlotWidth, kPlotHeight);
    render::render_plot(renderer, f.plot, fresh);
    EXPECT_TRUE(reused.rgb == fresh.rgb) << f.slug;
  }
}

}  // namespace
}  // namespace biped9::report
