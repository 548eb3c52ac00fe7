// g_T, paper (42)–(43): g_T = ∂V/∂q with V = Σ m_i g y_cm,i, i.e. g_T = −Σ m_i J̄_vcmᵢᵀ g⃗ with
// g⃗ = (0, −g). The torso contributes its Lagrange g_q of (16); leg link i adds
// m_i g (row y of mmJ_vᵢ) on the columns q_pj = (q_t, q_mj).
#include "model/terms.hpp"
#include "model/torso.hpp"

namespace biped9::model {

void compute_gravity(const Robot& robot, Data& data) {
  Vector3 g_t = g_q(robot.torso, robot.gravity, data.R0v);
  for (int j = 0; j < kNlegs; ++j) {
    Eigen::Matrix<double, 1, 6> g_p = Eigen::Matrix<double, 1, 6>::Zero();
    for (int k = 0; k < kNlinks; ++k)
      g_p += (robot.legs[j][k].mass * robot.gravity) * data.leg[j].cm[k].mmJ_v.row(1);
    g_t += g_p.head<3>().transpose();
    data.g.segment<3>(leg_offset(j)) = g_p.tail<3>();
  }
  data.g.head<3>() = g_t;
}

}  // namespace biped9::model
