// C_T, a factorization of the Coriolis and centrifugal terms with Ḣ_T − 2 C_T skew.
// The printed definition under (41) is garbled (docs/CONVENTIONS.md); we use, per body,
//   leg link i:  m_i mmJ_vᵢᵀ mmJ̇_vᵢ      (mmJ_ω is constant in the plane, so no rotational term)
//   torso:       C_q of (16)             (skew property (17))
// For K_i = ½ m_i |mmJ_vᵢ q̇|², Lagrange gives d/dt ∂K/∂q̇ − ∂K/∂q = m Jᵀ J q̈ + m Jᵀ J̇ q̇, and
// Ḣ − 2C = m (J̇ᵀ J − Jᵀ J̇) is skew; the sum over bodies keeps both properties.
// With mmJ_v = [I₂ | J_ψ | R J_v], mmJ̇_v = [0 | J̇_ψ | (R J_v)˙] (33), J_ψ and J̇_ψ also the hip
// columns of R J_v and (R J_v)˙, a leg's block C_p = Σ m_i mmJ_vᵢᵀ mmJ̇_vᵢ on q_pj is
//   C_p = [[0, S col 0, S], [0, C_fb(0, 0), C_fb row 0], [0, C_fb col 0, C_fb]],
//   S = Σ m_i (R J_v,i)˙,   C_fb = Σ m_i (R J_v,i)ᵀ (R J_v,i)˙   (link i: i+1 nonzero columns).
#include <Eigen/Core>

#include "model/terms.hpp"
#include "model/torso.hpp"

namespace biped9::model {
namespace {

// Link i's share of C_fb and S.
template <int i>
void add_link(double mass, const PointMotion& cm, Matrix3& C_fb, Matrix23& S) {
  const auto RJv = cm.mmJ_v.middleCols<i + 1>(3);
  const auto RJv_dot = cm.mmJdot_v.middleCols<i + 1>(3);
  S.leftCols<i + 1>() += mass * RJv_dot;
  C_fb.topLeftCorner<i + 1, i + 1>().noalias() += mass * RJv.transpose() * RJv_dot;
}

// C_T q̇ over C_T's nonzero blocks: the legs do not couple, so
//   (C q̇)_t = C_t· q̇,   (C q̇)_j = C_jt q̇_t + C_jj q̇_j.
VectorQ legs_uncoupled_times(const MatrixQ& C, const VectorQ& qd) {
  VectorQ y;
  y.head<3>().noalias() = C.topRows<3>() * qd;
  for (int j = 0; j < kNlegs; ++j) {
    const int o = leg_offset(j);
    y.segment<3>(o).noalias() = C.block<3, 3>(o, 0) * qd.head<3>();
    y.segment<3>(o).noalias() += C.block<3, 3>(o, o) * qd.segment<3>(o);
  }
  return y;
}

}  // namespace

void compute_coriolis(const Robot& robot, Data& data) {
  static_assert(kNlinks == 3);
  MatrixQ& C = data.C;
  C.topLeftCorner<3, 3>() = C_q(robot.torso, data.R0v, data.qd.head<3>());
  C.block<3, 3>(3, 6).setZero();
  C.block<3, 3>(6, 3).setZero();
  for (int j = 0; j < kNlegs; ++j) {
    const std::array<Link, kNlinks>& links = robot.legs[j];
    const std::array<PointMotion, kNlinks>& cm = data.leg[j].cm;
    Matrix3 C_fb = Matrix3::Zero();
    Matrix23 S = Matrix23::Zero();
    add_link<0>(links[0].mass, cm[0], C_fb, S);
    add_link<1>(links[1].mass, cm[1], C_fb, S);
    add_link<2>(links[2].mass, cm[2], C_fb, S);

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
  data.C_qd = legs_uncoupled_times(C, data.qd);
}

}  // namespace biped9::model
