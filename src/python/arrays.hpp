// Python values into the model's inputs and the model's results into NumPy: a vector argument
// is a sequence or 1-D array of N finite numbers, a path a str or os.PathLike, a number a finite
// int or float; anything else is InputError naming the argument ("q: expected 9 values, got 3").
#pragma once

#include <string>

#include <pybind11/pybind11.h>
#include <Eigen/Core>

namespace biped9::python {

namespace py = pybind11;

Eigen::VectorXd vector_arg(const std::string& name, const py::handle& value, int size);
double number_arg(const std::string& name, const py::handle& value);
std::string path_arg(const std::string& name, const py::handle& value);
// A JSON-shaped Python value (dict, list, numbers, str) as JSON text, for the file loaders.
std::string json_text(const std::string& name, const py::handle& value);
// JSON text as Python values (json.loads).
py::object from_json_text(const std::string& text);

}  // namespace biped9::python
