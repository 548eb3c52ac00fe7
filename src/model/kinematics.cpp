// Paper (18)–(34). In Σ_v, with u(φ) = (sin φ, −cos φ) and the link angles
//   φ_thigh = q1, φ_shank = q1 + q2, φ_foot = q1 + q2 + q3 + π/2        (docs/CONVENTIONS.md)
// the joints are r_{k+1} = r_k + L_k u(φ_k) (hip r_0 = 0) and a link CoM is r_k + f_k L_k u(φ_k).
// In Σ0 the same chain runs along U_k = R(ψ_v) u(φ_k) = u(θ_k), θ_k = ψ_v + φ_k, from the hip
// r_v: with ω_k = θ̇_k and U̇_k = ω_k ẑ × U_k, at q̈ = 0 (θ̈_k = 0, r̈_v = 0)
//   r_{k+1} = r_k + L_k U_k,   ṙ_{k+1} = ṙ_k + L_k ω_k ẑ × U_k,   J̇q̇_{k+1} = J̇q̇_k − L_k ω_k² U_k,
// so one sine and cosine per absolute angle θ_k (and ψ_v), all seven in one batch (sin_cos.hpp),
// and no rotation of the chain.
// Fixed-base Jacobian (23) of a point p on link k: column i ≤ k is ẑ × (p − r_i), and J̇_v's is
// ẑ × (ṗ − ṙ_i). The mobile-manipulator Jacobian (26), (33) of p is
//   mmJ_v = [ I₂ | ẑ × (p − r_v) | ẑ × (p − r_i), i ≤ k ],   ẑ × (p − r_v) = (J_x, J_y) of (34),
// and its rate, from the same columns, mmJ̇_v = [ 0 | ẑ × (ṗ − ṙ_v) | ẑ × (ṗ − ṙ_i) ] (Σ0
// velocities); mmJ̇_v q̇ is the chain's J̇q̇ above. mmJ_ω (28), (34) is (0, 0, 1 | 1 … 1, 0 …):
// constant in the plane.
#include "model/kinematics.hpp"

#include <cmath>
#include <numbers>

#include "model/sin_cos.hpp"
#include "model/torso.hpp"

namespace biped9::model {
namespace {

using Directions = std::array<Vector2, kNlinks>;
using Angles = std::array<double, kNlinks>;

// ẑ × a = (−a_y, a_x), written as one swap and one sign flip.
Vector2 z_cross(const Vector2& a) {
  return a.reverse().cwiseProduct(Vector2(-1.0, 1.0));
}

// Link angles and rates of one leg relative to a base turned by psi at the rate psid
// (docs/CONVENTIONS.md "Leg geometry"): φ_k in Σ_v for psi = 0, θ_k = ψ_v + φ_k in Σ0.
void set_angles(const Vector3& q_m, const Vector3& qd_m, double psi, double psid, Angles& phi,
                Angles& phid) {
  phi = {psi + q_m(0), psi + q_m(0) + q_m(1),
         psi + q_m(0) + q_m(1) + q_m(2) + std::numbers::pi / 2};
  phid = {psid + qd_m(0), psid + qd_m(0) + qd_m(1), psid + qd_m(0) + qd_m(1) + qd_m(2)};
}

// u(φ_k) of each link, for the fixed-base kinematics (forward_kinematics batches its angles).
Directions link_directions(const Angles& phi) {
  Directions u;
  for (int k = 0; k < kNlinks; ++k) u[k] = Vector2(std::sin(phi[k]), -std::cos(phi[k]));
  return u;
}

// The chain (18) from the hip along the link directions u_k turning at the rates φ̇_k (in Σ_v,
// or in Σ0 with the absolute θ_k): joints r_{k+1} = r_k + L_k u_k (r_0 = 0), CoMs
// r_k + f_k L_k u_k, their velocities relative to the hip and their accelerations at q̈ = 0.
[[gnu::always_inline]] inline LegChain chain(const std::array<Link, kNlinks>& links,
                                             const Directions& u, const Angles& phid) {
  LegChain c;
  c.r_joint[0].setZero();
  c.rd_joint[0].setZero();
  c.rdd_joint[0].setZero();
  for (int k = 0; k < kNlinks; ++k) {
    const Vector2 ud = phid[k] * z_cross(u[k]), udd = -(phid[k] * phid[k]) * u[k];
    const double L = links[k].length, f_L = links[k].com_fraction * links[k].length;
    // r + s d along link k; from the hip (k = 0, where r, ṙ, J̇q̇ are 0) just s d, since the
    // compiler may not drop the 0 + of 0 + s d (it would turn −0 into +0).
    const auto along = [k](const Vector2& r, double s, const Vector2& d) -> Vector2 {
      return k == 0 ? Vector2(s * d) : Vector2(r + s * d);
    };
    c.r_joint[k + 1] = along(c.r_joint[k], L, u[k]);
    c.rd_joint[k + 1] = along(c.rd_joint[k], L, ud);
    c.rdd_joint[k + 1] = along(c.rdd_joint[k], L, udd);
    c.r_cm[k] = along(c.r_joint[k], f_L, u[k]);
    c.rd_cm[k] = along(c.rd_joint[k], f_L, ud);
    c.rdd_cm[k] = along(c.rdd_joint[k], f_L, udd);
  }
  return c;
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
    Jv.col(i) = z_cross(p - fb.chain_v.r_joint[i]);
    Jvdot.col(i) = z_cross(pd - fb.chain_v.rd_joint[i]);
  }
}

// Position, velocity, J̇q̇ and mmJ_v (33) of a point on link k, into pm, from its place r, ṙ,
// J̇q̇ on the chain c relative to the hip (Σ0).
template <int k>
[[gnu::always_inline]] inline void point_motion(const Data& data, const LegChain& c,
                                                const Vector2& r, const Vector2& rd,
                                                const Vector2& rdd, PointMotion& pm) {
  pm.p = data.q.head<2>() + r;
  pm.v = data.qd.head<2>() + rd;
  pm.Jdot_qd = rdd;
  pm.mmJ_v.leftCols<2>().setIdentity();
  pm.mmJ_v.col(2) = z_cross(r);
  pm.mmJ_v.col(3) = pm.mmJ_v.col(2);  // the hip: r_0 = 0
  for (int i = 1; i < 3; ++i) {
    if (i > k)  // joints beyond the point's link
      pm.mmJ_v.col(3 + i).setZero();
    else
      pm.mmJ_v.col(3 + i) = z_cross(r - c.r_joint[i]);
  }
}

}  // namespace

LegFixedBase leg_fixed_base(const Robot& robot, int leg, const Vector3& q_m, const Vector3& qd_m) {
  LegFixedBase fb;
  set_angles(q_m, qd_m, 0.0, 0.0, fb.phi, fb.phid);
  fb.chain_v = chain(robot.legs[leg], link_directions(fb.phi), fb.phid);
  const LegChain& c = fb.chain_v;
  fixed_base_jacobian<0>(fb, c.r_cm[0], c.rd_cm[0], fb.Jv_cm[0], fb.Jvdot_cm[0]);
  fixed_base_jacobian<1>(fb, c.r_cm[1], c.rd_cm[1], fb.Jv_cm[1], fb.Jvdot_cm[1]);
  fixed_base_jacobian<2>(fb, c.r_cm[2], c.rd_cm[2], fb.Jv_cm[2], fb.Jvdot_cm[2]);
  fixed_base_jacobian<2>(fb, c.r_joint[3], c.rd_joint[3], fb.Jv_toe, fb.Jvdot_toe);
  return fb;
}

void forward_kinematics(const Robot& robot, Data& data) {
  static_assert(kNlinks == 3);
  static_assert(1 + kNlegs * kNlinks <= kNangles);
  const double psi = data.q(2), psid = data.qd(2);

  // Every sine and cosine of the state in one batch (lane 0 ψ_v, then θ_jk), then arithmetic.
  const auto lane = [](int j, int k) { return 1 + kNlinks * j + k; };
  AngleLanes angles{};
  angles[0] = psi;
  for (int j = 0; j < kNlegs; ++j) {
    const int o = leg_offset(j);
    LegData& L = data.leg[j];
    set_angles(data.q.segment<3>(o), data.qd.segment<3>(o), psi, psid, L.theta, L.omega);
    for (int k = 0; k < kNlinks; ++k) angles[lane(j, k)] = L.theta[k];
  }
  const SinCos sc = sin_cos(angles);
  std::array<Directions, kNlegs> U;
  for (int j = 0; j < kNlegs; ++j)
    for (int k = 0; k < kNlinks; ++k) U[j][k] = Vector2(sc.sin[lane(j, k)], -sc.cos[lane(j, k)]);

  data.R0v = R(sc.cos[0], sc.sin[0]);
  const Vector2 Rr_c = data.R0v * robot.torso.r_cv;
  data.torso_cm = data.q.head<2>() + Rr_c;
  data.torso_cm_v = data.qd.head<2>() + psid * z_cross(Rr_c);
  for (int j = 0; j < kNlegs; ++j) {
    LegData& L = data.leg[j];
    const LegChain c = chain(robot.legs[j], U[j], L.omega);
    point_motion<0>(data, c, c.r_cm[0], c.rd_cm[0], c.rdd_cm[0], L.cm[0]);
    point_motion<1>(data, c, c.r_cm[1], c.rd_cm[1], c.rdd_cm[1], L.cm[1]);
    point_motion<2>(data, c, c.r_cm[2], c.rd_cm[2], c.rdd_cm[2], L.cm[2]);
    point_motion<2>(data, c, c.r_joint[3], c.rd_joint[3], c.rdd_joint[3], L.toe);
    for (int i = 0; i < 4; ++i) {
      L.r_joint[i] = data.q.head<2>() + c.r_joint[i];
      L.v_joint[i] = data.qd.head<2>() + c.rd_joint[i];
    }
  }
}

Matrix26 mmJdot_v(const LegData& leg, const PointMotion& point, int link) {
  Matrix26 Jdot = Matrix26::Zero();
  Jdot.col(2) = z_cross(point.v - leg.v_joint[0]);
  for (int i = 0; i <= link; ++i) Jdot.col(3 + i) = z_cross(point.v - leg.v_joint[i]);
  return Jdot;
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
