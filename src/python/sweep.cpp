// biped9.sweep: a sweep file's variants run on threads into the sweep's folder, as biped9 sweep
// runs them (sweep::run_sweep, the same bytes), and its rows read back from runs.csv
// (sweep::RowReader): one dict a variant, keyed by runs.csv's header. Without the GIL; Ctrl-C
// stops it with nothing written (python/interrupt.hpp).
#include <cmath>
#include <sstream>
#include <thread>

#include <pybind11/stl.h>

#include "io/input_error.hpp"
#include "python/arrays.hpp"
#include "python/bindings.hpp"
#include "python/interrupt.hpp"
#include "sweep/rows.hpp"
#include "sweep/sweep.hpp"

namespace biped9::python {
namespace {

struct SweepRun {
  std::string folder;
  sweep::Verdicts verdicts;
  py::list rows;
};

std::vector<std::string> header_names(const std::string& header) {
  std::vector<std::string> names;
  std::istringstream in(header);
  for (std::string name; std::getline(in, name, ',');) names.push_back(name);
  return names;
}

// runs.csv's rows: id, the varied fields, verdict, check, cause, the margins (and Box2D
// metrics); an empty cell (not measured) is None.
py::list read_rows(const std::string& folder) {
  sweep::RowReader reader(folder + "/runs.csv");
  const std::vector<std::string> names = header_names(reader.header());
  const auto number = [](double x) {
    return std::isnan(x) ? py::none() : py::object(py::float_(x));
  };
  py::list rows;
  for (sweep::Row row; reader.next(row);) {
    py::dict d;
    std::size_t k = 0;
    d[py::str(names[k++])] = row.id;
    for (double v : row.values) d[py::str(names[k++])] = v;
    d[py::str(names[k++])] = sweep::verdict_name(row.verdict);
    d[py::str(names[k++])] = row.check;
    d[py::str(names[k++])] = row.cause;
    for (double m : row.metrics) d[py::str(names[k++])] = number(m);
    rows.append(d);
  }
  return rows;
}

unsigned jobs_arg(const py::handle& jobs) {
  if (jobs.is_none()) return std::max(1u, std::thread::hardware_concurrency());
  const double n = number_arg("jobs", jobs);
  if (!(n >= 1 && n <= sweep::kMaxJobs && n == std::floor(n)))
    throw InputError("jobs: must be a whole number from 1 to " + std::to_string(sweep::kMaxJobs));
  return unsigned(n);
}

SweepRun run(const py::handle& file, const py::handle& out, const py::handle& jobs, bool box2d,
             bool all_variant_files) {
  sweep::SweepOptions o;
  o.file = path_arg("file", file);
  if (!out.is_none()) o.out = path_arg("out", out);
  o.jobs = jobs_arg(jobs);
  o.box2d = box2d;
  o.folders = all_variant_files ? sweep::VariantFolders::all : sweep::VariantFolders::failed;
  // The command line's, so that the folder holds the bytes biped9 sweep writes.
  o.reproduce = [](const sweep::VariantFiles& f) {
    return "biped9 report --scenario " + f.scenario + " --robot " + f.robot + " --out " + f.report;
  };
  SignalPoll poll;
  o.cancel = poll.flag();
  o.progress = [&poll](std::size_t, std::size_t, std::size_t) { poll(); };
  const sweep::SweepOutcome outcome = run_without_gil(poll, [&] { return sweep::run_sweep(o); });
  return SweepRun{outcome.dir, outcome.verdicts, read_rows(outcome.dir)};
}

}  // namespace

void bind_sweep(py::module_& m) {
  py::class_<SweepRun>(m, "Sweep", "A sweep's folder and its rows (runs.csv).")
      .def_readonly("folder", &SweepRun::folder)
      .def_readonly("rows", &SweepRun::rows)
      .def_property_readonly("passed", [](const SweepRun& s) { return s.verdicts.pass; })
      .def_property_readonly("failed", [](const SweepRun& s) { return s.verdicts.fail; })
      .def_property_readonly("refused", [](const SweepRun& s) { return s.verdicts.refused; });
  m.def("sweep", &run, py::arg("file"), py::arg("out") = py::none(), py::arg("jobs") = py::none(),
        py::arg("box2d") = false, py::arg("all_variant_files") = false,
        "Runs the sweep FILE into OUT (default sweeps/NAME) on JOBS threads (default: the "
        "cores), as biped9 sweep; its folder and rows.");
}

}  // namespace biped9::python
