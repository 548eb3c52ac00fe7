// biped9 compare --engine mujoco: the JSON holds the scenario, MuJoCo's settings, each check
// (value, threshold, unit, basis, samples, verdict), where the largest residuals are, and each
// flight's gaps at h and h/2 with its bounds; the CSV one row per sample, t, phase and the
// residual of each of the nine rows (N, N·m). Exit 0 when every check passes and the run
// completed, else 1.
#include <cstdio>

#include <nlohmann/json.hpp>

#include "cli/compare_mujoco.hpp"
#include "model/phase.hpp"
#include "mujoco_engine/engine.hpp"
#include "sim/csv_schema.hpp"

namespace biped9::cli {
namespace {

nlohmann::ordered_json checks_json(const mujoco_engine::MujocoComparison& c) {
  nlohmann::ordered_json out;
  for (const mujoco_engine::Check& m : c.checks)
    out[m.name] = {{"value", m.applicable() ? nlohmann::ordered_json(m.value)
                                            : nlohmann::ordered_json(nullptr)},
                   {"threshold", m.applicable() ? nlohmann::ordered_json(m.threshold)
                                                : nlohmann::ordered_json(nullptr)},
                   {"unit", m.unit},
                   {"basis", m.applicable() ? m.basis : "not applicable: the run has no flight"},
                   {"samples", m.samples},
                   {"verdict", !m.applicable() ? "not applicable"
                               : m.pass()      ? "pass"
                                               : "fail"}};
  return out;
}

nlohmann::ordered_json flights_json(const mujoco_engine::MujocoComparison& c) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const mujoco_engine::FlightGap& g : c.flights)
    out.push_back({{"t0", g.t0},
                   {"t1", g.t1},
                   {"steps", g.steps},
                   {"com_gap", g.com},
                   {"com_gap_half_step", g.com_half},
                   {"com_bound", g.com_bound},
                   {"angle_gap", g.angle},
                   {"angle_gap_half_step", g.angle_half},
                   {"angle_bound", g.angle_bound},
                   {"pass", g.pass()}});
  return out;
}

std::string report_json(const MujocoCompared& in, const mujoco_engine::MujocoComparison& c,
                        bool pass) {
  const mujoco_engine::ResidualSummary& r = c.residual;
  nlohmann::ordered_json out;
  out["scenario"] = in.scenario;
  out["engine"] = "mujoco";
  out["duration"] = in.run.samples.empty() ? 0.0 : in.run.samples.back().t;
  out["samples"] = in.run.samples.size();
  out["mujoco"] = {{"engine", mujoco_engine::MujocoRobot::version()},
                   {"settings", c.settings.front()},
                   {"flight_step", c.max_step}};
  if (!in.run.failure.empty()) out["model"] = {{"failure", in.run.failure}};
  out["metrics"] = checks_json(c);
  out["residual"] = {{"force_at", r.force_at},
                     {"moment_at", r.moment_at},
                     {"force_terms", r.force_terms},
                     {"moment_terms", r.moment_terms}};
  out["flights"] = flights_json(c);
  out["pass"] = pass;
  return out.dump(2) + "\n";
}

void write_rows(const sim::SimResult& run, const mujoco_engine::MujocoComparison& c,
                io::CsvWriter& csv) {
  std::string line;
  for (std::size_t i = 0; i < run.samples.size(); ++i) {
    line.clear();
    io::append_number(line, run.samples[i].t);
    line += ',';
    line += model::phase_name(run.samples[i].phase);
    for (int k = 0; k < model::kNq; ++k) {
      line += ',';
      io::append_number(line, c.residual.per_sample[i](k));
    }
    csv.write_line(line);
  }
}

void print_failures(const MujocoCompared& in, const mujoco_engine::MujocoComparison& c) {
  for (const mujoco_engine::Check& m : c.checks)
    if (!m.pass())
      std::fprintf(stderr, "FAILED compare %s (mujoco): %s: %.4g %s > %.4g %s\n",
                   in.scenario.c_str(), m.name.c_str(), m.value, m.unit.c_str(), m.threshold,
                   m.unit.c_str());
  if (!in.run.failure.empty())
    std::fprintf(stderr, "FAILED compare %s (mujoco): model: the simulation stopped early: %s\n",
                 in.scenario.c_str(), in.run.failure.c_str());
}

}  // namespace

int compare_in_mujoco(const po::variables_map& vm, const model::Robot& robot,
                      const MujocoCompared& in, const std::atomic<bool>* cancel) {
  const mujoco_engine::MujocoComparison c = mujoco_engine::compare_with_mujoco(
      robot, in.run, in.plan ? &*in.plan : nullptr, in.settings, !in.plan);
  const bool pass = c.pass() && in.run.failure.empty();
  const int status = finish_compare(
      vm, sim::mujoco_residual_columns(), [&](io::CsvWriter& csv) { write_rows(in.run, c, csv); },
      report_json(in, c, pass), pass, cancel);
  print_failures(in, c);
  return status;
}

}  // namespace biped9::cli
