// Render benchmarks at 1280×720 with 4× MSAA (llvmpipe: LP_NUM_THREADS sets its rasterizer
// threads), by the OpenGL backend that BIPED9_GL names. No timing is asserted anywhere.
#include <benchmark/benchmark.h>

#include "render/png.hpp"
#include "support/walking_frame.hpp"

namespace {

using namespace biped9;

using test::WalkingFrame;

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
