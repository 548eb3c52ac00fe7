// Kinematics (18)–(34): the standing pose (docs/CONVENTIONS.md "Leg geometry"), the fixed-base
// Jacobians (23) and the mobile-manipulator Jacobians (33) of every link CoM and toe against
// central differences.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "model/kinematics.hpp"
#include "support/finite_diff.hpp"
#include "support/random_state.hpp"

namespace biped9::model {
namespace {

using test::central_difference;
using test::jacobian;
using test::rel_error;

const Robot kRobot = Robot::table2();

Data kinematics_at(const VectorQ& q, const VectorQ& qd = VectorQ::Zero()) {
  Data d;
  d.q = q;
  d.qd = qd;
  forward_kinematics(kRobot, d);
  return d;
}

TEST(Kinematics, StandingPoseHasFlatFeetAndHipAt116) {
  VectorQ q = VectorQ::Zero();
  q(0) = 0.4;
  q(1) = 1.16;
  const Data d = kinematics_at(q);
  for (int j = 0; j < kNlegs; ++j) {
    const LegData& L = d.leg[j];
    EXPECT_NEAR(L.r_joint[1].x(), 0.4, 1e-15);  // knee below the hip
    EXPECT_NEAR(L.r_joint[1].y(), 0.58, 1e-15);
    EXPECT_NEAR(L.r_joint[2].y(), 0.0, 1e-15);  // ankle (heel) on the ground
    EXPECT_NEAR(L.toe.p.x(), 0.7, 1e-15);       // toe 0.30 m ahead
    EXPECT_NEAR(L.toe.p.y(), 0.0, 1e-15);
    EXPECT_NEAR(L.cm[2].p.x(), 0.55, 1e-15);  // foot CoM at its midpoint
  }
  EXPECT_NEAR(d.torso_cm.y(), 1.16 + 0.21, 1e-15);
}

TEST(Kinematics, FlexedKneeSwingsTheShankBack) {
  VectorQ q = VectorQ::Zero();
  q(4) = -0.5;  // q2 < 0
  const Data d = kinematics_at(q);
  EXPECT_LT(d.leg[0].r_joint[2].x(), d.leg[0].r_joint[1].x());
}

// Every point of every leg: position by (20), velocity = mmJ_v q̇_p, mmJ_v = ∂p/∂q_p,
// mmJ̇_v = d/dt(mmJ_v) and the chain's J̇q̇ = mmJ̇_v q̇, the fixed-base J_v = ∂r/∂q_m (23) with its
// J̇_v q̇_m, and (34)'s J_x, J_y.
TEST(Kinematics, JacobiansMatchCentralDifferences) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    const test::State s = test::random_state(rng);
    const Data d = kinematics_at(s.q, s.qd);
    for (int j = 0; j < kNlegs; ++j) {
      const int o = leg_offset(j);
      const auto q_p = [&](const VectorQ& q) {
        Eigen::Matrix<double, 6, 1> x;
        x << q.head<3>(), q.segment<3>(o);
        return x;
      };
      for (int point = 0; point < 4; ++point) {
        const auto motion = [&](const Data& dd) -> const PointMotion& {
          return point < 3 ? dd.leg[j].cm[point] : dd.leg[j].toe;
        };
        const auto p_of_q = [&](const VectorQ& q) { return motion(kinematics_at(q)).p; };
        const Eigen::MatrixXd J_fd = jacobian(p_of_q, s.q);
        Eigen::Matrix<double, 2, 6> J_fd_p;
        J_fd_p << J_fd.leftCols<3>(), J_fd.middleCols<3>(o);
        const PointMotion& pm = motion(d);
        EXPECT_LT(rel_error(pm.mmJ_v, J_fd_p), 1e-9);
        EXPECT_LT(rel_error(pm.v, pm.mmJ_v * q_p(s.qd)), 1e-14);
        EXPECT_LT(J_fd.middleCols<3>(leg_offset(1 - j)).cwiseAbs().maxCoeff(), 1e-9);

        const auto J_of_q = [&](const VectorQ& q) {
          return motion(kinematics_at(q, s.qd)).mmJ_v.reshaped().eval();
        };
        const Eigen::Matrix<double, 2, 6> Jdot =
            central_difference(J_of_q, s.q, s.qd).reshaped(2, 6);
        const Eigen::Matrix<double, 2, 6> Jdot_v = mmJdot_v(d.leg[j], pm, std::min(point, 2));
        EXPECT_LT(rel_error(Jdot_v, Jdot), 1e-8);
        EXPECT_LT(rel_error(pm.Jdot_qd, Jdot_v * q_p(s.qd)), 1e-14);

        // (34): J_x = −(y cos ψ + x sin ψ), J_y = x cos ψ − y sin ψ, with (x, y) in Σ_v.
        const LegFixedBase fb = leg_fixed_base(kRobot, j, s.q.segment<3>(o), s.qd.segment<3>(o));
        const Vector2 r_v = point < 3 ? fb.chain_v.r_cm[point] : fb.chain_v.r_joint[3];
        const double c = std::cos(s.q(2)), sn = std::sin(s.q(2));
        EXPECT_NEAR(pm.mmJ_v(0, 2), -(r_v.y() * c + r_v.x() * sn), 1e-14);
        EXPECT_NEAR(pm.mmJ_v(1, 2), r_v.x() * c - r_v.y() * sn, 1e-14);
      }
      // (23) in Σ_v.
      const Vector3 q_m = s.q.segment<3>(o);
      const LegFixedBase fb = leg_fixed_base(kRobot, j, q_m, s.qd.segment<3>(o));
      const auto toe_v = [&](const Vector3& x) {
        return leg_fixed_base(kRobot, j, x, Vector3::Zero()).chain_v.r_joint[3];
      };
      EXPECT_LT(rel_error(fb.Jv_toe, jacobian(toe_v, q_m)), 1e-9);
      EXPECT_LT(rel_error(fb.chain_v.rdd_joint[3], fb.Jvdot_toe * s.qd.segment<3>(o)), 1e-14);
      for (int k = 0; k < kNlinks; ++k) {
        const auto cm_v = [&](const Vector3& x) {
          return leg_fixed_base(kRobot, j, x, Vector3::Zero()).chain_v.r_cm[k];
        };
        EXPECT_LT(rel_error(fb.Jv_cm[k], jacobian(cm_v, q_m)), 1e-9);
        EXPECT_LT(rel_error(fb.chain_v.rdd_cm[k], fb.Jvdot_cm[k] * s.qd.segment<3>(o)), 1e-14);
      }
    }
  }
}

}  // namespace
}  // namespace biped9::model
