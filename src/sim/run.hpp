// Running a scenario and writing its CSV (README "biped9 simulate").
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sim/scenario.hpp"
#include "sim/torso_sim.hpp"

namespace biped9::sim {

struct ScenarioRun {
  Scenario scenario;
  std::optional<GaitPlan> plan;    // gaits
  std::vector<TorsoSample> torso;  // torso scenarios
  SimResult sim;                   // the others
};

ScenarioRun run_scenario(const Scenario& scenario, const model::Robot& robot);

// The CSV columns of a run: the 9-DOF header (t, phase, q, q̇, τ1..τ6, the toe wrenches)
// followed by diagnostics, or the torso scenarios' t,x_k,y_k,psi_k,x_l,y_l,psi_l,e_p.
std::vector<std::string> csv_columns(const ScenarioRun& run);
// The whole CSV text; written to a file with io::CsvWriter semantics (atomic) by write_csv.
std::string csv_text(const ScenarioRun& run);
void write_csv(const ScenarioRun& run, const std::string& path);

// One line per phase transition, e.g. "t = 0.700213 s: single1 -> double, touchdown of foot 2
// (impact: K 152.1 -> 149.8 J, |J_c qd+| = 3e-16 m/s)".
std::string transition_log(const SimResult& result);

}  // namespace biped9::sim
