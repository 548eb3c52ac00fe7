// Double support's wrench distribution (control/wrench_distribution.hpp) on Table II's stance of
// the walk's double support (hip 1.0 m high, toes 0.5 m apart): closed forms where the answer is
// known (a symmetric stance under gravity compensation; a frictionless floor asked for a ZMP past
// the front toe), and brute force over every active set on random demands.
#include <gtest/gtest.h>

#include <random>

#include "brute_force_qp.hpp"
#include "control/wrench_distribution.hpp"
#include "model/centroidal.hpp"
#include "support/finite_diff.hpp"
#include "support/stance.hpp"

namespace biped9::control {
namespace {

using model::PlanarWrench;
using model::VectorC;

const model::Robot kRobot = model::Robot::table2();

// Q's condition is about 1/ε = 1e6 (the regularised directions against the tracked ones), so
// each solve of it carries up to 1e6 ε ≈ 2e-10 of the largest wrench entry (measured 1.4e-10).
constexpr double kWrenchAgreement = 1e-9;  // relative to the largest wrench entry

struct Stance {
  model::Data data;
  model::Centroidal centroidal;
  std::array<FootSupport, model::kNlegs> feet;
};

// The walk's double support with the CoM's x at com_x: leg 1's heel at 0.1 m, leg 2's at −0.4 m,
// so the soles' centres are 0.25 m either side of x = 0.
Stance walk_double_support(double com_x) {
  Stance s;
  const model::VectorQ q = test::flat_feet_stance_with_com_at(kRobot, com_x, 1.0, {0.1, -0.4});
  model::compute_terms(kRobot, q, model::VectorQ::Zero(), s.data);
  s.centroidal = model::compute_centroidal(kRobot, s.data);
  s.feet = {flat_foot(s.data, 0), flat_foot(s.data, 1)};
  return s;
}

PlanarWrench gravity_compensation(const Stance& s) {
  return model::ground_reaction(s.centroidal, model::Vector3::Zero(), kRobot.gravity);
}

// The stance mirrored about the CoM (soles' centres at ±0.25 m): the unique minimiser is mirrored
// too, f_x = 0, each centre of pressure at its sole's centre and f_y = M g / (2 + ε) on each foot
// (½ (2 f − M g)² + ε f² least).
TEST(WrenchDistribution, SymmetricStanceSharesTheWeightEqually) {
  const Stance s = walk_double_support(0.0);
  ASSERT_NEAR(s.centroidal.com.x(), 0.0, test::kPlacementRounding);
  const WrenchDistributionSettings settings{0.8};
  const WrenchDistribution w = distribute_wrench(s.feet, gravity_compensation(s), settings);
  ASSERT_EQ(w.status, QpStatus::kOptimal);
  const double f = kRobot.weight() / (2.0 + settings.regularization);
  VectorC expected;
  for (int j = 0; j < model::kNlegs; ++j)
    expected.segment<3>(3 * j) << 0.0, f, 0.5 * s.feet[j].s_lo * f;
  EXPECT_LT(test::rel_error(w.F_c, expected), kWrenchAgreement);
  EXPECT_NEAR(w.F_c(1), w.F_c(4), kWrenchAgreement * kRobot.weight());
}

// μ = 0 and a ZMP asked 0.1 m past the front toe: the rear foot carries nothing (every one of its
// five rows active, dependent), the front foot pushes straight up at its toe (n = 0, f_x = 0), and
// its f_y is the one-dimensional least squares
//   ½ (f − M g)² + ½ ((r f − τ*) / ℓ)² + ½ ε (f² + (s_m f / h)²),   r = x_toe − x_G.
TEST(WrenchDistribution, FrictionlessFloorAndAZmpPastTheToe) {
  const Stance s = walk_double_support(0.0);
  const WrenchDistributionSettings settings{0.0};
  PlanarWrench desired = gravity_compensation(s);
  const FootSupport& front = s.feet[0];
  const double r = front.toe.x() - s.centroidal.com.x();
  desired.moment = desired.force.y() * (r + 0.1);
  const WrenchDistribution w = distribute_wrench(s.feet, desired, settings);
  ASSERT_EQ(w.status, QpStatus::kOptimal);
  const double l = settings.moment_length, s_m = 0.5 * front.s_lo, h = -0.5 * front.s_lo;
  const double eps = settings.regularization, Mg = kRobot.weight();
  const double f = (Mg + r * desired.moment / (l * l)) /
                   (1.0 + r * r / (l * l) + eps * (1.0 + s_m * s_m / (h * h)));
  VectorC expected = VectorC::Zero();
  expected(1) = f;
  EXPECT_LT(test::rel_error(w.F_c, expected), kWrenchAgreement);
  EXPECT_LT(w.F_c.tail<3>().cwiseAbs().maxCoeff(), kWrenchAgreement * Mg);
}

// The QP's answer is brute force's on random demands: forces about the weight, moments that put
// the demanded ZMP anywhere from behind the rear heel to past the front toe, any friction, and
// CoMs over either sole; sometimes a minimum normal force.
TEST(WrenchDistribution, MatchesBruteForce) {
  std::mt19937 rng(51);
  std::uniform_real_distribution<double> u(-1.0, 1.0), mu(0.0, 1.2);
  int cop_bound = 0;
  for (int i = 0; i < 60; ++i) {
    const Stance s = walk_double_support(0.2 * u(rng));
    PlanarWrench desired = gravity_compensation(s);
    desired.force += Vector2(200.0 * u(rng), 300.0 * u(rng));
    desired.moment = desired.force.y() * 0.6 * u(rng) + 50.0 * u(rng);
    WrenchDistributionSettings settings{mu(rng)};
    if (i % 3 == 0) settings.min_normal_force = 50.0;
    const QpProblem qp = wrench_distribution_problem(s.feet, desired, settings);
    const test::BruteForceSolution bf = test::brute_force_qp(qp);
    ASSERT_TRUE(bf.feasible);
    const WrenchDistribution w = distribute_wrench(s.feet, desired, settings);
    ASSERT_EQ(w.status, QpStatus::kOptimal);
    EXPECT_LT(test::rel_error(w.F_c, bf.x), kWrenchAgreement);
    // A centre of pressure at a sole's end: the constraints shape the answer.
    const double tol = kWrenchAgreement * w.F_c.cwiseAbs().maxCoeff();
    for (int j = 0; j < model::kNlegs; ++j) {
      const double n = w.F_c(3 * j + 2), f_n = w.F_c(3 * j + 1);
      cop_bound += f_n > tol && (std::abs(n) < tol || std::abs(n - s.feet[j].s_lo * f_n) < tol);
    }
  }
  EXPECT_GT(cop_bound, 20);
}

// Infeasible constraints are reported, not answered: a minimum normal force on a foot whose
// sole the ground does not support (s_lo = s_hi would still hold; s_lo > s_hi cannot).
TEST(WrenchDistribution, ReportsInfeasibleSupport) {
  Stance s = walk_double_support(0.0);
  s.feet[1].s_lo = 0.1;
  s.feet[1].s_hi = -0.1;
  WrenchDistributionSettings settings{0.8};
  settings.min_normal_force = 10.0;
  const WrenchDistribution w = distribute_wrench(s.feet, gravity_compensation(s), settings);
  EXPECT_EQ(w.status, QpStatus::kInfeasible);
  EXPECT_EQ(w.F_c, VectorC::Zero());
}

}  // namespace
}  // namespace biped9::control
