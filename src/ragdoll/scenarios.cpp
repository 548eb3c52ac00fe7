// Holding torques: at q̇ = 0, q̈ = 0 the single-support equations (49) reduce to
// g_T = τ + J_cjᵀ F_cj; model::inverse_dynamics_single solves them for τ_m and F_cj.
#include "ragdoll/scenarios.hpp"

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

Scenario flight_scenario(const model::Robot& robot, const VectorQ& q0, const VectorQ& qd0,
                         double duration) {
  const TorqueSource zero = [](double, const VectorQ&, const VectorQ&) -> model::Vector6 {
    return model::Vector6::Zero();
  };
  return {{"flight", q0, qd0, duration, 1000.0, zero, default_thresholds(robot)},
          [](double) { return Contacts{}; }};
}

VectorQ standing_default_q0() {
  VectorQ q = VectorQ::Zero();
  q(1) = 1.16;
  return q;
}

model::Vector6 holding_torques(const model::Robot& robot, const VectorQ& q0, int leg) {
  model::Data data;
  model::compute_terms(robot, q0, VectorQ::Zero(), data);
  return model::inverse_dynamics_single(data, leg, VectorQ::Zero()).tau_m;
}

Scenario standing_scenario(const model::Robot& robot, const VectorQ& q0, const VectorQ& qd0,
                           double duration) {
  const model::Vector6 tau = holding_torques(robot, q0, 0);
  const TorqueSource hold = [tau](double, const VectorQ&, const VectorQ&) { return tau; };
  return {{"standing", q0, qd0, duration, 1000.0, hold, default_thresholds(robot)}, [](double) {
            return Contacts{true, false};
          }};
}

}  // namespace biped9::ragdoll
