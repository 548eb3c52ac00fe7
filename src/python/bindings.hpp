// The parts of the Python module biped9, each registering its classes and functions (module.cpp
// calls them in order: the robot first, whose class the others take).
#pragma once

#include <pybind11/pybind11.h>

namespace biped9::python {

void bind_robot(pybind11::module_& m);    // Robot, Terms, ForwardDynamics (robot.cpp)
void bind_run(pybind11::module_& m);      // simulate, Run (run.cpp)
void bind_compare(pybind11::module_& m);  // compare, Comparison (compare.cpp)
void bind_sweep(pybind11::module_& m);    // sweep, Sweep (sweep.cpp)
void bind_render(pybind11::module_& m);   // render_frame, render (render.cpp)

}  // namespace biped9::python
