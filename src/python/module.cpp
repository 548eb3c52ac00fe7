// The Python module biped9 (docs/python.md): the model's terms at a state, its forward dynamics,
// and the scenarios simulated and checked, through the library's own functions (those the
// command line calls). Bad input raises biped9.InputError, a ValueError with the message the
// command line prints.
#include <pybind11/pybind11.h>

#include "io/input_error.hpp"
#include "python/bindings.hpp"

PYBIND11_MODULE(biped9, m) {
  m.doc() = "The dynamics of a planar 9-DOF biped: terms of (49), forward dynamics, scenarios.";
  pybind11::register_exception<biped9::InputError>(m, "InputError", PyExc_ValueError);
  biped9::python::bind_robot(m);
  biped9::python::bind_run(m);
  biped9::python::bind_compare(m);
  biped9::python::bind_sweep(m);
  biped9::python::bind_render(m);
}
