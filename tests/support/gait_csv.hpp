// Synthetic trajectories in the simulator's CSV format (its 9-DOF header: t, phase, q, q̇, τ,
// toe wrenches), for the render and CLI tests: no simulator involved. The joint angles follow
// smooth sinusoids of a walk-like gait, the phases cycle single1 → double → single2 → double,
// and the stance toe carries a wrench of about the robot's weight.
#pragma once

#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "io/csv.hpp"
#include "model/robot.hpp"

namespace biped9::test {

inline const std::vector<std::string> kSimulatorColumns = {
    "t",    "phase", "x",    "y",    "psi", "q1",  "q2",  "q3",  "q4",  "q5",   "q6",
    "xd",   "yd",    "psid", "qd1",  "qd2", "qd3", "qd4", "qd5", "qd6", "tau1", "tau2",
    "tau3", "tau4",  "tau5", "tau6", "fx1", "fy1", "n1",  "fx2", "fy2", "n2"};

struct GaitRow {
  double t = 0;
  std::string phase = "flight";
  model::VectorQ q = model::VectorQ::Zero();
  std::array<double, 6> wrench{};  // fx1, fy1, n1, fx2, fy2, n2
};

// Writes `rows` to `path` (velocities and torques zero).
inline void write_gait_csv(const std::string& path, const std::vector<GaitRow>& rows) {
  io::CsvWriter writer(path, kSimulatorColumns);
  for (const GaitRow& r : rows) {
    std::string line;
    io::append_number(line, r.t);
    line += "," + r.phase;
    for (int i = 0; i < model::kNq; ++i) io::append_number(line += ",", r.q(i));
    for (int i = 0; i < model::kNq + 6; ++i) line += ",0";
    for (double f : r.wrench) io::append_number(line += ",", f);
    writer.write_line(line);
  }
  writer.commit();
}

// A walk-like trajectory sampled every dt for `duration` seconds, one gait cycle per second.
inline std::vector<GaitRow> synthetic_walk(double duration, double dt) {
  std::vector<GaitRow> rows;
  const double w = 2 * std::numbers::pi;
  for (int i = 0; i * dt <= duration + 1e-12; ++i) {
    GaitRow r;
    r.t = i * dt;
    const double s = std::fmod(r.t, 1.0);
    r.phase = s < 0.4 ? "single1" : s < 0.5 ? "double" : s < 0.9 ? "single2" : "double";
    const double q1 = 0.35 * std::sin(w * r.t), q2 = -0.3 - 0.2 * std::sin(w * r.t + 1);
    const double q5 = -0.3 + 0.2 * std::sin(w * r.t + 1);
    r.q << 0.6 * r.t, 1.08 + 0.02 * std::cos(2 * w * r.t), 0.05 * std::sin(w * r.t), q1, q2,
        -q1 - q2, -q1, q5, q1 - q5;
    const bool leg1 = r.phase != "single2", leg2 = r.phase != "single1";
    const double share = r.phase == "double" ? 0.5 : 1.0;
    if (leg1) r.wrench = {40, 880 * share, -88 * share, 0, 0, 0};
    if (leg2) {
      r.wrench[3] = -30;
      r.wrench[4] = 880 * share;
      r.wrench[5] = -44 * share;
    }
    rows.push_back(r);
  }
  return rows;
}

}  // namespace biped9::test
