// The whole robot's CoM and centroidal momentum (centroidal.hpp): p_G against the energy's
// body sum, J_G and J̇_G q̇ against central differences of p_G and of J_G q̇ along the motion,
// A_G column by column against the momenta summed body by body (energy.cpp), Ȧ_G q̇ against
// central differences of A_G q̇, and ḣ_G = A_G q̈ + Ȧ_G q̇ against Newton and Euler on the whole
// robot (Σ f + M g⃗, Σ (p_c − p_G) × f + n) along the constrained forward dynamics.
#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "model/centroidal.hpp"
#include "model/dynamics.hpp"
#include "model/energy.hpp"
#include "model/zmp.hpp"
#include "support/finite_diff.hpp"
#include "support/random_state.hpp"
#include "terms_fixture.hpp"

namespace biped9::model {
namespace {

using test::central_difference;
using test::rel_error;
using test::robot;
using test::terms_at;

constexpr double kEps = std::numeric_limits<double>::epsilon();
// Central differences of f at h = 1e-6 (support/finite_diff.hpp): rounding ε |f| / h ≈ 2e-10 |f|
// (times the few ε of f's own sums) and truncation h² |f'''| / 6 ≈ 1e-13, relative to max(1, |f|).
constexpr double kFiniteDifference = 1e-8;
// Two orderings of the same sums over seven bodies (or a 9-term row times q̇), relative to
// max(1, |value|) or to the terms' scale: a few ε measured, a few dozen allowed.
constexpr double kRounding = 64 * kEps;

Centroidal centroidal_at(const VectorQ& q, const VectorQ& qd) {
  return compute_centroidal(robot(), terms_at(q, qd));
}

// ‖derivative − central difference of f at q along dq‖∞ over max(1, ‖f(q)‖∞): the scale of the
// rounding that the difference quotient amplifies.
template <class F, class D>
double fd_error(const D& derivative, F&& f, const VectorQ& q, const VectorQ& dq) {
  const auto difference = central_difference(f, q, dq);
  return (derivative - difference).cwiseAbs().maxCoeff() /
         std::max(1.0, f(q).cwiseAbs().maxCoeff());
}

TEST(Centroidal, CentreOfMassIsTheBodiesMean) {
  std::mt19937 rng(21);
  for (int i = 0; i < 50; ++i) {
    const test::State s = test::random_state(rng);
    const Data d = terms_at(s.q, s.qd);
    const Centroidal c = compute_centroidal(robot(), d);
    EXPECT_EQ(c.mass, robot().total_mass());
    EXPECT_LT(rel_error(c.com, compute_energetics(robot(), d).com), kRounding);
  }
}

TEST(Centroidal, JacobianMatchesCentralDifferences) {
  std::mt19937 rng(22);
  for (int i = 0; i < 50; ++i) {
    const test::State s = test::random_state(rng);
    const Centroidal c = centroidal_at(s.q, s.qd);
    const auto com = [&](const VectorQ& q) { return centroidal_at(q, s.qd).com; };
    for (int k = 0; k < kNq; ++k)
      EXPECT_LT(fd_error(c.J_com.col(k), com, s.q, VectorQ::Unit(k)), kFiniteDifference);
  }
}

// d/dt (J_G q̇) along q(t) = q + t q̇ at fixed q̇ is J̇_G q̇ (and likewise Ȧ_G q̇).
TEST(Centroidal, JdotQdAndAdotQdMatchCentralDifferencesAlongTheMotion) {
  std::mt19937 rng(23);
  for (int i = 0; i < 50; ++i) {
    const test::State s = test::random_state(rng);
    const Centroidal c = centroidal_at(s.q, s.qd);
    const auto J_qd = [&](const VectorQ& q) {
      return (centroidal_at(q, s.qd).J_com * s.qd).eval();
    };
    const auto A_qd = [&](const VectorQ& q) { return (centroidal_at(q, s.qd).A * s.qd).eval(); };
    EXPECT_LT(fd_error(c.Jdot_qd_com, J_qd, s.q, s.qd), kFiniteDifference);
    EXPECT_LT(fd_error(c.Adot_qd, A_qd, s.q, s.qd), kFiniteDifference);
  }
}

// Column i of A_G is the momentum at q̇ = e_i, which energy.cpp sums from the bodies' velocities
// (no Jacobian, no H_T); h_G = A_G q̇ is the momentum at q̇, and M ṗ_G its linear part with ṗ_G
// by central differences of p_G along q̇.
TEST(Centroidal, MomentumMatrixMatchesTheBodiesMomenta) {
  std::mt19937 rng(24);
  for (int i = 0; i < 50; ++i) {
    const test::State s = test::random_state(rng);
    const Centroidal c = centroidal_at(s.q, s.qd);
    for (int k = 0; k < kNq; ++k) {
      const Energetics e = compute_energetics(robot(), terms_at(s.q, VectorQ::Unit(k)));
      const Vector3 column(e.linear_momentum.x(), e.linear_momentum.y(), e.angular_momentum);
      EXPECT_LT(rel_error(c.A.col(k), column), kRounding) << "column " << k;
    }
    const Energetics e = compute_energetics(robot(), terms_at(s.q, s.qd));
    EXPECT_LT(
        rel_error(c.h, Vector3(e.linear_momentum.x(), e.linear_momentum.y(), e.angular_momentum)),
        kRounding);
    const auto com = [&](const VectorQ& q) { return centroidal_at(q, s.qd).com; };
    EXPECT_LT(fd_error((c.h.head<2>() / c.mass).eval(), com, s.q, s.qd), kFiniteDifference);
    EXPECT_LT(rel_error(c.J_com * s.qd, c.h.head<2>() / c.mass), kRounding);
  }
}

class CentroidalPhases : public ::testing::TestWithParam<Contacts> {};

// ḣ_G = (Σ f + M g⃗, Σ (p_c − p_G) × f + n), with q̈ and F_c from forward_dynamics_contact; in
// flight (F_c = 0) M p̈_G = M g⃗ and k̇_G = 0. The error is relative to the scale of the terms
// summed: the weight and the largest contact force, and the moments they make about G.
TEST_P(CentroidalPhases, MomentumRateIsGravityPlusTheContactWrenches) {
  std::mt19937 rng(25);
  double worst = 0.0;
  for (int i = 0; i < 100; ++i) {
    const test::State s = test::random_state(rng);
    const Data d = terms_at(s.q, s.qd);
    const Centroidal c = compute_centroidal(robot(), d);
    const ContactDynamics fd = forward_dynamics_contact(d, test::random_actuation(rng), GetParam());
    const Vector3 hdot = momentum_rate(c, fd.qdd);
    const PlanarWrench w = contact_wrench(d, fd.F_c, c.com);
    const Vector3 expected(w.force.x(), w.force.y() - robot().weight(), w.moment);
    const double force_scale = robot().weight() + fd.F_c.cwiseAbs().maxCoeff();
    const Vector3 scale(force_scale, force_scale, 3.0 * force_scale);  // arms under 3 m
    worst = std::max(worst, ((hdot - expected).array() / scale.array()).abs().maxCoeff());
  }
  EXPECT_LT(worst, kRounding);
}

INSTANTIATE_TEST_SUITE_P(Phases, CentroidalPhases,
                         ::testing::Values(Contacts{false, false}, Contacts{true, false},
                                           Contacts{false, true}, Contacts{true, true}));

}  // namespace
}  // namespace biped9::model
