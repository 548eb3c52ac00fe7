// biped9.compare: a scenario's run beside a second engine, as the report compares them. Box2D:
// the ragdoll from the same state under its own controller of the same plan (report/box2d.hpp),
// its metrics as checks (ids box2d_*) and its side as the columns of its CSV. MuJoCo: the
// equations of motion at every sample and its RK4 over each flight (report/mujoco.hpp), as
// checks (ids mujoco_*). The model's side is a biped9.Run. The work runs without the GIL and
// stops at Ctrl-C (python/interrupt.hpp).
#include <algorithm>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "io/csv.hpp"
#include "io/input_error.hpp"
#include "python/bindings.hpp"
#include "python/interrupt.hpp"
#include "python/run.hpp"
#include "report/box2d.hpp"
#include "report/mujoco.hpp"

namespace biped9::python {
namespace {

namespace py = pybind11;

enum class Engine { box2d, mujoco };

Engine engine_arg(const std::string& name) {
  if (name == "box2d") return Engine::box2d;
  if (name == "mujoco") return Engine::mujoco;
  throw InputError("engine: '" + name + "' is not one of box2d, mujoco");
}

struct Comparison {
  Engine engine;
  Run run;
  std::vector<sim::Check> checks;
  py::dict columns;
  bool pass() const {
    return run.run.sim.failure.empty() &&
           std::all_of(checks.begin(), checks.end(), [](const auto& c) { return c.pass(); });
  }
};

std::vector<sim::Check> checks_of(const std::vector<report::ReportCheck>& in) {
  std::vector<sim::Check> out;
  for (const report::ReportCheck& c : in) out.push_back(c.check);
  return out;
}

// A CSV's text as NumPy columns: numbers as float arrays, the phase column as strings.
py::dict csv_columns(const std::string& text, const std::string& name) {
  io::CsvReader csv(text, name);
  std::vector<std::vector<double>> numbers(csv.columns().size());
  py::list phases;
  const bool has_phase = csv.has("phase");
  const std::size_t phase = has_phase ? csv.index("phase") : 0;
  while (csv.next())
    for (std::size_t k = 0; k < numbers.size(); ++k) {
      if (has_phase && k == phase)
        phases.append(std::string(csv.cell(k)));
      else
        numbers[k].push_back(csv.number(k));
    }
  py::dict out;
  const py::object numpy = py::module_::import("numpy");
  for (std::size_t k = 0; k < numbers.size(); ++k)
    out[py::str(csv.columns()[k])] =
        has_phase && k == phase ? numpy.attr("array")(phases) : py::array(py::cast(numbers[k]));
  return out;
}

Comparison with_box2d(ScenarioArgs& a, const SignalPoll& poll) {
  if (!report::compared_with_box2d(a.scenario))
    throw InputError("scenario: " + a.scenario.name + " has no legs for the Box2D ragdoll");
  report::ScenarioRuns r =
      run_without_gil(poll, [&] { return report::run_with_box2d(a.scenario, a.robot); });
  Comparison c{Engine::box2d, checked_run(std::move(r.run), a.robot), {}, {}};
  if (!r.box2d) return c;
  c.checks = checks_of(report::box2d_checks(*r.box2d));
  c.columns = csv_columns(report::ragdoll_csv_text(r.box2d->comparison), "ragdoll");
  return c;
}

Comparison with_mujoco(ScenarioArgs& a, const SignalPoll& poll) {
  if (!report::checked_by_mujoco(a.scenario))
    throw InputError("scenario: " + a.scenario.name + " has no legs for MuJoCo to check");
  report::MujocoSection section;
  sim::ScenarioRun run = run_without_gil(poll, [&] {
    sim::ScenarioRun out = sim::run_scenario(a.scenario, a.robot);
    section = report::mujoco_section(out, a.robot);
    return out;
  });
  return {Engine::mujoco, checked_run(std::move(run), a.robot), checks_of(section.checks), {}};
}

Comparison compare(const py::handle& scenario, const py::handle& robot, const std::string& engine,
                   const py::kwargs& options) {
  const Engine e = engine_arg(engine);
  ScenarioArgs a = scenario_args(scenario, robot, options);
  SignalPoll poll;
  a.scenario.settings.cancel = poll.flag();
  a.scenario.settings.progress = [&poll](double, double) { poll(); };
  return e == Engine::box2d ? with_box2d(a, poll) : with_mujoco(a, poll);
}

}  // namespace

void bind_compare(py::module_& m) {
  py::class_<Comparison>(m, "Comparison",
                         "A scenario's run beside Box2D or MuJoCo: the checks, the model's run "
                         "and (Box2D) the ragdoll's columns.")
      .def_property_readonly(
          "engine",
          [](const Comparison& c) { return c.engine == Engine::box2d ? "box2d" : "mujoco"; })
      .def_property_readonly("run", [](const Comparison& c) { return c.run; })
      .def_readonly("columns", &Comparison::columns)
      .def_property_readonly("checks",
                             [](const Comparison& c) {
                               py::list out;
                               for (const sim::Check& k : c.checks) out.append(check_dict(k));
                               return out;
                             })
      .def_property_readonly("verdict",
                             [](const Comparison& c) { return c.pass() ? "pass" : "fail"; });
  m.def("compare", &compare, py::arg("scenario"), py::arg("robot") = py::none(),
        py::arg("engine") = "box2d",
        "Runs SCENARIO (as simulate) for ROBOT beside ENGINE, box2d (the ragdoll) or mujoco (the "
        "equations of motion and the flights), as biped9 report compares them.");
}

}  // namespace biped9::python
