// biped9 compare --engine mujoco (cmd_compare_mujoco.cpp): the simulator's run of the scenario
// checked by MuJoCo (src/mujoco_engine): the equations of motion at every sample and each
// flight integrated; the checks as JSON, each sample's residual as CSV. And the outputs both
// engines write (cmd_compare.cpp).
#pragma once

#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "cli/args.hpp"
#include "io/csv.hpp"
#include "sim/simulator.hpp"

namespace biped9::cli {

// The rows of --csv, written into the file's writer.
using CompareRows = std::function<void(io::CsvWriter&)>;
// --csv (COLUMNS, ROWS) and --json (or standard output) JSON, written whole or not at all.
// Returns 0 when PASS, else 1.
int finish_compare(const po::variables_map& vm, const std::vector<std::string>& columns,
                   const CompareRows& rows, const std::string& json, bool pass,
                   const std::atomic<bool>* cancel);

// The run MuJoCo checks: the simulator's, of a gait (PLAN set) or of a flight (the whole run).
struct MujocoCompared {
  std::string scenario;
  sim::SimSettings settings;
  sim::SimResult run;
  std::optional<control::GaitPlan> plan;
};
int compare_in_mujoco(const po::variables_map& vm, const model::Robot& robot,
                      const MujocoCompared& compared, const std::atomic<bool>* cancel);

}  // namespace biped9::cli
