// H_T, paper (35)–(40). Per leg j, over its links i (CoM Jacobians mmJ_v, mmJ_ω):
//   N_p(q_pj) = Σ_i m_i mmJ_vᵢᵀ mmJ_vᵢ + I_i mmJ_ωᵢᵀ mmJ_ωᵢ = [[H_v, H_A], [H_Aᵀ, H_fb]]  (37)–(38)
// (in the plane R I_i Rᵀ = I_i, a scalar), and the torso adds its Lagrange M_q (16):
//   H_T = [[M_q + H_v1 + H_v2, H_A1, H_A2], [H_A1ᵀ, H_fb1, 0], [H_A2ᵀ, 0, H_fb2]]         (40)
// With mmJ_v = [I₂ | J_ψ | R J_v] (33), where J_ψ is also R J_v's hip column (ψ_v and q_j1 both
// turn the leg about the hip), and mmJ_ω = (0, 0, 1 | 1 … 1 (i+1), 0 …) (34), the blocks are
//   H_fb = Σ m_i (R J_v,i)ᵀ (R J_v,i) + I_i ω_iᵀ ω_i    (link i: its leading (i+1)×(i+1) block)
//   H_A = [[Σ m_i R J_v,i], [row 0 of H_fb]],   H_v = [[Σ m_i I₂, Σ m_i J_ψ,i], [·ᵀ, H_fb(0, 0)]].
#include <Eigen/Core>

#include "model/terms.hpp"
#include "model/torso.hpp"

namespace biped9::model {
namespace {

// Link i's share of H_fb and of Σ m R J_v: its R J_v has i+1 nonzero columns. The foot (i = 2)
// fills both whole, the thigh and shank add on their leading blocks.
template <int i>
void add_link(const Link& link, const PointMotion& cm, Matrix3& H_fb, Matrix23& m_RJv) {
  const auto RJv = cm.mmJ_v.middleCols<i + 1>(3);
  // m RJvᵀ RJv as the outer products of its two rows: as dot products, gcc stored the sums one
  // by one and loaded them in pairs, a store-forwarding stall (12 % of BM_SimStep against 8 %).
  const Eigen::Matrix<double, i + 1, 1> x = RJv.row(0).transpose(), y = RJv.row(1).transpose();
  const Eigen::Matrix<double, i + 1, 1> m_x = link.mass * x, m_y = link.mass * y;
  if constexpr (i == 2) {
    m_RJv.noalias() = link.mass * RJv;
    H_fb.noalias() = m_x * x.transpose() + m_y * y.transpose();
  } else {
    m_RJv.leftCols<i + 1>() += link.mass * RJv;
    H_fb.topLeftCorner<i + 1, i + 1>().noalias() += m_x * x.transpose() + m_y * y.transpose();
  }
  H_fb.topLeftCorner<i + 1, i + 1>().array() += link.inertia;
}

}  // namespace

void compute_mass_matrix(const Robot& robot, Data& data) {
  static_assert(kNlinks == 3);
  MatrixQ& H = data.H;
  H.topLeftCorner<3, 3>() = M_q(robot.torso, data.R0v);
  H.block<3, 3>(3, 6).setZero();  // the legs do not couple (40)
  H.block<3, 3>(6, 3).setZero();
  for (int j = 0; j < kNlegs; ++j) {
    const std::array<Link, kNlinks>& links = robot.legs[j];
    const std::array<PointMotion, kNlinks>& cm = data.leg[j].cm;
    Matrix3 H_fb;
    Matrix23 m_RJv;
    add_link<2>(links[2], cm[2], H_fb, m_RJv);
    add_link<1>(links[1], cm[1], H_fb, m_RJv);
    add_link<0>(links[0], cm[0], H_fb, m_RJv);
    const double mass = links[0].mass + links[1].mass + links[2].mass;

    // (38) into (40).
    const int o = leg_offset(j);
    H.topLeftCorner<2, 2>().diagonal().array() += mass;
    H.block<2, 1>(0, 2) += m_RJv.col(0);
    H.block<1, 2>(2, 0) += m_RJv.col(0).transpose();
    H(2, 2) += H_fb(0, 0);
    H.block<2, 3>(0, o) = m_RJv;
    H.block<1, 3>(2, o) = H_fb.row(0);
    H.block<3, 2>(o, 0) = m_RJv.transpose();
    H.block<3, 1>(o, 2) = H_fb.col(0);
    H.block<3, 3>(o, o) = H_fb;
  }
}

}  // namespace biped9::model
