// Render benchmarks at 1280×720 with 4× MSAA (llvmpipe: LP_NUM_THREADS sets its rasterizer
// threads), by the OpenGL backend that BIPED9_GL names, and the frame encoders at the report's
// 640×360. No timing is asserted anywhere.
#include <benchmark/benchmark.h>

#include "render/png.hpp"
#include "render/webp.hpp"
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

// A renderer's set-up at the report's 640×360 (OpenGL context, framebuffers, shaders, glyph
// atlas) and its first frame, whose shaders llvmpipe compiles then: what each renderer that the
// report creates costs before it renders.
void BM_NewRendererAndFirstFrame(benchmark::State& state) {
  for (auto _ : state) {
    WalkingFrame frame(640, 360);
    frame.render();
    benchmark::DoNotOptimize(frame.image.rgb.data());
  }
}
BENCHMARK(BM_NewRendererAndFirstFrame)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

// A frame at the report's 640×360 with a renderer already in use.
void BM_ReportFrame(benchmark::State& state) {
  WalkingFrame frame(640, 360);
  frame.render();
  int k = 0;
  for (auto _ : state) {
    frame.render(++k % 30);
    benchmark::DoNotOptimize(frame.image.rgb.data());
  }
}
BENCHMARK(BM_ReportFrame)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

// 30 consecutive frames of a moving robot at the report's 640×360.
std::vector<render::Image> report_frames() {
  WalkingFrame frame(640, 360);
  std::vector<render::Image> out;
  for (int k = 0; k < 30; ++k) {
    frame.render(k);
    out.push_back(frame.image);
  }
  return out;
}

// A report frame as a still: PNG (Arg 0) or lossless WebP (Arg 1), bytes per frame.
void BM_EncodeReportStill(benchmark::State& state) {
  const std::vector<render::Image> frames = report_frames();
  std::vector<std::uint8_t> out;
  std::size_t k = 0, bytes = 0;
  for (auto _ : state) {
    const render::Image& image = frames[k++ % frames.size()];
    if (state.range(0) == 0)
      render::encode_png(image, out);
    else
      render::encode_webp(image, out);
    bytes += out.size();
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["bytes"] = static_cast<double>(bytes) / static_cast<double>(k);
}
BENCHMARK(BM_EncodeReportStill)
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

// A report frame added to an animated WebP (WebPAnimEncoder), bytes per frame of the file.
void BM_EncodeReportAnimationFrame(benchmark::State& state) {
  const std::vector<render::Image> frames = report_frames();
  render::WebpAnimation animation(640, 360, 30);
  std::size_t k = 0;
  for (auto _ : state) animation.add(frames[k++ % frames.size()]);
  state.counters["bytes"] = static_cast<double>(animation.finish().size()) / static_cast<double>(k);
}
BENCHMARK(BM_EncodeReportAnimationFrame)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

}  // namespace
