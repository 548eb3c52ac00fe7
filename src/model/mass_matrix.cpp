// H_T, paper (35)–(40). Per leg j, over its links i (CoM Jacobians mmJ_v, mmJ_ω):
//   N_p(q_pj) = Σ_i m_i mmJ_vᵢᵀ mmJ_vᵢ + I_i mmJ_ωᵢᵀ mmJ_ωᵢ = [[H_v, H_A], [H_Aᵀ, H_fb]]  (37)–(38)
// (in the plane R I_i Rᵀ = I_i, a scalar), and the torso adds its Lagrange M_q (16):
//   H_T = [[M_q + H_v1 + H_v2, H_A1, H_A2], [H_A1ᵀ, H_fb1, 0], [H_A2ᵀ, 0, H_fb2]]         (40)
#include <Eigen/Core>

#include "model/terms.hpp"
#include "model/torso.hpp"

namespace biped9::model {

using Matrix6 = Eigen::Matrix<double, 6, 6>;

void compute_mass_matrix(const Robot& robot, Data& data) {
  MatrixQ& H = data.H;
  H.setZero();
  H.topLeftCorner<3, 3>() = M_q(robot.torso, data.q(2));
  for (int j = 0; j < kNlegs; ++j) {
    Matrix6 N_p = Matrix6::Zero();
    for (int k = 0; k < kNlinks; ++k) {
      const Link& link = robot.legs[j][k];
      const Matrix26& J = data.leg[j].cm[k].mmJ_v;
      N_p.noalias() += link.mass * J.transpose() * J;
      // mmJ_ω = (0, 0, 1 | 1 … 1 (k+1), 0 …): I_i on the block of its ones.
      N_p(2, 2) += link.inertia;
      N_p.block(2, 3, 1, k + 1).array() += link.inertia;
      N_p.block(3, 2, k + 1, 1).array() += link.inertia;
      N_p.block(3, 3, k + 1, k + 1).array() += link.inertia;
    }
    const int o = leg_offset(j);
    H.topLeftCorner<3, 3>() += N_p.topLeftCorner<3, 3>();  // H_v
    H.block<3, 3>(0, o) = N_p.topRightCorner<3, 3>();      // H_A
    H.block<3, 3>(o, 0) = N_p.bottomLeftCorner<3, 3>();    // H_Aᵀ
    H.block<3, 3>(o, o) = N_p.bottomRightCorner<3, 3>();   // H_fb
  }
}

}  // namespace biped9::model
