#include "python/arrays.hpp"

#include <cmath>

#include <pybind11/numpy.h>

#include "io/input_error.hpp"

namespace biped9::python {
namespace {

std::string type_name(const py::handle& value) {
  return py::str(py::type::handle_of(value).attr("__name__"));
}

}  // namespace

Eigen::VectorXd vector_arg(const std::string& name, const py::handle& value, int size) {
  using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;
  const auto not_numbers = [&] {
    return InputError(name + ": expected " + std::to_string(size) + " numbers, got " +
                      type_name(value));
  };
  if (py::isinstance<py::str>(value) ||
      !(py::isinstance<py::array>(value) || py::isinstance<py::sequence>(value)))
    throw not_numbers();
  const Array a = Array::ensure(value);
  if (!a) {
    PyErr_Clear();
    throw not_numbers();
  }
  if (a.ndim() != 1 || a.shape(0) != size)
    throw InputError(name + ": expected " + std::to_string(size) + " values, got shape " +
                     std::string(py::str(a.attr("shape"))));
  const Eigen::Map<const Eigen::VectorXd> v(a.data(), size);
  for (int i = 0; i < size; ++i)
    if (!std::isfinite(v(i)))
      throw InputError(name + ": value " + std::to_string(i + 1) + " is not finite");
  return v;
}

double number_arg(const std::string& name, const py::handle& value) {
  const bool text = py::isinstance<py::str>(value) || py::isinstance<py::bytes>(value);
  if (text || py::isinstance<py::bool_>(value) ||
      !py::detail::make_caster<double>().load(value, true))
    throw InputError(name + ": expected a number, got " + type_name(value));
  const double x = value.cast<double>();
  if (!std::isfinite(x)) throw InputError(name + ": " + std::to_string(x) + " is not finite");
  return x;
}

std::string path_arg(const std::string& name, const py::handle& value) {
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::hasattr(value, "__fspath__")) return py::str(value.attr("__fspath__")());
  throw InputError(name + ": expected a path (str or os.PathLike), got " + type_name(value));
}

std::string json_text(const std::string& name, const py::handle& value) {
  try {
    return py::module_::import("json")
        .attr("dumps")(value, py::arg("allow_nan") = false)
        .cast<std::string>();
  } catch (const py::error_already_set& e) {
    if (!e.matches(PyExc_TypeError) && !e.matches(PyExc_ValueError)) throw;
    throw InputError(name + ": not a JSON value (" + std::string(py::str(e.value())) + ")");
  }
}

py::object from_json_text(const std::string& text) {
  return py::module_::import("json").attr("loads")(text);
}

}  // namespace biped9::python
