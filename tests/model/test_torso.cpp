// The torso as a free body: Kirchhoff (13)–(14) against Lagrange (16), properties (15), (17),
// and both against first principles (a free body's CoM falls with g, its spin stays constant).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/LU>

#include "model/torso.hpp"
#include "support/finite_diff.hpp"

namespace biped9::model {
namespace {

using test::central_difference;
using test::rel_error;

class TorsoTest : public ::testing::TestWithParam<Vector2> {
 protected:
  Torso torso = Torso::table1(GetParam());
  double g = 9.81;
  std::mt19937 rng{7};
  std::uniform_real_distribution<double> u{-2.0, 2.0};
  Vector3 random3() { return {u(rng), u(rng), u(rng)}; }
};

TEST_P(TorsoTest, CoriolisIsSkew15) {
  for (int i = 0; i < 20; ++i) {
    const Matrix3 C = C_v(torso, random3());
    EXPECT_EQ((C + C.transpose()).cwiseAbs().maxCoeff(), 0.0);
  }
}

TEST_P(TorsoTest, KirchhoffAndLagrangeGiveTheSameAcceleration) {
  for (int i = 0; i < 50; ++i) {
    const Vector3 q_t = random3(), qd_t = random3(), F = 100.0 * random3();
    const Vector3 nu = J_v(q_t.z()) * qd_t;
    const Vector3 nud = kirchhoff_nudot(torso, g, q_t.z(), nu, F);
    const Vector3 qdd = lagrange_qdd(torso, g, q_t, qd_t, F);
    // ν̇ = J_v q̈ + J̇_v q̇, from (14).
    const Vector3 nud_from_lagrange = J_v(q_t.z()) * qdd + Jdot_v(q_t.z(), qd_t.z()) * qd_t;
    EXPECT_LT(rel_error(nud_from_lagrange, nud), 1e-13);
  }
}

TEST_P(TorsoTest, LagrangeSkewProperty17) {
  for (int i = 0; i < 20; ++i) {
    const Vector3 qd_t = random3();
    const double psi = u(rng);
    const auto M = [&](const Eigen::Matrix<double, 1, 1>& p) {
      return M_q(torso, p(0)).reshaped().eval();
    };
    const Eigen::Matrix<double, 1, 1> p(psi), dp(qd_t.z());
    const Matrix3 Mdot = central_difference(M, p, dp).reshaped(3, 3);
    const Matrix3 Q = 0.5 * Mdot - C_q(torso, psi, qd_t);
    EXPECT_LT((Q + Q.transpose()).cwiseAbs().maxCoeff(), 1e-8);
  }
}

// K = ½ m |ṙ_c|² + ½ I ψ̇², V = m g y_c, written from scratch: M_q is its Hessian in q̇,
// C_q q̇ = Ṁ_q q̇ − ∂K/∂q, and g_q = ∂V/∂q.
TEST_P(TorsoTest, LagrangeTermsFromTheLagrangian) {
  const auto r_c = [&](const Vector3& q) { return (q.head<2>() + R(q.z()) * torso.r_cv).eval(); };
  const auto K = [&](const Vector3& q, const Vector3& qd) {
    const Vector2 Rr = R(q.z()) * torso.r_cv;
    const Vector2 v = qd.head<2>() + qd.z() * Vector2(-Rr.y(), Rr.x());
    return 0.5 * torso.mass * v.squaredNorm() + 0.5 * torso.inertia * qd.z() * qd.z();
  };
  for (int i = 0; i < 20; ++i) {
    const Vector3 q = random3(), qd = random3();
    // K is quadratic in q̇: its Hessian is exact with the polarization identity.
    Matrix3 M;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        M(a, b) = K(q, Vector3::Unit(a) + Vector3::Unit(b)) - K(q, Vector3::Unit(a)) -
                  K(q, Vector3::Unit(b));
    EXPECT_LT(rel_error(M_q(torso, q.z()), M), 1e-13);

    const Vector3 dK_dq = test::gradient([&](const Vector3& x) { return K(x, qd); }, q);
    const Vector3 dV_dq =
        test::gradient([&](const Vector3& x) { return torso.mass * g * r_c(x).y(); }, q);
    const auto Mq = [&](const Vector3& x) { return M_q(torso, x.z()).reshaped().eval(); };
    const Matrix3 Mdot = central_difference(Mq, q, qd).reshaped(3, 3);
    EXPECT_LT(rel_error(C_q(torso, q.z(), qd) * qd, Mdot * qd - dK_dq), 1e-7);
    EXPECT_LT(rel_error(g_q(torso, g, q.z()), dV_dq), 1e-8);
  }
}

TEST_P(TorsoTest, FreeBodyCoMFallsWithGravityAndSpinIsConstant) {
  for (int i = 0; i < 20; ++i) {
    const Vector3 q_t = random3(), nu = random3();
    const Vector3 nud = kirchhoff_nudot(torso, g, q_t.z(), nu, Vector3::Zero());
    const Eigen::Matrix2d Rm = R(q_t.z());
    const Vector2 v = nu.head<2>(), vd = nud.head<2>();
    const double w = nu.z(), wd = nud.z();
    // r̈_v = R (v̇ + ω ẑ×v); r̈_c = r̈_v + ω̇ ẑ×(R r) − ω² R r.
    const Vector2 rdd_v = Rm * (vd + w * Vector2(-v.y(), v.x()));
    const Vector2 Rr = Rm * torso.r_cv;
    const Vector2 a_c = rdd_v + wd * Vector2(-Rr.y(), Rr.x()) - w * w * Rr;
    EXPECT_NEAR(a_c.x(), 0.0, 1e-13);
    EXPECT_NEAR(a_c.y(), -g, 1e-13);
    EXPECT_NEAR(wd, 0.0, 1e-13);
  }
}

// Sec. IV-A: q̇0 = J_v⁻¹ ν0 at ψ = 45° is the paper's (−1.2728, 1.5556, 0.001).
TEST(TorsoPaper, InitialVelocityOfSecIVA) {
  const Vector3 nu0(0.2, 2.0, 0.001);
  const Vector3 qd0 = J_v(M_PI / 4).inverse() * nu0;
  EXPECT_NEAR(qd0(0), -1.2728, 1e-4);
  EXPECT_NEAR(qd0(1), 1.5556, 1e-4);
  EXPECT_DOUBLE_EQ(qd0(2), 0.001);
}

INSTANTIATE_TEST_SUITE_P(RcvAtCoMAndOffset, TorsoTest,
                         ::testing::Values(Vector2(0.0, 0.0), Vector2(0.0, 0.21),
                                           Vector2(0.07, 0.21)));

}  // namespace
}  // namespace biped9::model
