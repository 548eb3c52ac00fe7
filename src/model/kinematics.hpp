// Kinematics of the biped: the legs as manipulators on the moving torso (paper Sec. III-A, B).
#pragma once

#include "model/data.hpp"

namespace biped9::model {

// Fixed-base kinematics (18) and Jacobians (23) of leg `leg` (0 or 1) in Σ_v.
LegFixedBase leg_fixed_base(const Robot& robot, int leg, const Vector3& q_m, const Vector3& qd_m);

// Stage 1: fills data.R0v, the torso CoM and, per leg, every link CoM's and the toe's position,
// velocity, mmJ̇_v q̇ and mmJ_v (33), the joints and the absolute link angles, from data.q, data.qd.
void forward_kinematics(const Robot& robot, Data& data);

// d/dt mmJ_v (Σ0, 1/s) of `point` of `leg` (forward_kinematics done), on link `link` (the toe:
// the foot's, 2): columns x_v, y_v zero, column i ≤ link ẑ × (ṗ − ṙ_i), the ψ_v column the hip's.
Matrix26 mmJdot_v(const LegData& leg, const PointMotion& point, int link);

// Σ_k mmJ_v,kᵀ f_k (on q_pj, N or N·m) of forces f_k (Σ0, N) at the link CoMs of `leg`
// (forward_kinematics done), over mmJ_v's nonzero columns (33): the ψ_v column is the hip's.
// (C_T q̇'s legs, coriolis.cpp; inline, so that its result stays in registers.)
inline Eigen::Matrix<double, 6, 1> cm_forces_on_q(const LegData& leg,
                                                  const std::array<Vector2, kNlinks>& f) {
  static_assert(kNlinks == 3);
  Eigen::Matrix<double, 6, 1> Q;
  Q.head<2>() = f[0] + f[1] + f[2];
  // Joint i moves the CoMs of links k ≥ i.
  for (int i = 0; i < kNlinks; ++i) {
    Q(3 + i) = 0.0;
    for (int k = i; k < kNlinks; ++k) Q(3 + i) += leg.cm[k].mmJ_v.col(3 + i).dot(f[k]);
  }
  Q(2) = Q(3);
  return Q;
}

// Body poses in Σ0 for drawing and tests: index 0 the torso, then thigh, shank, foot of leg 1,
// then of leg 2. (x, y) is the CoM, the angle that of the link (foot: φ_foot + ψ_v, φ_foot as
// in docs/CONVENTIONS.md "Leg geometry").
struct BodyPose {
  Vector2 com;
  double angle;
};
std::array<BodyPose, 1 + kNlegs * kNlinks> body_poses(const Data& data);

}  // namespace biped9::model
