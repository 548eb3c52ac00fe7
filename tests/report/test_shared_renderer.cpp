// One renderer draws the figures and frames of several scenarios, as a report's worker does:
// each comes out byte for byte as a new renderer draws it, whatever was drawn before and in
// whichever order.
#include <gtest/gtest.h>

#include <functional>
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

// One drawing: records into the renderer's painter and renders into the image.
using Drawing = std::function<void(render::Renderer&, render::Image&)>;

const model::Robot& table2() {
  static const model::Robot robot = model::Robot::table2();
  return robot;
}

std::vector<Drawing> plots_of(const char* name) {
  std::vector<Drawing> out;
  const sim::ScenarioRun run = sim::run_scenario(sim::find_scenario(name), table2());
  for (FigureSpec& f : scenario_figures(run, table2()))
    out.push_back([plot = std::move(f.plot)](render::Renderer& r, render::Image& image) {
      render::render_plot(r, plot, image);
    });
  return out;
}

// Frames of the scenario at five of its samples, the second and fourth with the pose of the
// sample before drawn as a ghost.
std::vector<Drawing> frames_of(const char* name) {
  const sim::ScenarioRun run = sim::run_scenario(sim::find_scenario(name), table2());
  const std::vector<sim::Sample>& samples = run.sim.samples;
  std::vector<Drawing> out;
  for (std::size_t k = 0; k < 5; ++k) {
    render::FrameInput in;
    in.robot = &table2();
    const std::size_t i = (samples.size() - 1) * (k + 1) / 6;
    in.point.t = samples[i].t;
    in.point.q = samples[i].q;
    if (k % 2 == 1) {
      in.ghost = render::TrajectoryPoint{};
      in.ghost->q = samples[i - 1].q;
      in.ghost_label = "ghost";
    }
    out.push_back([in, ground = run.scenario.ground](render::Renderer& r, render::Image& image) {
      render::FrameInput with_ground = in;
      with_ground.ground = &ground;
      render::draw_frame(r.painter(), r.width(), r.height(), with_ground);
      r.render(render::kFrameBackground, image);
    });
  }
  return out;
}

// Each drawing's pixels, drawn one after the other on `renderer`.
std::vector<render::Image> draw_all(render::Renderer& renderer, const std::vector<Drawing>& all) {
  std::vector<render::Image> out(all.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i](renderer, out[i]);
  return out;
}

// A's drawings then B's on one renderer, B's then A's on another, and each on a new one: every
// image the same bytes in all three.
void expect_order_free(const std::vector<Drawing>& a, const std::vector<Drawing>& b, int width,
                       int height) {
  std::vector<Drawing> ab = a, ba = b;
  ab.insert(ab.end(), b.begin(), b.end());
  ba.insert(ba.end(), a.begin(), a.end());
  render::Renderer first(width, height), second(width, height);
  const std::vector<render::Image> in_ab = draw_all(first, ab), in_ba = draw_all(second, ba);
  for (std::size_t i = 0; i < ab.size(); ++i) {
    const std::size_t j = i < a.size() ? b.size() + i : i - a.size();  // the same drawing in ba
    render::Image fresh;
    render::Renderer renderer(width, height);
    ab[i](renderer, fresh);
    EXPECT_TRUE(in_ab[i].rgb == fresh.rgb) << "drawing " << i << ", A then B";
    EXPECT_TRUE(in_ba[j].rgb == fresh.rgb) << "drawing " << i << ", B then A";
  }
}

// The walk's figures and the step's: before the stencil was cleared whole with each drawing, the
// step's hip and ankle paths, torques and momenta drawn after the walk's differed at the edge of
// the data area (up to 120 of 255 in 3 pixels), as did a plot of `--scenario step` alone and of
// the whole report.
TEST(SharedRenderer, DrawsEachFigureAsANewRendererDoesInEitherOrder) {
  expect_order_free(plots_of("walk"), plots_of("step"), kPlotWidth, kPlotHeight);
}

// The stairs' frames (their ground a profile) and the jump's, some with a ghost.
TEST(SharedRenderer, DrawsEachFrameAsANewRendererDoesInEitherOrder) {
  expect_order_free(frames_of("stairs"), frames_of("jump"), 320, 180);
}

}  // namespace
}  // namespace biped9::report
