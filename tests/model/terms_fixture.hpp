// Shared by the model's identity tests: terms at a state, and the body poses used as the
// independent reference (CoM positions and link angles, nothing from H_T or J_c).
#pragma once

#include "model/kinematics.hpp"
#include "model/terms.hpp"

namespace biped9::test {

inline const model::Robot& robot() {
  static const model::Robot r = model::Robot::table2();
  return r;
}

inline model::Data terms_at(const model::VectorQ& q, const model::VectorQ& qd) {
  model::Data d;
  model::compute_terms(robot(), q, qd, d);
  return d;
}

// (x, y, angle) of the 7 bodies, stacked: 21 numbers.
inline Eigen::Matrix<double, 21, 1> stacked_poses(const model::VectorQ& q) {
  const auto poses = model::body_poses(terms_at(q, model::VectorQ::Zero()));
  Eigen::Matrix<double, 21, 1> out;
  for (int b = 0; b < 7; ++b) out.segment<3>(3 * b) << poses[b].com, poses[b].angle;
  return out;
}

}  // namespace biped9::test
