// Running a scenario and writing its CSV (docs/simulator.md).
#pragma once

#include <atomic>
#include <functional>
#include <iosfwd>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "sim/scenario.hpp"
#include "sim/torso_sim.hpp"

namespace biped9::sim {

struct ScenarioRun {
  Scenario scenario;
  std::optional<control::GaitPlan> plan;  // gaits
  std::vector<TorsoSample> torso;         // torso scenarios
  SimResult sim;                          // the others; a torso run's failure and end_time too
};

ScenarioRun run_scenario(const Scenario& scenario, const model::Robot& robot);

// The CSV columns of a run (sim/csv_schema.hpp): run_columns(), or torso_columns() for the
// torso scenarios.
std::vector<std::string> csv_columns(const ScenarioRun& run);
// The data rows of the run's CSV, in order: for each, ROW(values, phase) with the row's numbers
// in the order of csv_columns() without the column "phase", and the name of its phase (nullptr
// for a torso run, which has none). The numbers the CSV prints, and the Python module's columns.
using CsvRowVisitor = std::function<void(std::span<const double> values, const char* phase)>;
void for_each_csv_row(const ScenarioRun& run, const CsvRowVisitor& row);
// The whole CSV text; written to a file with io::CsvWriter semantics (atomic) by write_csv, or
// streamed row by row to OUT. Both throw Cancelled once CANCEL is set, the file's part removed.
std::string csv_text(const ScenarioRun& run);
void write_csv(const ScenarioRun& run, const std::string& path,
               const std::atomic<bool>* cancel = nullptr);
void write_csv(const ScenarioRun& run, std::ostream& out,
               const std::atomic<bool>* cancel = nullptr);

// One line per phase transition, e.g. "t = 0.700213 s: single1 -> double, touchdown of foot 2
// (impact: K 152.1 -> 149.8 J, |J_c qd+| = 3e-16 m/s)".
std::string transition_log(const SimResult& result);

}  // namespace biped9::sim
