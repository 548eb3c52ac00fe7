// Paper (18)–(34). In Σ_v, with u(φ) = (sin φ, −cos φ) and the link angles
//   φ_thigh = q1, φ_shank = q1 + q2, φ_foot = q1 + q2 + q3 + π/2        (docs/CONVENTIONS.md)
// the joints are r_{k+1} = r_k + L_k u(φ_k) (hip r_0 = 0) and a link CoM is r_k + f_k L_k u(φ_k).
// Fixed-base Jacobian (23) of a point p on link k: column i ≤ k is ẑ × (p − r_i), and J̇_v's is
// ẑ × (ṗ − ṙ_i). The mobile-manipulator Jacobian (26), (33) of p is
//   mmJ_v = [ I₂ | ẑ × (R p) | R J_v ],   ẑ × (R p) = (J_x, J_y) of (34),
// with, since Ṙ a = ψ̇ ẑ × (R a),
//   mmJ̇_v = [ 0 | −ψ̇ R p + ẑ × (R ṗ) | ψ̇ ẑ × (R J_v) + R J̇_v ].
// Column i of R J_v is ẑ × d_i with d_i = R (p − r_i), and its rate ψ̇ ẑ × (ẑ × d_i) + ẑ × ḋ_i
// = −ψ̇ d_i + ẑ × ḋ_i, ḋ_i = R (ṗ − ṙ_i); the ψ_v column is the hip's (d_0 = R p, r_0 = 0).
// mmJ_ω (28), (34) is (0, 0, 1 | 1 … 1, 0 …): constant in the plane.
#include "model/kinematics.hpp"

#include <cmath>
#include <numbers>

#include "model/torso.hpp"

namespace biped9::model {
namespace {

using Directions = std::array<Vector2, kNlinks>;

// ẑ × a = (−a_y, a_x), written as one swap and one sign flip.
Vector2 z_cross(const Vector2& a) {
  return a.reverse().cwiseProduct(Vector2(-1.0, 1.0));
}

using Angles = std::array<double, kNlinks>;

// Link angles and rates of one leg (docs/CONVENTIONS.md "Leg geometry").
void set_angles(const Vector3& q_m, const Vector3& qd_m, Angles& phi, Angles& phid) {
  phi = {q_m(0), q_m(0) + q_m(1), q_m(0) + q_m(1) + q_m(2) + std::numbers::pi / 2};
  phid = {qd_m(0), qd_m(0) + qd_m(1), qd_m(0) + qd_m(1) + qd_m(2)};
}

// u(φ_k) of each link: the leg's only sines and cosines.
Directions link_directions(const Angles& phi) {
  Directions u;
  for (int k = 0; k < kNlinks; ++k) u[k] = Vector2(std::sin(phi[k]), -std::cos(phi[k]));
  return u;
}

// The chain (18) along link directions u, in Σ_v or turned into Σ0's axes: joints
// r_{k+1} = r_k + L_k u_k (r_0 = 0, the hip), CoMs r_k + f_k L_k u_k, and their velocities
// relative to Σ_v, with u̇_k = φ̇_k ẑ × u_k. (Inlined, like the helpers below, into the
// kinematics loop.)
[[gnu::always_inline]] inline void chain(const std::array<Link, kNlinks>& links,
                                         const Directions& u, const Angles& phid,
                                         std::array<Vector2, 4>& r_joint,
                                         std::array<Vector2, 4>& rd_joint,
                                         std::array<Vector2, kNlinks>& r_cm,
                                         std::array<Vector2, kNlinks>& rd_cm) {
  r_joint[0].setZero();
  rd_joint[0].setZero();
  for (int k = 0; k < kNlinks; ++k) {
    const Vector2 ud = phid[k] * z_cross(u[k]);
    const double L = links[k].length, f_L = links[k].com_fraction * links[k].length;
    r_joint[k + 1] = r_joint[k] + L * u[k];
    rd_joint[k + 1] = rd_joint[k] + L * ud;
    r_cm[k] = r_joint[k] + f_L * u[k];
    rd_cm[k] = rd_joint[k] + f_L * ud;
  }
}

// J_v (23) of a point p (velocity pd) on link k, and its derivative, in Σ_v.
template <int k>
void fixed_base_jacobian(const LegFixedBase& fb, const Vector2& p, const Vector2& pd, Matrix23& Jv,
                         Matrix23& Jvdot) {
  for (int i = 0; i < 3; ++i) {
    if (i > k) {
      Jv.col(i).setZero();
      Jvdot.col(i).setZero();
      continue;
    }
    Jv.col(i) = z_cross(p - fb.r_joint_v[i]);
    Jvdot.col(i) = z_cross(pd - fb.rd_joint_v[i]);
  }
}

// (18) and (23) of one leg into fb, whose angles are set.
[[gnu::always_inline]] inline void fill_fixed_base(const std::array<Link, kNlinks>& links,
                                                   const Directions& u, LegFixedBase& fb) {
  chain(links, u, fb.phid, fb.r_joint_v, fb.rd_joint_v, fb.r_cm_v, fb.rd_cm_v);
  fixed_base_jacobian<0>(fb, fb.r_cm_v[0], fb.rd_cm_v[0], fb.Jv_cm[0], fb.Jvdot_cm[0]);
  fixed_base_jacobian<1>(fb, fb.r_cm_v[1], fb.rd_cm_v[1], fb.Jv_cm[1], fb.Jvdot_cm[1]);
  fixed_base_jacobian<2>(fb, fb.r_cm_v[2], fb.rd_cm_v[2], fb.Jv_cm[2], fb.Jvdot_cm[2]);
  fixed_base_jacobian<2>(fb, fb.r_joint_v[3], fb.rd_joint_v[3], fb.Jv_toe, fb.Jvdot_toe);
}

// The leg's chain in Σ0's axes, relative to the hip: R r, R ṙ of its joints and CoMs.
struct TurnedChain {
  std::array<Vector2, 4> r_joint, rd_joint;
  std::array<Vector2, kNlinks> r_cm, rd_cm;
};

// Position, velocity, mmJ_v (33) and mmJ̇_v of a point on link k, into pm, from its R p, R ṗ.
template <int k>
[[gnu::always_inline]] inline void point_motion(const Data& data, const TurnedChain& c,
                                                const Vector2& Rp, const Vector2& Rpd,
                                                PointMotion& pm) {
  const double psid = data.qd(2);
  pm.p = data.q.head<2>() + Rp;
  pm.v = data.qd.head<2>() + psid * z_cross(Rp) + Rpd;
  pm.mmJ_v.leftCols<2>().setIdentity();
  pm.mmJdot_v.leftCols<2>().setZero();
  for (int i = 0; i < 3; ++i) {
    if (i > k) {  // joints beyond the point's link
      pm.mmJ_v.col(3 + i).setZero();
      pm.mmJdot_v.col(3 + i).setZero();
      continue;
    }
    const Vector2 d = Rp - c.r_joint[i], dd = Rpd - c.rd_joint[i];
    pm.mmJ_v.col(3 + i) = z_cross(d);
    pm.mmJdot_v.col(3 + i) = -psid * d + z_cross(dd);
  }
  pm.mmJ_v.col(2) = pm.mmJ_v.col(3);
  pm.mmJdot_v.col(2) = pm.mmJdot_v.col(3);
}

}  // namespace

LegFixedBase leg_fixed_base(const Robot& robot, int leg, const Vector3& q_m, const Vector3& qd_m) {
  LegFixedBase fb;
  set_angles(q_m, qd_m, fb.phi, fb.phid);
  fill_fixed_base(robot.legs[leg], link_directions(fb.phi), fb);
  return fb;
}

void forward_kinematics(const Robot& robot, Data& data) {
  static_assert(kNlinks == 3);
  const double psi = data.q(2), psid = data.qd(2);
  data.R0v = R(psi);
  const Vector2 Rr_c = data.R0v * robot.torso.r_cv;
  data.torso_cm = data.q.head<2>() + Rr_c;
  data.torso_cm_v = data.qd.head<2>() + psid * z_cross(Rr_c);

  // Every sine and cosine of the state first, then arithmetic only. The Σ_v chain and its
  // Jacobians (23) are not needed here (leg_fixed_base has them): Σ0's come from R u directly.
  std::array<Angles, kNlegs> phi, phid;
  std::array<Directions, kNlegs> u;
  for (int j = 0; j < kNlegs; ++j) {
    const int o = leg_offset(j);
    set_angles(data.q.segment<3>(o), data.qd.segment<3>(o), phi[j], phid[j]);
    u[j] = link_directions(phi[j]);
  }
  for (int j = 0; j < kNlegs; ++j) {
    LegData& L = data.leg[j];
    // R r = the chain along R u (R ẑ × u = ẑ × R u).
    Directions Ru;
    for (int k = 0; k < kNlinks; ++k) Ru[k] = data.R0v * u[j][k];
    TurnedChain c;
    chain(robot.legs[j], Ru, phid[j], c.r_joint, c.rd_joint, c.r_cm, c.rd_cm);
    point_motion<0>(data, c, c.r_cm[0], c.rd_cm[0], L.cm[0]);
    point_motion<1>(data, c, c.r_cm[1], c.rd_cm[1], L.cm[1]);
    point_motion<2>(data, c, c.r_cm[2], c.rd_cm[2], L.cm[2]);
    point_motion<2>(data, c, c.r_joint[3], c.rd_joint[3], L.toe);
    for (int i = 0; i < 4; ++i) L.r_joint[i] = data.q.head<2>() + c.r_joint[i];
    for (int k = 0; k < kNlinks; ++k) {
      L.theta[k] = psi + phi[j][k];
      L.omega[k] = psid + phid[j][k];
    }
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
