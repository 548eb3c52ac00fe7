// biped9.simulate: a scenario (a built-in name, a scenario file or a dict in that file's format)
// run as biped9 simulate runs it (sim::run_scenario, the options by sim::apply_run_options), and
// checked (sim::physics_checks). The run's columns are the CSV's numbers (sim::for_each_csv_row),
// one NumPy block of shape (columns, rows) whose rows the dict's arrays view. The simulation runs
// without the GIL and stops at Ctrl-C (python/interrupt.hpp).
#include <algorithm>
#include <optional>

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "io/input_error.hpp"
#include "model/phase.hpp"
#include "python/arrays.hpp"
#include "python/bindings.hpp"
#include "python/interrupt.hpp"
#include "python/run.hpp"
#include "sim/run_options.hpp"

namespace biped9::python {
namespace {

sim::Scenario scenario_arg(const py::handle& scenario) {
  if (py::isinstance<py::dict>(scenario))
    return sim::load_scenario_text(json_text("scenario", scenario), "scenario");
  const std::string name = path_arg("scenario", scenario);
  sim::check_scenario_option(name);
  return sim::find_scenario(name);
}

// The keyword options of simulate: duration, output_dt (s), q0, qd0 (flight).
sim::RunOptions run_options(const py::kwargs& options) {
  sim::RunOptions o;
  for (const auto& [key, value] : options) {
    const std::string k = py::str(key);
    if (k == "duration")
      o.duration = number_arg(k, value);
    else if (k == "output_dt")
      o.output_dt = number_arg(k, value);
    else if (k == "q0" || k == "qd0")
      (k == "q0" ? o.q0 : o.qd0) = model::VectorQ(vector_arg(k, value, model::kNq));
    else
      throw InputError("simulate: no option '" + k + "' (duration, output_dt, q0, qd0)");
  }
  return o;
}

// The run's CSV columns as NumPy arrays by name: the numbers as views into one block, the phase
// (gaits and flight) as an array of str.
py::dict columns_of(const sim::ScenarioRun& run) {
  std::vector<std::string> names = sim::csv_columns(run);
  std::erase(names, "phase");
  py::ssize_t rows = 0;
  sim::for_each_csv_row(run, [&](std::span<const double>, const char*) { ++rows; });
  py::array_t<double> block({py::ssize_t(names.size()), rows});
  auto cells = block.mutable_unchecked<2>();
  py::list phases;
  py::ssize_t i = 0;
  sim::for_each_csv_row(run, [&](std::span<const double> values, const char* phase) {
    for (std::size_t j = 0; j < values.size(); ++j) cells(py::ssize_t(j), i) = values[j];
    if (phase) phases.append(phase);
    ++i;
  });
  py::dict out;
  const py::object numpy = py::module_::import("numpy");
  for (std::size_t j = 0; j < names.size(); ++j) {
    out[py::str(names[j])] = block[py::int_(j)];
    if (names[j] == "t" && run.torso.empty()) out["phase"] = numpy.attr("array")(phases);
  }
  return out;
}

py::dict transition_dict(const sim::Transition& t) {
  py::dict d;
  d["t"] = t.t, d["from"] = model::phase_name(t.from), d["to"] = model::phase_name(t.to);
  d["cause"] = t.cause, d["plan_index"] = t.plan_index, d["impact"] = t.impact;
  d["kinetic_before"] = t.kinetic_before, d["kinetic_after"] = t.kinetic_after;
  d["residual"] = t.residual, d["impulse"] = t.impulse;
  return d;
}

Run simulate(const py::handle& scenario, const py::handle& robot_arg, const py::kwargs& options) {
  ScenarioArgs a = scenario_args(scenario, robot_arg, options);
  SignalPoll poll;
  a.scenario.settings.cancel = poll.flag();
  a.scenario.settings.progress = [&poll](double, double) { poll(); };
  return checked_run(run_without_gil(poll, [&] { return sim::run_scenario(a.scenario, a.robot); }),
                     a.robot);
}

bool passes(const Run& r) {
  return std::all_of(r.checks.begin(), r.checks.end(), [](const auto& c) { return c.pass(); });
}

}  // namespace

py::dict check_dict(const sim::Check& c) {
  py::dict d;
  d["id"] = c.id, d["name"] = c.name, d["value"] = c.value, d["threshold"] = c.threshold;
  d["at_least"] = c.at_least, d["unit"] = c.unit, d["detail"] = c.detail;
  d["applicable"] = c.applicable, d["pass"] = c.pass();
  return d;
}

ScenarioArgs scenario_args(const py::handle& scenario, const py::handle& robot,
                           const py::kwargs& options) {
  ScenarioArgs a{robot.is_none() ? model::Robot::table2() : robot.cast<model::Robot>(),
                 scenario_arg(scenario)};
  sim::apply_run_options(run_options(options), a.robot, a.scenario);
  return a;
}

Run checked_run(sim::ScenarioRun run, const model::Robot& robot) {
  Run r{std::move(run), robot, {}, {}};
  r.run.scenario.settings.progress = nullptr;
  r.run.scenario.settings.cancel = nullptr;
  r.checks = sim::physics_checks(r.run, robot);
  r.columns = columns_of(r.run);
  return r;
}

void bind_run(py::module_& m) {
  py::class_<Run>(m, "Run", "A simulated scenario: its CSV's columns, checks and transitions.")
      .def_property_readonly("name", [](const Run& r) { return r.run.scenario.name; })
      .def_property_readonly("kind",
                             [](const Run& r) { return sim::kind_info(r.run.scenario.kind).name; })
      .def_readonly("columns", &Run::columns)
      .def_property_readonly("verdict", [](const Run& r) { return passes(r) ? "pass" : "fail"; })
      .def_property_readonly("failure",
                             [](const Run& r) -> std::optional<std::string> {
                               if (r.run.sim.failure.empty()) return std::nullopt;
                               return r.run.sim.failure;
                             })
      .def_property_readonly("checks",
                             [](const Run& r) {
                               py::list out;
                               for (const sim::Check& c : r.checks) out.append(check_dict(c));
                               return out;
                             })
      .def_property_readonly("transitions",
                             [](const Run& r) {
                               py::list out;
                               for (const auto& t : r.run.sim.transitions)
                                 out.append(transition_dict(t));
                               return out;
                             })
      .def(
          "csv", [](const Run& r) { return py::bytes(sim::csv_text(r.run)); },
          "The run's CSV, the bytes biped9 simulate --csv writes.")
      .def(
          "write_csv",
          [](const Run& r, const py::handle& path) {
            sim::write_csv(r.run, path_arg("path", path));
          },
          py::arg("path"), "Writes the CSV to PATH whole or not at all.")
      .def("transition_log", [](const Run& r) { return sim::transition_log(r.run.sim); });
  m.def("simulate", &simulate, py::arg("scenario"), py::arg("robot") = py::none(),
        "Runs SCENARIO (a built-in name, a scenario file or a dict in its format) for ROBOT "
        "(default Table II); options: duration, output_dt (s), q0, qd0 (flight).");
}

}  // namespace biped9::python
