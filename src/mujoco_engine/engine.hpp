// MuJoCo as a second engine beside Box2D: a biped9 run checked against MuJoCo's model of the
// exported MJCF. Two kinds of checks:
// - the equations of motion at every sample (residual.hpp): max |r| over the samples, in N
//   (rows x, y) and N·m (ψ_v, q1..q6), against kResidualRounding · ε · max ‖terms‖;
// - each flight integrated by MuJoCo's RK4 (flight.hpp) at steps h and h/2 from biped9's state
//   at lift-off to the touchdown time: the gap of the whole robot's CoM (m) and of the angles
//   ψ_v, q1..q6 (rad) to biped9's state there, max over the flights, against a bound from the
//   two integrators' orders (engine.cpp). A run without a flight has no flight check (not
//   applicable).
#pragma once

#include <string>
#include <vector>

#include "mujoco_engine/flight.hpp"
#include "mujoco_engine/residual.hpp"

namespace biped9::mujoco_engine {

struct Check {
  std::string name, unit;
  double value = 0, threshold = 0;
  long samples = 0;   // samples or flights it covers; 0: not applicable, a pass
  std::string basis;  // what the threshold is, in one sentence with its numbers
  bool applicable() const { return samples > 0; }
  bool pass() const { return !applicable() || value <= threshold; }
};

// One flight's gaps at touchdown, MuJoCo's RK4 at h and h/2 against biped9.
struct FlightGap {
  double t0, t1;                  // s
  long steps;                     // MuJoCo steps at h
  double com, angle;              // at h: m, rad
  double com_half, angle_half;    // at h/2
  double com_bound, angle_bound;  // the thresholds of this flight, m, rad
  bool pass() const { return com <= com_bound && angle <= angle_bound; }
};

struct MujocoComparison {
  ResidualSummary residual;
  std::vector<FlightGap> flights;
  std::vector<Check> checks;  // residual_force_max, residual_moment_max, flight_com_gap_max,
                              // flight_angle_gap_max
  double max_step = 0;        // h, s
  std::vector<std::string> settings;  // one line each, for the outputs
  bool pass() const;
};

// The checks of a residual summary and flights (none: not applicable), in the order above.
std::vector<Check> mujoco_checks(const ResidualSummary& residual,
                                 const std::vector<FlightGap>& flights);

// The MuJoCo step h of the flights, s.
inline constexpr double kFlightStep = 1e-3;

// RUN of ROBOT under SETTINGS (its integrator bounds its own error at touchdown; its pushes),
// PLAN its plan when a gait, else null; `whole_run`: a flight scenario, the run one flight.
MujocoComparison compare_with_mujoco(const model::Robot& robot, const sim::SimResult& run,
                                     const control::GaitPlan* plan,
                                     const sim::SimSettings& settings, bool whole_run);

}  // namespace biped9::mujoco_engine
