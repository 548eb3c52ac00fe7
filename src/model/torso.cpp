// Paper Sec. II. Planar Kirchhoff equations (4)–(5) for K = ½ νᵀ M_v ν (6):
//   p = ∂K/∂v = m_v (v + ω ẑ×r),   L = ∂K/∂ω = m_v r×v + I_v ω,   I_v = I_cm + m_v |r|²
//   ṗ + ω ẑ×p = f,                 L̇ + v×p = n
// With C_v(ν) = [[0, 0, −p_y], [0, 0, p_x], [p_y, −p_x, 0]] this is M_v ν̇ + C_v ν = (f, n)
// (13), and C_v is skew (15). Expanded, C_v ν = (m ω ẑ×v − m ω² r, m ω v·r): the printed (10)
// has +m ω² r, a sign slip (the CoM of a spinning body needs a force towards the axis).
// Gravity (12), general form (docs/CONVENTIONS.md "Readings of the paper"): the wrench of m_v g⃗ at
// r_c/v, g_v = −(m Rᵀg⃗, r×m Rᵀg⃗).
// Lagrange (16): substitute ν = J_v q̇_t, ν̇ = J_v q̈_t + J̇_v q̇_t, premultiply by J_vᵀ:
//   M_q = J_vᵀ M_v J_v,   C_q = J_vᵀ (M_v J̇_v + C_v J_v),   g_q = J_vᵀ g_v,
// worked out in closed form in torso.hpp (inline there, as the per-state stages use them).
#include "model/torso.hpp"

#include <cmath>

#include <Eigen/Cholesky>

namespace biped9::model {

Matrix3 J_v(double psi) {
  Matrix3 j = Matrix3::Identity();
  j.topLeftCorner<2, 2>() = R(psi).transpose();
  return j;
}

Matrix3 Jdot_v(double psi, double psid) {
  const double c = std::cos(psi), s = std::sin(psi);
  Matrix3 j = Matrix3::Zero();
  j(0, 0) = -s * psid;
  j(0, 1) = c * psid;
  j(1, 0) = -c * psid;
  j(1, 1) = -s * psid;
  return j;
}

Matrix3 C_v(const Torso& torso, const Vector3& nu) {
  const double m = torso.mass, w = nu.z();
  const Vector2& r = torso.r_cv;
  const double p_x = m * (nu.x() - w * r.y());
  const double p_y = m * (nu.y() + w * r.x());
  Matrix3 C;
  C << 0, 0, -p_y,  //
      0, 0, p_x,    //
      p_y, -p_x, 0;
  return C;
}

Vector3 g_v(const Torso& torso, double gravity, double psi) {
  const Vector2 f = R(psi).transpose() * Vector2(0.0, -torso.mass * gravity);
  const Vector2& r = torso.r_cv;
  return -Vector3(f.x(), f.y(), r.x() * f.y() - r.y() * f.x());
}

Vector3 kirchhoff_nudot(const Torso& torso, double gravity, double psi, const Vector3& nu,
                        const Vector3& F) {
  const Vector3 rhs = F - C_v(torso, nu) * nu - g_v(torso, gravity, psi);
  return M_v(torso).llt().solve(rhs);
}

Matrix3 M_q(const Torso& torso, double psi) {
  return M_q(torso, R(psi));
}

Matrix3 C_q(const Torso& torso, double psi, const Vector3& qd_t) {
  return C_q(torso, R(psi), qd_t);
}

Vector3 g_q(const Torso& torso, double gravity, double psi) {
  return g_q(torso, gravity, R(psi));
}

Vector3 lagrange_qdd(const Torso& torso, double gravity, const Vector3& q_t, const Vector3& qd_t,
                     const Vector3& F) {
  const double psi = q_t.z();
  const Vector3 tau_q = J_v(psi).transpose() * F;
  const Vector3 rhs = tau_q - C_q(torso, psi, qd_t) * qd_t - g_q(torso, gravity, psi);
  return M_q(torso, psi).llt().solve(rhs);
}

}  // namespace biped9::model
