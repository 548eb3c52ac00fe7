// C_T, a factorization of the Coriolis and centrifugal terms with Ḣ_T − 2 C_T skew.
// The printed definition under (41) is garbled (MODEL.md); we use, per body,
//   leg link i:  m_i mmJ_vᵢᵀ mmJ̇_vᵢ      (mmJ_ω is constant in the plane, so no rotational term)
//   torso:       C_q of (16)             (skew property (17))
// For K_i = ½ m_i |mmJ_vᵢ q̇|², Lagrange gives d/dt ∂K/∂q̇ − ∂K/∂q = m Jᵀ J q̈ + m Jᵀ J̇ q̇, and
// Ḣ − 2C = m (J̇ᵀ J − Jᵀ J̇) is skew; the sum over bodies keeps both properties.
#include <Eigen/Core>

#include "model/terms.hpp"
#include "model/torso.hpp"

namespace biped9::model {

using Matrix6 = Eigen::Matrix<double, 6, 6>;

void compute_coriolis(const Robot& robot, Data& data) {
  MatrixQ& C = data.C;
  C.setZero();
  C.topLeftCorner<3, 3>() = C_q(robot.torso, data.q(2), data.qd.head<3>());
  for (int j = 0; j < kNlegs; ++j) {
    Matrix6 C_p = Matrix6::Zero();
    for (int k = 0; k < kNlinks; ++k) {
      const PointMotion& cm = data.leg[j].cm[k];
      C_p.noalias() += robot.legs[j][k].mass * cm.mmJ_v.transpose() * cm.mmJdot_v;
    }
    const int o = leg_offset(j);
    C.topLeftCorner<3, 3>() += C_p.topLeftCorner<3, 3>();
    C.block<3, 3>(0, o) = C_p.topRightCorner<3, 3>();
    C.block<3, 3>(o, 0) = C_p.bottomLeftCorner<3, 3>();
    C.block<3, 3>(o, o) = C_p.bottomRightCorner<3, 3>();
  }
  data.C_qd.noalias() = C * data.qd;
}

}  // namespace biped9::model
