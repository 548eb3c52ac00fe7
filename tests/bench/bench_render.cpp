// Render benchmarks at 1280×720 with 4× MSAA (llvmpipe: LP_NUM_THREADS sets its rasterizer
// threads). No timing is asserted anywhere.
#include <benchmark/benchmark.h>

#include "model/robot.hpp"
#include "render/figure.hpp"
#include "render/png.hpp"
#include "render/renderer.hpp"

namespace {

using namespace biped9;

// A single-support pose of a walk with its toe wrench and two past footprints, and a renderer.
struct WalkingFrame {
  model::Robot robot = model::Robot::table2();
  std::vector<render::Footprint> prints = {{0, 0.2, {0.1, 0}, {0.4, 0}},
                                           {1, 0.7, {0.6, 0}, {0.9, 0}}};
  render::Renderer renderer{1280, 720};
  render::Image image;

  // Records, renders, resolves and reads back the frame into `image`.
  void render() {
    render::FrameInput in;
    in.robot = &robot;
    in.sample.t = 1.234;
    in.sample.q << 0.8, 1.08, 0.04, 0.35, -0.25, -0.1, -0.3, -0.6, 0.45;
    in.sample.phase = render::Phase::single1;
    in.sample.wrench = std::array<render::Wrench, 2>{render::Wrench{60, 880, -90}, {}};
    in.footprints = &prints;
    render::draw_frame(renderer.painter(), 1280, 720, in);
    renderer.render(render::kFrameBackground, image);
  }
};

// The whole frame: record, render, resolve, read back and PNG-encode.
void BM_RenderFrame(benchmark::State& state) {
  WalkingFrame frame;
  std::vector<std::uint8_t> png;
  for (auto _ : state) {
    frame.render();
    render::encode_png(frame.image, png);
    benchmark::DoNotOptimize(png.data());
  }
  state.counters["png_bytes"] = static_cast<double>(png.size());
}
BENCHMARK(BM_RenderFrame)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

// The rendering thread's share of `biped9 render`: record, render, resolve and read back.
void BM_DrawFrame(benchmark::State& state) {
  WalkingFrame frame;
  for (auto _ : state) {
    frame.render();
    benchmark::DoNotOptimize(frame.image.rgb.data());
  }
}
BENCHMARK(BM_DrawFrame)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

// The encoding thread's share: one frame to PNG in memory.
void BM_EncodeFramePng(benchmark::State& state) {
  WalkingFrame frame;
  frame.render();
  std::vector<std::uint8_t> png;
  for (auto _ : state) {
    render::encode_png(frame.image, png);
    benchmark::DoNotOptimize(png.data());
  }
  state.counters["png_bytes"] = static_cast<double>(png.size());
}
BENCHMARK(BM_EncodeFramePng)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

}  // namespace
