// A single-support pose of a walk with its toe wrench and two past footprints, drawn (by default
// at 1280×720): the frame of the render benchmarks and of the backends' pixel comparison.
#pragma once

#include <array>
#include <vector>

#include "model/robot.hpp"
#include "render/figure.hpp"
#include "render/renderer.hpp"

namespace biped9::test {

struct WalkingFrame {
  explicit WalkingFrame(int width = 1280, int height = 720,  // pixels
                        render::GlBackend backend = render::gl_backend_from_environment())
      : width(width), height(height), renderer(width, height, backend) {}

  model::Robot robot = model::Robot::table2();
  std::vector<render::Footprint> prints = {{0, 0.2, {0.1, 0}, {0.4, 0}},
                                           {1, 0.7, {0.6, 0}, {0.9, 0}}};
  int width, height;
  render::Renderer renderer;
  render::Image image;

  // The pose at t = 1.234 s, without ghost; `step` moves it on (1/30 s, and 0.01 m forward and
  // 0.01 rad at each joint per step), as from one frame to the next.
  render::FrameInput input(int step = 0) const {
    render::FrameInput in;
    in.robot = &robot;
    in.point.t = 1.234 + step / 30.0;
    in.point.q << 0.8, 1.08, 0.04, 0.35, -0.25, -0.1, -0.3, -0.6, 0.45;
    in.point.q.array() += 0.01 * step;
    in.point.phase = render::Phase::single1;
    in.point.wrench = std::array<render::Wrench, 2>{render::Wrench{60, 880, -90}, {}};
    in.footprints = &prints;
    return in;
  }
  // Records, renders, resolves and reads back `in` into `image`.
  void render(const render::FrameInput& in) {
    render::draw_frame(renderer.painter(), width, height, in);
    renderer.render(render::kFrameBackground, image);
  }
  void render(int step = 0) { render(input(step)); }
};

}  // namespace biped9::test
