// biped9.render_frame and biped9.render: a run drawn as biped9 render draws its CSV (the run's
// CSV text read as render::Trajectory, the scenario's ground, the run's robot): one frame into a
// NumPy image (height × width × 3, RGB, rows from the top), or the animation into an animated
// WebP file written whole or not at all. Rendering runs without the GIL (nothing polls Ctrl-C
// meanwhile: it takes effect when the call returns).
#include <cmath>

#include <pybind11/numpy.h>

#include "io/input_error.hpp"
#include "python/arrays.hpp"
#include "python/bindings.hpp"
#include "python/run.hpp"
#include "render/animation.hpp"

namespace biped9::python {
namespace {

int size_arg(const std::string& name, const py::handle& value) {
  const double x = number_arg(name, value);
  if (!(x >= 1 && x <= render::Renderer::kMaxSize && x == std::floor(x)))
    throw InputError(name + ": must be a whole number from 1 to " +
                     std::to_string(render::Renderer::kMaxSize));
  return int(x);
}

render::AnimationOptions options_of(const Run& r, const py::handle& width, const py::handle& height,
                                    double fps) {
  render::AnimationOptions o;
  o.width = size_arg("width", width);
  o.height = size_arg("height", height);
  o.fps = fps;
  o.ground = r.run.scenario.ground;
  return o;
}

render::Trajectory trajectory_of(const Run& r) {
  return render::Trajectory::parse(sim::csv_text(r.run), r.run.scenario.name);
}

py::array_t<std::uint8_t> frame(const Run& r, const py::handle& t, const py::handle& width,
                                const py::handle& height) {
  const render::AnimationOptions o = options_of(r, width, height, 30);
  const render::Trajectory main = trajectory_of(r);
  const double time = t.is_none() ? main.t_begin() : number_arg("t", t);
  if (!(time >= main.t_begin() && time <= main.t_end()))
    throw InputError("t: must be within the run's " + std::to_string(main.t_begin()) + " to " +
                     std::to_string(main.t_end()) + " s");
  render::Image image;
  {
    const py::gil_scoped_release no_gil;
    render::Renderer renderer(o.width, o.height);
    render::render_frame(renderer, r.robot, main, nullptr, render::footprints(r.robot, main), o,
                         time, image);
  }
  py::array_t<std::uint8_t> out({image.height, image.width, 3});
  std::copy(image.rgb.begin(), image.rgb.end(), out.mutable_data());
  return out;
}

std::size_t animation(const Run& r, const py::handle& out, const py::handle& width,
                      const py::handle& height, const py::handle& fps) {
  render::AnimationOptions o = options_of(r, width, height, number_arg("fps", fps));
  if (!(o.fps > 0 && o.fps <= render::kMaxFps))
    throw InputError("fps: must be above 0 and at most " + std::to_string(int(render::kMaxFps)));
  const std::string file = path_arg("out", out);
  if (!file.ends_with(".webp")) throw InputError("out: '" + file + "' does not end in .webp");
  const render::Trajectory main = trajectory_of(r);
  if (render::frames_in(main.t_end() - main.t_begin(), o.fps) > render::kMaxFrames)
    throw InputError("fps: more than " + std::to_string(int(render::kMaxFrames)) + " frames");
  const py::gil_scoped_release no_gil;
  return render::render_animation(r.robot, main, nullptr, o, render::AnimationOutput{"", file});
}

}  // namespace

void bind_render(py::module_& m) {
  m.def("render_frame", &frame, py::arg("run"), py::arg("t") = py::none(), py::arg("width") = 640,
        py::arg("height") = 360,
        "The frame of RUN at time T (s; default its first), as biped9 render draws it: an "
        "array height × width × 3 (RGB, uint8).");
  m.def("render", &animation, py::arg("run"), py::arg("out"), py::arg("width") = 1280,
        py::arg("height") = 720, py::arg("fps") = 30,
        "RUN as biped9 render --out OUT.webp draws it: an animated WebP; the number of frames.");
}

}  // namespace biped9::python
