// Paper (18)–(34). In Σ_v, with u(φ) = (sin φ, −cos φ) and the link angles
//   φ_thigh = q1, φ_shank = q1 + q2, φ_foot = q1 + q2 + q3 + π/2        (MODEL.md)
// the joints are r_{k+1} = r_k + L_k u(φ_k) (hip r_0 = 0) and a link CoM is r_k + f_k L_k u(φ_k).
// Fixed-base Jacobian (23) of a point p on link k: column i ≤ k is ẑ × (p − r_i), and J̇_v's is
// ẑ × (ṗ − ṙ_i). The mobile-manipulator Jacobian (26), (33) of p is
//   mmJ_v = [ I₂ | ẑ × (R p) | R J_v ],   ẑ × (R p) = (J_x, J_y) of (34),
// with, since Ṙ a = ψ̇ ẑ × (R a),
//   mmJ̇_v = [ 0 | −ψ̇ R p + ẑ × (R ṗ) | ψ̇ ẑ × (R J_v) + R J̇_v ].
// mmJ_ω (28), (34) is (0, 0, 1 | 1 … 1, 0 …): constant in the plane.
#include "model/kinematics.hpp"

#include <cmath>
#include <numbers>

#include "model/torso.hpp"

namespace biped9::model {
namespace {

Vector2 z_cross(const Vector2& a) {
  return {-a.y(), a.x()};
}

// J_v (23) of a point p (velocity pd) on link k, and its derivative, in Σ_v.
void fixed_base_jacobian(const LegFixedBase& fb, int k, const Vector2& p, const Vector2& pd,
                         Matrix23& Jv, Matrix23& Jvdot) {
  Jv.setZero();
  Jvdot.setZero();
  for (int i = 0; i <= k; ++i) {
    Jv.col(i) = z_cross(p - fb.r_joint_v[i]);
    Jvdot.col(i) = z_cross(pd - fb.rd_joint_v[i]);
  }
}

// Position, velocity, mmJ_v (33) and mmJ̇_v of a point given in Σ_v.
PointMotion point_motion(const Data& data, const Vector2& p_v, const Vector2& pd_v,
                         const Matrix23& Jv, const Matrix23& Jvdot) {
  const Eigen::Matrix2d& R0v = data.R0v;
  const double psid = data.qd(2);
  const Vector2 Rp = R0v * p_v;
  const Vector2 Rpd = R0v * pd_v;
  const Matrix23 RJv = R0v * Jv;

  PointMotion pm;
  pm.p = data.q.head<2>() + Rp;
  pm.v = data.qd.head<2>() + psid * z_cross(Rp) + Rpd;
  pm.mmJ_v.leftCols<2>().setIdentity();
  pm.mmJ_v.col(2) = z_cross(Rp);
  pm.mmJ_v.rightCols<3>() = RJv;
  pm.mmJdot_v.leftCols<2>().setZero();
  pm.mmJdot_v.col(2) = -psid * Rp + z_cross(Rpd);
  for (int i = 0; i < 3; ++i) pm.mmJdot_v.col(3 + i) = psid * z_cross(RJv.col(i));
  pm.mmJdot_v.rightCols<3>() += R0v * Jvdot;
  return pm;
}

}  // namespace

LegFixedBase leg_fixed_base(const Robot& robot, int leg, const Vector3& q_m, const Vector3& qd_m) {
  LegFixedBase fb;
  fb.phi = {q_m(0), q_m(0) + q_m(1), q_m(0) + q_m(1) + q_m(2) + std::numbers::pi / 2};
  fb.phid = {qd_m(0), qd_m(0) + qd_m(1), qd_m(0) + qd_m(1) + qd_m(2)};
  fb.r_joint_v[0].setZero();
  fb.rd_joint_v[0].setZero();
  for (int k = 0; k < kNlinks; ++k) {
    const Link& link = robot.legs[leg][k];
    const Vector2 u(std::sin(fb.phi[k]), -std::cos(fb.phi[k]));
    const Vector2 ud = fb.phid[k] * z_cross(u);
    fb.r_joint_v[k + 1] = fb.r_joint_v[k] + link.length * u;
    fb.rd_joint_v[k + 1] = fb.rd_joint_v[k] + link.length * ud;
    fb.r_cm_v[k] = fb.r_joint_v[k] + link.com_fraction * link.length * u;
    fb.rd_cm_v[k] = fb.rd_joint_v[k] + link.com_fraction * link.length * ud;
  }
  for (int k = 0; k < kNlinks; ++k)
    fixed_base_jacobian(fb, k, fb.r_cm_v[k], fb.rd_cm_v[k], fb.Jv_cm[k], fb.Jvdot_cm[k]);
  fixed_base_jacobian(fb, 2, fb.r_joint_v[3], fb.rd_joint_v[3], fb.Jv_toe, fb.Jvdot_toe);
  return fb;
}

void forward_kinematics(const Robot& robot, Data& data) {
  const double psi = data.q(2), psid = data.qd(2);
  data.R0v = R(psi);
  const Vector2 Rr = data.R0v * robot.torso.r_cv;
  data.torso_cm = data.q.head<2>() + Rr;
  data.torso_cm_v = data.qd.head<2>() + psid * z_cross(Rr);

  for (int j = 0; j < kNlegs; ++j) {
    const int o = leg_offset(j);
    LegData& L = data.leg[j];
    L.fb = leg_fixed_base(robot, j, data.q.segment<3>(o), data.qd.segment<3>(o));
    const LegFixedBase& fb = L.fb;
    for (int k = 0; k < kNlinks; ++k) {
      L.cm[k] = point_motion(data, fb.r_cm_v[k], fb.rd_cm_v[k], fb.Jv_cm[k], fb.Jvdot_cm[k]);
      L.theta[k] = psi + fb.phi[k];
      L.omega[k] = psid + fb.phid[k];
    }
    L.toe = point_motion(data, fb.r_joint_v[3], fb.rd_joint_v[3], fb.Jv_toe, fb.Jvdot_toe);
    for (int i = 0; i < 4; ++i) L.r_joint[i] = data.q.head<2>() + data.R0v * fb.r_joint_v[i];
  }
}

std::array<BodyPose, 1 + kNlegs * kNlinks> body_poses(const Data& data) {
  std::array<BodyPose, 1 + kNlegs * kNlinks> poses;
  poses[0] = {data.torso_cm, data.q(2)};
  for (int j = 0; j < kNlegs; ++j)
    for (int k = 0; k < kNlinks; ++k)
      poses[1 + kNlinks * j + k] = {data.leg[j].cm[k].p, data.leg[j].theta[k]};
  return poses;
}

}  // namespace biped9::model
