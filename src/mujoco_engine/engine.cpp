// The thresholds.
// Residual: r sums, per row, ~20 rounded terms computed by two algorithms: biped9's q̈ and F_c
// from its KKT system (15 unknowns; a backward-stable solve leaves a residual of at most
// γ_15 ‖terms‖, γ_n = n ε / (1 − n ε) ≈ n ε), MuJoCo's M q̈ + b (mj_inverse: 9 products and
// the bias, γ_10) and the subtraction of S τ and the toes' 6 products (γ_7), and the models'
// own terms agree to ~ε ‖terms‖ (tests/formats). So |r_i| ≤ (15 + 10 + 7 + 1) ε ‖terms‖_i;
// kResidualRounding = 33, against the run's largest ‖terms‖ (measured: 0.7–3.3 ε ‖terms‖).
// Flight gap: MuJoCo's RK4 at h has a global error C h⁴ (order 4; the pieces end at the
// torques' breaks, where the law is smooth), so x_h − x_{h/2} = (15/16) C h⁴ and its error at
// touchdown is (16/15) |x_h − x_{h/2}| (Richardson); biped9's own error there is, for its
// Dormand–Prince, within one step's tolerance abs_tol + rel_tol |x(t1)|∞ (its estimate bounds
// the 4th-order solution, the 5th-order one it keeps is better: measured ~1e-12 at 1e-10), and
// for its RK4 at step dt, C dt⁴ with MuJoCo's C (the same method on the same ODE). A flight's
// bound on the gap at h is the sum, for the CoM (m) and the angles (rad) alike.
#include "mujoco_engine/engine.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "model/energy.hpp"
#include "model/kinematics.hpp"

namespace biped9::mujoco_engine {
namespace {

constexpr double kEpsilon = std::numeric_limits<double>::epsilon();
constexpr double kResidualRounding = 33.0;    // dimensionless, × ε ‖terms‖ (above)
constexpr double kRichardson4 = 16.0 / 15.0;  // RK4's error at h from x_h − x_{h/2}

model::Vector2 com_of(const model::Robot& robot, const model::VectorQ& q) {
  model::Data data;
  data.q = q;
  data.qd = model::VectorQ::Zero();
  model::forward_kinematics(robot, data);
  return model::compute_energetics(robot, data).com;
}

double angle_gap(const model::VectorQ& a, const model::VectorQ& b) {
  return (a.tail<7>() - b.tail<7>()).cwiseAbs().maxCoeff();
}

// biped9's own error at touchdown, for a MuJoCo error estimate E at step h (above).
double biped9_error(const sim::IntegratorSettings& s, const Flight& f, double mujoco_error,
                    double h) {
  if (s.method == sim::Method::rk4) return mujoco_error * std::pow(s.dt / h, 4);
  const double x = std::max(f.q1.cwiseAbs().maxCoeff(), f.qd1.cwiseAbs().maxCoeff());
  return s.abs_tol + s.rel_tol * x;
}

FlightGap flight_gap(const model::Robot& robot, MujocoRobot& mujoco, const sim::SimResult& run,
                     const control::GaitPlan* plan, const sim::SimSettings& settings,
                     const Flight& f) {
  const FlightTorques torques = flight_torques(robot, plan, run, f);
  const FlightEnd at_h = integrate_flight(mujoco, f, torques, settings.pushes, kFlightStep);
  const FlightEnd at_half = integrate_flight(mujoco, f, torques, settings.pushes, kFlightStep / 2);
  const model::Vector2 c = com_of(robot, f.q1), c_h = com_of(robot, at_h.q),
                       c_half = com_of(robot, at_half.q);
  const double com_error = kRichardson4 * (c_h - c_half).norm();
  const double angle_error = kRichardson4 * angle_gap(at_h.q, at_half.q);
  return {f.t0,
          f.t1,
          at_h.steps,
          (c_h - c).norm(),
          angle_gap(at_h.q, f.q1),
          (c_half - c).norm(),
          angle_gap(at_half.q, f.q1),
          com_error + biped9_error(settings.integrator, f, com_error, kFlightStep),
          angle_error + biped9_error(settings.integrator, f, angle_error, kFlightStep)};
}

std::string residual_basis(double factor, double terms, const char* unit) {
  char text[200];
  std::snprintf(text, sizeof text,
                "%g eps times the largest sum of the terms' magnitudes, %.4g %s: the rounding of "
                "the two models' sums and of biped9's KKT solve",
                factor, terms, unit);
  return text;
}

// The flight with the largest gap relative to its bound, for a check's value and threshold.
Check flight_check(const std::vector<FlightGap>& flights, bool com) {
  Check c{com ? "flight_com_gap_max" : "flight_angle_gap_max",
          com ? "m" : "rad",
          0,
          0,
          long(flights.size()),
          "the flight whose gap is largest against its bound (16/15 |x_h - x_h/2|, RK4's error "
          "at h, plus biped9's integrator's own)"};
  double worst = -1;
  for (const FlightGap& g : flights) {
    const double value = com ? g.com : g.angle, bound = com ? g.com_bound : g.angle_bound;
    const double ratio = value / bound;
    if (!(ratio <= worst)) worst = ratio, c.value = value, c.threshold = bound;
  }
  return c;
}

}  // namespace

std::vector<Check> mujoco_checks(const ResidualSummary& r, const std::vector<FlightGap>& flights) {
  return {{"residual_force_max", "N", r.force, kResidualRounding * kEpsilon * r.force_terms,
           r.samples, residual_basis(kResidualRounding, r.force_terms, "N")},
          {"residual_moment_max", "N m", r.moment, kResidualRounding * kEpsilon * r.moment_terms,
           r.samples, residual_basis(kResidualRounding, r.moment_terms, "N m")},
          flight_check(flights, true),
          flight_check(flights, false)};
}

bool MujocoComparison::pass() const {
  return std::all_of(checks.begin(), checks.end(), [](const Check& c) { return c.pass(); });
}

MujocoComparison compare_with_mujoco(const model::Robot& robot, const sim::SimResult& run,
                                     const control::GaitPlan* plan,
                                     const sim::SimSettings& settings, bool whole_run) {
  MujocoRobot mujoco(robot);
  MujocoComparison out;
  out.max_step = kFlightStep;
  out.residual = run_residual(mujoco, run.samples);
  for (const Flight& f : flights_of(run, whole_run))
    out.flights.push_back(flight_gap(robot, mujoco, run, plan, settings, f));
  out.checks = mujoco_checks(out.residual, out.flights);
  char line[300];
  std::snprintf(line, sizeof line,
                "%s: the robot's MJCF compiled from memory; the equations of motion by "
                "mj_inverse at every sample; each flight by RK4 (mjINT_RK4) in steps of at most "
                "%g s and %g s, contacts and constraints off, the run's torques at every stage",
                MujocoRobot::version().c_str(), kFlightStep, kFlightStep / 2);
  out.settings = {line};
  return out;
}

}  // namespace biped9::mujoco_engine
