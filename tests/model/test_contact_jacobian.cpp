// J_c (48) = ∂(toe x, toe y, foot angle)/∂q per leg, and J̇_c q̇ = (d/dt J_c) q̇.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>

#include <Eigen/LU>

#include "model/dynamics.hpp"
#include "support/finite_diff.hpp"
#include "support/random_state.hpp"
#include "terms_fixture.hpp"

namespace biped9::model {
namespace {

using test::terms_at;

VectorC toe_poses(const VectorQ& q) {
  const Data d = terms_at(q, VectorQ::Zero());
  VectorC out;
  for (int j = 0; j < kNlegs; ++j) out.segment<3>(3 * j) << d.leg[j].toe.p, d.leg[j].theta[2];
  return out;
}

TEST(ContactJacobian, IsTheDerivativeOfTheToePoses) {
  std::mt19937 rng(8);
  for (int i = 0; i < 50; ++i) {
    const test::State s = test::random_state(rng);
    const Data d = terms_at(s.q, s.qd);
    EXPECT_LT(test::rel_error(d.Jc, test::jacobian(toe_poses, s.q)), 1e-9);

    const auto Jc = [&](const VectorQ& q) { return terms_at(q, s.qd).Jc.reshaped().eval(); };
    const MatrixC Jcdot = test::central_difference(Jc, s.q, s.qd).reshaped(kNc, kNq);
    EXPECT_LT(test::rel_error(d.Jcdot_qd, Jcdot * s.qd), 1e-8);
  }
}

// solve_leg_block (Cramer's rule on the toe's rows after the foot's row) against Eigen's
// fully pivoted LU: their difference within cond(J_mj) ε of the solution.
TEST(ContactJacobian, LegBlockSolveAgreesWithPivotedLu) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double worst = 0.0;
  for (int i = 0; i < 200; ++i) {
    const test::State s = test::random_state(rng);
    const Data d = terms_at(s.q, s.qd);
    for (int j = 0; j < kNlegs; ++j) {
      const Eigen::Matrix3d J_m = d.Jc.block<3, 3>(3 * j, leg_offset(j));
      const Vector3 b(u(rng), u(rng), u(rng));
      const Vector3 x = solve_leg_block(J_m, b), x_lu = J_m.fullPivLu().solve(b);
      const double cond = J_m.norm() * J_m.inverse().norm();
      const double eps = std::numeric_limits<double>::epsilon();
      worst = std::max(worst, (x - x_lu).norm() / (cond * eps * x_lu.norm()));
    }
  }
  EXPECT_LT(worst, 1.0);  // 0.30 here
}

}  // namespace
}  // namespace biped9::model
