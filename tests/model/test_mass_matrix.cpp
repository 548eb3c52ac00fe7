// H_T (40): symmetric, positive definite, ½ q̇ᵀ H_T q̇ = the kinetic energy summed body by body
// from finite-differenced CoM positions and angles, and the block structure of (38)–(40).
#include <gtest/gtest.h>

#include <random>

#include <Eigen/Eigenvalues>

#include "model/energy.hpp"
#include "support/finite_diff.hpp"
#include "support/random_state.hpp"
#include "terms_fixture.hpp"

namespace biped9::model {
namespace {

using test::robot;
using test::terms_at;

TEST(MassMatrix, SymmetricPositiveDefinite) {
  std::mt19937 rng(1);
  for (int i = 0; i < 100; ++i) {
    const test::State s = test::random_state(rng);
    const MatrixQ H = terms_at(s.q, s.qd).H;
    EXPECT_LE((H - H.transpose()).cwiseAbs().maxCoeff(), 1e-14 * H.cwiseAbs().maxCoeff());
    const Eigen::SelfAdjointEigenSolver<MatrixQ> eig(H);
    EXPECT_GT(eig.eigenvalues().minCoeff(), 1e-4);
  }
}

TEST(MassMatrix, QuadraticFormIsTheKineticEnergyOfTheBodies) {
  std::mt19937 rng(2);
  const double I[7] = {robot().torso.inertia,      robot().legs[0][0].inertia,
                       robot().legs[0][1].inertia, robot().legs[0][2].inertia,
                       robot().legs[1][0].inertia, robot().legs[1][1].inertia,
                       robot().legs[1][2].inertia};
  const double m[7] = {robot().torso.mass,      robot().legs[0][0].mass, robot().legs[0][1].mass,
                       robot().legs[0][2].mass, robot().legs[1][0].mass, robot().legs[1][1].mass,
                       robot().legs[1][2].mass};
  for (int i = 0; i < 50; ++i) {
    const test::State s = test::random_state(rng);
    const Data d = terms_at(s.q, s.qd);
    // Body velocities by central differences of the poses along q̇.
    const auto rates = test::central_difference(test::stacked_poses, s.q, s.qd, 1e-5);
    double K = 0.0;
    for (int b = 0; b < 7; ++b)
      K += 0.5 * (m[b] * rates.segment<2>(3 * b).squaredNorm() +
                  I[b] * rates(3 * b + 2) * rates(3 * b + 2));
    const double K_H = 0.5 * s.qd.dot(d.H * s.qd);
    EXPECT_NEAR(K_H, K, 1e-9 * K);
    EXPECT_NEAR(K_H, compute_energetics(robot(), d).kinetic, 1e-13 * K);
  }
}

// H_fb depends on q_m alone; the legs do not couple to each other; H_T ignores (x_v, y_v).
TEST(MassMatrix, BlockStructure40) {
  std::mt19937 rng(3);
  for (int i = 0; i < 20; ++i) {
    const test::State a = test::random_state(rng), b = test::random_state(rng);
    test::State mixed = b;
    mixed.q.tail<6>() = a.q.tail<6>();
    const MatrixQ Ha = terms_at(a.q, a.qd).H, Hm = terms_at(mixed.q, mixed.qd).H;
    EXPECT_EQ((Ha.block<3, 3>(3, 6).cwiseAbs().maxCoeff()), 0.0);
    EXPECT_LT((Ha.bottomRightCorner<6, 6>() - Hm.bottomRightCorner<6, 6>()).cwiseAbs().maxCoeff(),
              1e-14);
    VectorQ shifted = a.q;
    shifted.head<2>() += Vector2(5.0, -3.0);
    EXPECT_LT((terms_at(shifted, a.qd).H - Ha).cwiseAbs().maxCoeff(), 1e-13);
  }
}

}  // namespace
}  // namespace biped9::model
