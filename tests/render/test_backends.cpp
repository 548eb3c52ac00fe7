// The OpenGL backends: BIPED9_GL chooses among those built in and refuses anything else, and
// OSMesa and EGL (both llvmpipe) draw the same frame and the same plot to the same bytes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <string>

#include "io/input_error.hpp"
#include "render/plot.hpp"
#include "support/walking_frame.hpp"

namespace biped9 {
namespace {

using render::GlBackend;

// Sets BIPED9_GL for the scope (unset for nullopt), restoring it afterwards.
class ScopedBackendVariable {
 public:
  explicit ScopedBackendVariable(std::optional<std::string> value) {
    if (const char* old = std::getenv("BIPED9_GL")) old_ = old;
    set(value);
  }
  ~ScopedBackendVariable() { set(old_); }

 private:
  static void set(const std::optional<std::string>& value) {
    if (value)
      setenv("BIPED9_GL", value->c_str(), 1);
    else
      unsetenv("BIPED9_GL");
  }
  std::optional<std::string> old_;
};

bool built(GlBackend backend) {
  const auto& all = render::built_gl_backends();
  return std::find(all.begin(), all.end(), backend) != all.end();
}

TEST(GlBackend, UnsetOrEmptyIsTheDefaultOsmesaFirst) {
  const GlBackend expected = built(GlBackend::osmesa) ? GlBackend::osmesa : GlBackend::egl;
  EXPECT_EQ(render::built_gl_backends().front(), expected);
  for (const std::optional<std::string>& value : {std::optional<std::string>{}, {""}}) {
    ScopedBackendVariable variable(value);
    EXPECT_EQ(render::gl_backend_from_environment(), expected);
  }
}

TEST(GlBackend, EachBuiltBackendIsChosenByName) {
  for (const GlBackend backend : render::built_gl_backends()) {
    ScopedBackendVariable variable(render::gl_backend_name(backend));
    EXPECT_EQ(render::gl_backend_from_environment(), backend);
    const render::GlContext context;
    EXPECT_EQ(context.backend(), backend);
  }
}

TEST(GlBackend, AnyOtherValueIsRefusedNamingTheVariableAndTheChoices) {
  std::string allowed;
  for (const GlBackend b : render::built_gl_backends())
    allowed += (allowed.empty() ? "" : ", ") + std::string(render::gl_backend_name(b));
  for (const char* value : {"EGL", "osmesa ", "glx", "egl,osmesa"}) {
    ScopedBackendVariable variable{std::string(value)};
    try {
      render::gl_backend_from_environment();
      ADD_FAILURE() << "'" << value << "' was accepted";
    } catch (const InputError& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find("BIPED9_GL = '" + std::string(value) + "'"), std::string::npos)
          << message;
      EXPECT_NE(message.find("one of " + allowed), std::string::npos) << message;
    }
  }
}

// The benchmarks' walking frame, with a ghost and its label.
render::Image render_frame(GlBackend backend) {
  test::WalkingFrame frame(1280, 720, backend);
  render::FrameInput in = frame.input();
  in.ghost = in.point;
  in.ghost->q[2] += 0.1;
  in.ghost_label = "Box2D ragdoll";
  frame.render(in);
  return frame.image;
}

// Two series on a log axis over phase spans, with title, labels and legend, at 900×600.
render::Image render_plot(GlBackend backend) {
  render::PlotSpec spec;
  spec.title = "backends";
  spec.x_label = "t (s)";
  spec.y_label = "|q| (rad)";
  spec.log_y = true;
  std::vector<double> x, y1, y2;
  for (int i = 0; i <= 300; ++i) {
    x.push_back(0.01 * i);
    y1.push_back(std::exp(x.back()));
    y2.push_back(2 + std::sin(5 * x.back()));
  }
  spec.series = {{"exp t", x, y1, std::nullopt}, {"2 + sin 5t", x, y2, std::nullopt}};
  spec.phases = {{0.0, 1.0, render::Phase::flight}, {1.0, 3.0, render::Phase::single1}};
  render::Renderer renderer(900, 600, backend);
  render::Image image;
  render::render_plot(renderer, spec, image);
  return image;
}

// Compares the two images byte by byte; reports the largest and the mean channel difference.
void expect_same_bytes(const render::Image& osmesa, const render::Image& egl, const char* what) {
  ASSERT_EQ(osmesa.rgb.size(), egl.rgb.size());
  int max_difference = 0;
  double sum = 0;
  for (std::size_t i = 0; i < osmesa.rgb.size(); ++i) {
    const int d = std::abs(int(osmesa.rgb[i]) - int(egl.rgb[i]));
    max_difference = std::max(max_difference, d);
    sum += d;
  }
  const double mean = sum / static_cast<double>(osmesa.rgb.size());
  std::printf("%s: max channel difference %d, mean %.3g\n", what, max_difference, mean);
  EXPECT_EQ(max_difference, 0) << what << " (mean difference " << mean << ")";
}

class BothBackends : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!built(GlBackend::osmesa) || !built(GlBackend::egl))
      GTEST_SKIP() << "this build lacks one of the two backends";
  }
};

TEST_F(BothBackends, AreBothLlvmpipe) {
  const render::GlContext osmesa(GlBackend::osmesa);
  const std::string osmesa_name = osmesa.renderer_name();
  render::GlContext egl(GlBackend::egl);
  EXPECT_EQ(egl.renderer_name(), osmesa_name);
  EXPECT_EQ(osmesa_name.rfind("llvmpipe", 0), 0u) << osmesa_name;
}

TEST_F(BothBackends, DrawTheSameFrame) {
  expect_same_bytes(render_frame(GlBackend::osmesa), render_frame(GlBackend::egl), "frame");
}

TEST_F(BothBackends, DrawTheSamePlot) {
  expect_same_bytes(render_plot(GlBackend::osmesa), render_plot(GlBackend::egl), "plot");
}

}  // namespace
}  // namespace biped9
