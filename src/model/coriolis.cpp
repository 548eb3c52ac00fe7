// C_T, a factorization of the Coriolis and centrifugal terms with Ḣ_T − 2 C_T skew.
// The printed definition under (41) is garbled (docs/CONVENTIONS.md); we use, per body,
//   leg link i:  m_i mmJ_vᵢᵀ mmJ̇_vᵢ      (mmJ_ω is constant in the plane, so no rotational term)
//   torso:       C_q of (16)             (skew property (17))
// For K_i = ½ m_i |mmJ_vᵢ q̇|², Lagrange gives d/dt ∂K/∂q̇ − ∂K/∂q = m Jᵀ J q̈ + m Jᵀ J̇ q̇, and
// Ḣ − 2C = m (J̇ᵀ J − Jᵀ J̇) is skew; the sum over bodies keeps both properties.
// The simulator needs only the vector C_T q̇ = Ḣ_T q̇ − ∂K/∂q, the same for any such C_T: from
// the bodies' accelerations at q̈ = 0 (the chain's J̇q̇, kinematics.cpp),
//   C_T q̇ = Σ_i m_i mmJ_vᵢᵀ (mmJ̇_vᵢ q̇) + C_q q̇_t,   C_q q̇_t = (−m_v ψ̇² R r_c/v, 0)
// (the torso's CoM accelerates by −ψ̇² R r_c/v at q̈ = 0, and its J_ω is constant). The matrix
// C_T itself (coriolis_matrix) is for the identity checks: with mmJ̇_v = [0 | J̇_ψ | (R J_v)˙]
// (33), J̇_ψ also the hip column of (R J_v)˙, a leg's block C_p = Σ m_i mmJ_vᵢᵀ mmJ̇_vᵢ on q_pj is
//   C_p = [[0, S col 0, S], [0, C_fb(0, 0), C_fb row 0], [0, C_fb col 0, C_fb]],
//   S = Σ m_i (R J_v,i)˙,   C_fb = Σ m_i (R J_v,i)ᵀ (R J_v,i)˙   (link i: i+1 nonzero columns).
#include <Eigen/Core>

#include "model/kinematics.hpp"
#include "model/terms.hpp"
#include "model/torso.hpp"

namespace biped9::model {
namespace {

// Link i's share of C_fb and S.
template <int i>
void add_link(double mass, const PointMotion& cm, const Matrix26& mmJdot, Matrix3& C_fb,
              Matrix23& S) {
  const auto RJv = cm.mmJ_v.middleCols<i + 1>(3);
  const auto RJv_dot = mmJdot.middleCols<i + 1>(3);
  S.leftCols<i + 1>() += mass * RJv_dot;
  C_fb.topLeftCorner<i + 1, i + 1>().noalias() += mass * RJv.transpose() * RJv_dot;
}

}  // namespace

void compute_coriolis(const Robot& robot, Data& data) {
  const double psid = data.qd(2);
  VectorQ& b = data.C_qd;
  b.head<2>() = -(robot.torso.mass * psid * psid) * (data.R0v * robot.torso.r_cv);
  b(2) = 0.0;
  for (int j = 0; j < kNlegs; ++j) {
    std::array<Vector2, kNlinks> f;
    for (int k = 0; k < kNlinks; ++k) f[k] = robot.legs[j][k].mass * data.leg[j].cm[k].Jdot_qd;
    const Eigen::Matrix<double, 6, 1> b_p = cm_forces_on_q(data.leg[j], f);
    b.head<3>() += b_p.head<3>();
    b.segment<3>(leg_offset(j)) = b_p.tail<3>();
  }
}

MatrixQ coriolis_matrix(const Robot& robot, const Data& data) {
  static_assert(kNlinks == 3);
  MatrixQ C;
  C.topLeftCorner<3, 3>() = C_q(robot.torso, data.R0v, data.qd.head<3>());
  C.block<3, 3>(3, 6).setZero();
  C.block<3, 3>(6, 3).setZero();
  for (int j = 0; j < kNlegs; ++j) {
    const std::array<Link, kNlinks>& links = robot.legs[j];
    const LegData& leg = data.leg[j];
    Matrix3 C_fb = Matrix3::Zero();
    Matrix23 S = Matrix23::Zero();
    add_link<0>(links[0].mass, leg.cm[0], mmJdot_v(leg, leg.cm[0], 0), C_fb, S);
    add_link<1>(links[1].mass, leg.cm[1], mmJdot_v(leg, leg.cm[1], 1), C_fb, S);
    add_link<2>(links[2].mass, leg.cm[2], mmJdot_v(leg, leg.cm[2], 2), C_fb, S);

    // C_p into C_T, as H_T's blocks (40).
    const int o = leg_offset(j);
    C.block<2, 1>(0, 2) += S.col(0);
    C(2, 2) += C_fb(0, 0);
    C.block<2, 3>(0, o) = S;
    C.block<1, 3>(2, o) = C_fb.row(0);
    C.block<3, 2>(o, 0).setZero();
    C.block<3, 1>(o, 2) = C_fb.col(0);
    C.block<3, 3>(o, o) = C_fb;
  }
  return C;
}

}  // namespace biped9::model
