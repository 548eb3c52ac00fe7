// Holding torques: at q̇ = 0, q̈ = 0 the single-support equations (49) reduce to
// g_T = τ + J_cjᵀ F_cj; model::inverse_dynamics_single solves them for τ_m and F_cj.
// A gait's comparison lasts until the simulator's last sample on the 1 ms grid (its final row at
// the end event may fall between two).
#include "ragdoll/scenarios.hpp"

#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>

#include "io/input_error.hpp"
#include "model/kinematics.hpp"
#include "model/terms.hpp"

namespace biped9::ragdoll {

VectorQ flight_default_q0() {
  VectorQ q;
  q << 0.0, 1.3, 0.1, 0.4, -0.7, 0.2, -0.3, -0.4, 0.3;
  return q;
}

VectorQ flight_default_qd0() {
  VectorQ qd;
  qd << 0.5, 4.9, 0.3, 1.0, -2.0, 0.5, -1.0, 1.5, -0.3;
  return qd;
}

ScheduledComparison flight_comparison(const model::Robot& robot, const VectorQ& q0,
                                      const VectorQ& qd0, double duration) {
  const TorqueSource zero = [](double, const VectorQ&, const VectorQ&) -> model::Vector6 {
    return model::Vector6::Zero();
  };
  return {{"flight",
           q0,
           qd0,
           duration,
           1000.0,
           std::make_shared<TorqueLaw>(zero),
           default_thresholds(robot),
           model::Ground(),
           {}},
          zero,
          [](double) { return Contacts{}; }};
}

VectorQ standing_default_q0(const model::Robot& robot) {
  VectorQ q = VectorQ::Zero();
  q(1) = robot.legs[0][0].length + robot.legs[0][1].length;
  return q;
}

std::string standing_q0_problem(const model::Robot& robot, const VectorQ& q0) {
  model::Data data;
  data.q = q0;
  data.qd = VectorQ::Zero();
  model::forward_kinematics(robot, data);
  const double toe_y = data.leg[0].toe.p.y();
  const double tilt =
      std::remainder(data.leg[0].theta[2] - std::numbers::pi / 2, 2.0 * std::numbers::pi);
  char text[200];
  if (!(std::abs(toe_y) <= kStandingTolerance))
    std::snprintf(text, sizeof text,
                  "the stance foot (leg 1) must be on the ground for standing: its toe is %.3g m "
                  "%s the ground (toe y = %.9g m, tolerance %g m)",
                  std::abs(toe_y), toe_y > 0 ? "above" : "below", toe_y, kStandingTolerance);
  else if (!(std::abs(tilt) <= kStandingTolerance))
    std::snprintf(text, sizeof text,
                  "the stance foot (leg 1) must be flat on the ground for standing: it is tilted "
                  "by %.3g rad (tolerance %g rad)",
                  tilt, kStandingTolerance);
  else
    return "";
  return text;
}

model::Vector6 holding_torques(const model::Robot& robot, const VectorQ& q0, int leg) {
  model::Data data;
  model::compute_terms(robot, q0, VectorQ::Zero(), data);
  return model::inverse_dynamics_single(data, leg, VectorQ::Zero()).tau_m;
}

ScheduledComparison standing_comparison(const model::Robot& robot, const VectorQ& q0,
                                        const VectorQ& qd0, double duration) {
  const model::Vector6 tau = holding_torques(robot, q0, 0);
  const TorqueSource hold = [tau](double, const VectorQ&, const VectorQ&) { return tau; };
  return {{"standing",
           q0,
           qd0,
           duration,
           1000.0,
           std::make_shared<TorqueLaw>(hold),
           default_thresholds(robot),
           model::Ground(),
           {}},
          hold,
          [](double) {
            return Contacts{true, false};
          }};
}

GaitComparison gait_comparison(const model::Robot& robot, const sim::Scenario& s) {
  GaitComparison g;
  g.settings = s.settings;
  g.settings.output_dt = 1e-3;
  g.settings.progress = nullptr;
  g.plan = sim::plan_of(s, robot);
  g.run = sim::Simulator(robot, g.settings).run_plan(g.plan, s.duration);
  if (!g.comparable()) return g;
  g.setup = {
      s.name,
      g.plan.q0,
      g.plan.qd0,
      std::floor(g.run.samples.back().t / g.settings.output_dt + 1e-6) * g.settings.output_dt,
      1.0 / g.settings.output_dt,
      std::make_shared<GaitControl>(robot, g.plan),
      default_thresholds(robot),
      g.plan.ground,
      s.settings.pushes};
  return g;
}

}  // namespace biped9::ragdoll
