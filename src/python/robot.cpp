// biped9.Robot: Table II or a robot file, its terms of (49) at a state, H_T q̈ + C_T q̇ + g_T =
// τ + J_cᵀ F_c (model/terms.hpp), with the whole robot's CoM and its Jacobian
// (model/centroidal.hpp), and its forward dynamics for a set of held feet (model/dynamics.hpp).
// The terms' arrays are read-only NumPy views of the Terms object's own memory, not copies.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "model/centroidal.hpp"
#include "model/dynamics.hpp"
#include "model/energy.hpp"
#include "model/terms.hpp"
#include "python/arrays.hpp"
#include "python/bindings.hpp"
#include "sim/robot_file.hpp"

namespace biped9::python {
namespace {

using model::VectorQ;

// Everything biped9 model prints at (q, q̇), and h = C_T q̇ + g_T.
struct Terms {
  model::Data data;
  VectorQ h;
  model::Centroidal centroidal;
  model::Energetics energetics;
  Eigen::Matrix2d toes;  // row j: toe j+1's position, Σ0, m
};

Terms terms_at(const model::Robot& robot, const py::handle& q, const py::handle& qd) {
  Terms t;
  const VectorQ qd_value =
      qd.is_none() ? VectorQ::Zero() : VectorQ(vector_arg("qd", qd, model::kNq));
  model::compute_terms(robot, vector_arg("q", q, model::kNq), qd_value, t.data);
  t.h = t.data.C_qd + t.data.g;
  t.centroidal = model::compute_centroidal(robot, t.data);
  t.energetics = model::compute_energetics(robot, t.data);
  for (int j = 0; j < model::kNlegs; ++j) t.toes.row(j) = t.data.leg[j].toe.p.transpose();
  return t;
}

// τ as 6 joint torques (τ1..τ6, the CSV's tau1..tau6; (44)) or 9 generalized forces.
VectorQ generalized_force(const py::handle& tau) {
  const bool joints = py::hasattr(tau, "__len__") && py::len(tau) == 6;
  const Eigen::VectorXd v = vector_arg("tau", tau, joints ? 6 : model::kNq);
  return joints ? model::actuation(v) : VectorQ(v);
}

model::Contacts contacts_arg(const py::handle& held) {
  const Eigen::VectorXd h = vector_arg("held", held, model::kNlegs);
  return model::Contacts{h(0) != 0, h(1) != 0};
}

model::ContactDynamics forward_dynamics(const model::Robot& robot, const py::handle& q,
                                        const py::handle& qd, const py::handle& tau,
                                        const py::handle& held) {
  model::Data data;
  model::compute_terms(robot, vector_arg("q", q, model::kNq), vector_arg("qd", qd, model::kNq),
                       data);
  return model::forward_dynamics_contact(data, generalized_force(tau), contacts_arg(held));
}

// A read-only view of the member that GET returns, kept alive by the Terms object.
template <class Get>
auto view(Get get) {
  return py::cpp_function(
      [get](const Terms& t) -> const auto& { return get(t); },
      py::return_value_policy::reference_internal);
}

void bind_terms(py::module_& m) {
  py::class_<Terms>(m, "Terms", "The terms of (49) at one state (read-only views, SI units).")
      .def_property_readonly("q", view([](const Terms& t) -> auto& { return t.data.q; }))
      .def_property_readonly("qd", view([](const Terms& t) -> auto& { return t.data.qd; }))
      .def_property_readonly("H", view([](const Terms& t) -> auto& { return t.data.H; }))
      .def_property_readonly("h", view([](const Terms& t) -> auto& { return t.h; }))
      .def_property_readonly("C_qd", view([](const Terms& t) -> auto& { return t.data.C_qd; }))
      .def_property_readonly("g", view([](const Terms& t) -> auto& { return t.data.g; }))
      .def_property_readonly("Jc", view([](const Terms& t) -> auto& { return t.data.Jc; }))
      .def_property_readonly("Jcdot_qd",
                             view([](const Terms& t) -> auto& { return t.data.Jcdot_qd; }))
      .def_property_readonly("toes", view([](const Terms& t) -> auto& { return t.toes; }))
      .def_property_readonly("com", view([](const Terms& t) -> auto& { return t.centroidal.com; }))
      .def_property_readonly("J_com",
                             view([](const Terms& t) -> auto& { return t.centroidal.J_com; }))
      .def_property_readonly("Jdot_qd_com",
                             view([](const Terms& t) -> auto& { return t.centroidal.Jdot_qd_com; }))
      .def_property_readonly("A_G", view([](const Terms& t) -> auto& { return t.centroidal.A; }))
      .def_property_readonly("Adot_qd_G",
                             view([](const Terms& t) -> auto& { return t.centroidal.Adot_qd; }))
      .def_property_readonly("mass", [](const Terms& t) { return t.centroidal.mass; })
      .def_property_readonly("kinetic_energy", [](const Terms& t) { return t.energetics.kinetic; })
      .def_property_readonly("potential_energy",
                             [](const Terms& t) { return t.energetics.potential; });
}

}  // namespace

void bind_robot(py::module_& m) {
  bind_terms(m);
  py::class_<model::ContactDynamics>(m, "ForwardDynamics", "q̈ and the toe wrenches F_c.")
      .def_readonly("qdd", &model::ContactDynamics::qdd)
      .def_readonly("F_c", &model::ContactDynamics::F_c);
  py::class_<model::Robot>(m, "Robot", "The biped's constant parameters (Table II by default).")
      .def(py::init(&model::Robot::table2))
      // The robot files' loader, as --robot FILE's (cli/robot_option.cpp): formats it reads
      // (JSON; URDF and MJCF where it dispatches on them) are read here too.
      .def_static(
          "load", [](const py::handle& path) { return sim::load_robot(path_arg("path", path)); },
          py::arg("path"))
      .def_static(
          "from_dict",
          [](const py::handle& d) { return sim::load_robot_text(json_text("robot", d), "robot"); },
          py::arg("parameters"))
      .def("to_dict",
           [](const model::Robot& r) { return from_json_text(sim::robot_to_json(r).dump()); })
      .def_property_readonly("mass", &model::Robot::total_mass)
      .def_readonly("gravity", &model::Robot::gravity)
      .def("terms", &terms_at, py::arg("q"), py::arg("qd") = py::none())
      .def("forward_dynamics", &forward_dynamics, py::arg("q"), py::arg("qd"), py::arg("tau"),
           py::arg("held") = py::make_tuple(false, false));
}

}  // namespace biped9::python
