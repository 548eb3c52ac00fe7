// The solvers on (49): static single support against statics, constrained forward dynamics
// against inverse dynamics, and the KKT solution against the equations it solves and against a
// dense solve of the whole KKT system.
#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <vector>

#include <Eigen/LU>

#include "model/dynamics.hpp"
#include "model/energy.hpp"
#include "support/finite_diff.hpp"
#include "support/random_state.hpp"
#include "terms_fixture.hpp"

namespace biped9::model {
namespace {

using test::rel_error;
using test::robot;
using test::terms_at;

// Standing on leg 1 (straight, foot flat) with leg 2 lifted: the toe carries the weight and the
// centre of pressure p_x = toe_x + n / f_y lies under the CoM.
TEST(Dynamics, StaticSingleSupportCarriesTheWeightUnderTheCoM) {
  VectorQ q;
  q << 0.0, 1.16, 0.0, 0.0, 0.0, 0.0, 0.3, -0.6, 0.3;
  const Data d = terms_at(q, VectorQ::Zero());
  const SingleSupportWrench w = inverse_dynamics_single(d, 0, VectorQ::Zero());
  EXPECT_NEAR(w.F_c(0), 0.0, 1e-12);
  EXPECT_NEAR(w.F_c(1), 882.9, 1e-10);
  const double cop = d.leg[0].toe.p.x() + w.F_c(2) / w.F_c(1);
  EXPECT_NEAR(cop, compute_energetics(robot(), d).com.x(), 1e-13);
  EXPECT_GT(cop, d.leg[0].r_joint[2].x());  // on the foot, between heel and toe
  EXPECT_LT(cop, d.leg[0].toe.p.x());
}

class ContactSets : public ::testing::TestWithParam<Contacts> {};

TEST_P(ContactSets, KKTSolutionSatisfiesTheEquationsOfMotionAndConstraints) {
  const Contacts contacts = GetParam();
  std::mt19937 rng(9);
  for (int i = 0; i < 50; ++i) {
    const test::State s = test::random_state(rng);
    const Data d = terms_at(s.q, s.qd);
    const VectorQ tau = test::random_actuation(rng);
    const ContactDynamics fd = forward_dynamics_contact(d, tau, contacts);
    const VectorQ lhs = d.H * fd.qdd + d.C_qd + d.g;
    EXPECT_LT(rel_error(lhs, tau + d.Jc.transpose() * fd.F_c), 1e-10);
    for (int j = 0; j < kNlegs; ++j) {
      const auto rows = d.Jc.middleRows<3>(3 * j) * fd.qdd + d.Jcdot_qd.segment<3>(3 * j);
      if (contacts.held(j)) {
        EXPECT_LT(rows.cwiseAbs().maxCoeff(), 1e-9 * std::max(1.0, fd.qdd.cwiseAbs().maxCoeff()));
      } else {
        EXPECT_EQ((fd.F_c.segment<3>(3 * j).cwiseAbs().maxCoeff()), 0.0);
      }
    }
    if (contacts.count() == 0) {
      EXPECT_LT(rel_error(fd.qdd, forward_dynamics_flight(d, tau)), 1e-14);
    }

    // Single support: inverse dynamics of that q̈ returns the torques and the wrench.
    if (contacts.count() == 1) {
      const int leg = contacts.foot1 ? 0 : 1;
      const SingleSupportWrench id = inverse_dynamics_single(d, leg, fd.qdd);
      EXPECT_LT(rel_error(id.tau_m, tau.tail<6>()), 1e-9);
      EXPECT_LT(rel_error(id.F_c, fd.F_c.segment<3>(3 * leg)), 1e-9);
    }
  }
}

// Against the whole KKT system of (49) by Eigen's full-pivot LU: the null-space solve of single
// support and the Schur complement of double support.
TEST_P(ContactSets, MatchesTheDenseKKTSolve) {
  const Contacts contacts = GetParam();
  std::mt19937 rng(11);
  double worst = 0;
  for (int i = 0; i < 50; ++i) {
    const test::State s = test::random_state(rng);
    const Data d = terms_at(s.q, s.qd);
    const VectorQ tau = test::random_actuation(rng);
    const int n = kNq + kNc;
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n, n);
    Eigen::VectorXd b = Eigen::VectorXd::Zero(n);
    K.topLeftCorner<kNq, kNq>() = d.H;
    b.head<kNq>() = tau - d.C_qd - d.g;
    for (int j = 0; j < kNlegs; ++j) {
      const int r = kNq + 3 * j;
      if (!contacts.held(j)) {  // F_j = 0
        K.block<3, 3>(r, r).setIdentity();
        continue;
      }
      K.block<kNq, 3>(0, r) = -d.Jc.middleRows<3>(3 * j).transpose();
      K.block<3, kNq>(r, 0) = d.Jc.middleRows<3>(3 * j);
      b.segment<3>(r) = -d.Jcdot_qd.segment<3>(3 * j);
    }
    const Eigen::VectorXd x = K.fullPivLu().solve(b);
    const ContactDynamics fd = forward_dynamics_contact(d, tau, contacts);
    const double cond = K.norm() * K.inverse().norm();
    worst = std::max(worst, rel_error(fd.qdd, x.head<kNq>()) / cond);
    if (contacts.count() > 0) worst = std::max(worst, rel_error(fd.F_c, x.tail<kNc>()) / cond);
  }
  EXPECT_LT(worst, std::numeric_limits<double>::epsilon());  // 0.06 ε measured, per cond(KKT)
}

// Against Eigen's general inverse, on the 3×3 blocks the solvers invert: each leg's H_fb and
// the random SPD matrices M Mᵀ + I/10.
TEST(InverseSymmetric3x3, MatchesTheGeneralInverseAndIsSymmetric) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Eigen::Matrix3d> blocks;
  for (int n = 0; n < 50; ++n) {
    const test::State x = test::random_state(rng);
    const Data d = terms_at(x.q, x.qd);
    for (int j = 0; j < kNlegs; ++j)
      blocks.push_back(d.H.block<3, 3>(leg_offset(j), leg_offset(j)));
    const Eigen::Matrix3d M = Eigen::Matrix3d::NullaryExpr([&] { return u(rng); });
    blocks.push_back(M * M.transpose() + 0.1 * Eigen::Matrix3d::Identity());
  }
  double worst = 0;
  for (const Eigen::Matrix3d& A : blocks) {
    const Eigen::Matrix3d A_inv = inverse_symmetric_3x3(A);
    EXPECT_EQ(A_inv, A_inv.transpose());
    const Eigen::Matrix3d general = A.inverse();
    const double cond = A.norm() * general.norm();
    worst = std::max(worst, (A_inv - general).norm() / (general.norm() * cond));
  }
  EXPECT_LT(worst, std::numeric_limits<double>::epsilon());  // 0.3 ε measured
}

INSTANTIATE_TEST_SUITE_P(Phases, ContactSets,
                         ::testing::Values(Contacts{false, false}, Contacts{true, false},
                                           Contacts{false, true}, Contacts{true, true}));

}  // namespace
}  // namespace biped9::model
