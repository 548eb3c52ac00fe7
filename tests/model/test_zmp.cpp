// The ZMP (zmp.hpp): from the toe wrenches and from the centroidal momentum rate and gravity the
// same point, on static stances (where it is under the CoM, and in single support the foot's own
// centre of pressure toe_x + n / f_y) and along the constrained forward dynamics; the CMP equals
// the ZMP where k̇_G = 0 and lies on the line through p_G along the reaction.
#include <gtest/gtest.h>

#include <random>

#include <Eigen/QR>

#include "model/centroidal.hpp"
#include "model/dynamics.hpp"
#include "model/zmp.hpp"
#include "support/random_state.hpp"
#include "support/stance.hpp"
#include "terms_fixture.hpp"

namespace biped9::model {
namespace {

using test::robot;
using test::terms_at;

// A ZMP's x is a moment over f_y (10³ N·m, 10³ N) from sums whose terms reach a few 10³: a few
// dozen ε of the lever (1 m + |moment| / f_y), toes within 3 m of the origin (measured 1.4e-14).
constexpr double kZmpTolerance = 1e-13;  // m
// q̈ of a static stance's torques: g_T's rounding (ε of ~10³ N) through H_T⁻¹ and the contact
// rows' Schur complement, measured at 1.2e-12.
constexpr double kStaticAcceleration = 1e-11;  // m/s², rad/s²

// Static double support: F_c the least-norm wrenches that hold the torso's rows (J_cᵀ F)_t = g_t,
// and τ the rest of g_T, so that q̈ = 0. Returns forward_dynamics_contact's answer with that τ.
ContactDynamics static_double_support(const Data& d) {
  const Eigen::Matrix<double, 3, kNc> J_t = d.Jc.leftCols<3>().transpose();
  const VectorC F = J_t.completeOrthogonalDecomposition().solve(d.g.head<3>());
  const VectorQ tau = d.g - d.Jc.transpose() * F;
  return forward_dynamics_contact(d, actuation(tau.tail<6>()), Contacts{true, true});
}

TEST(Zmp, StaticDoubleSupportHasItUnderTheCentreOfMass) {
  // The walk's double support: hip at 1.0 m, heels 0.5 m apart, and variants.
  for (const auto& [x_hip, y_hip, a1, a2] :
       {std::array{0.0, 1.0, -0.4, 0.1}, std::array{0.1, 0.95, -0.3, 0.35},
        std::array{-0.05, 1.05, -0.25, -0.05}}) {
    const Data d =
        terms_at(test::flat_feet_stance(robot(), x_hip, y_hip, {a1, a2}), VectorQ::Zero());
    ASSERT_NEAR(d.leg[0].toe.p.y(), 0.0, test::kPlacementRounding);
    ASSERT_NEAR(d.leg[1].toe.p.y(), 0.0, test::kPlacementRounding);
    const Centroidal c = compute_centroidal(robot(), d);
    const ContactDynamics fd = static_double_support(d);
    EXPECT_LT(fd.qdd.cwiseAbs().maxCoeff(), kStaticAcceleration);
    const auto from_contacts = zero_moment_point(contact_wrench(d, fd.F_c, Vector2::Zero()), 0.0);
    const auto from_momentum =
        zero_moment_point(ground_reaction(c, momentum_rate(c, fd.qdd), robot().gravity), 0.0);
    ASSERT_TRUE(from_contacts && from_momentum);
    EXPECT_NEAR(from_contacts->x(), c.com.x(), kZmpTolerance);
    EXPECT_NEAR(from_momentum->x(), from_contacts->x(), kZmpTolerance);
    EXPECT_EQ(from_contacts->y(), 0.0);
  }
}

// Leg 1 straight with its foot flat, leg 2 lifted (test_dynamics.cpp's stance).
TEST(Zmp, StaticSingleSupportIsTheFootsCentreOfPressure) {
  VectorQ q;
  q << 0.0, 1.16, 0.0, 0.0, 0.0, 0.0, 0.3, -0.6, 0.3;
  const Data d = terms_at(q, VectorQ::Zero());
  const Centroidal c = compute_centroidal(robot(), d);
  const SingleSupportWrench w = inverse_dynamics_single(d, 0, VectorQ::Zero());
  VectorC F = VectorC::Zero();
  F.head<3>() = w.F_c;
  const auto zmp = zero_moment_point(contact_wrench(d, F, c.com), 0.0);
  ASSERT_TRUE(zmp);
  EXPECT_NEAR(zmp->x(), d.leg[0].toe.p.x() + w.F_c(2) / w.F_c(1), kZmpTolerance);
  EXPECT_NEAR(zmp->x(), c.com.x(), kZmpTolerance);
  const auto zmp_rate =
      zero_moment_point(ground_reaction(c, Vector3::Zero(), robot().gravity), 0.0);
  ASSERT_TRUE(zmp_rate);
  EXPECT_NEAR(zmp_rate->x(), zmp->x(), kZmpTolerance);
}

// Random states and torques in single and double support, the ground line through the lower
// toe: the ZMP of the wrenches and that of (ḣ_G − M g⃗, k̇_G) agree wherever the force pushes up.
TEST(Zmp, WrenchesAndMomentumRateAgreeAlongTheDynamics) {
  std::mt19937 rng(31);
  int compared = 0;
  for (const Contacts contacts :
       {Contacts{true, false}, Contacts{false, true}, Contacts{true, true}})
    for (int i = 0; i < 100; ++i) {
      const test::State s = test::random_state(rng);
      const Data d = terms_at(s.q, s.qd);
      const Centroidal c = compute_centroidal(robot(), d);
      const ContactDynamics fd = forward_dynamics_contact(d, test::random_actuation(rng), contacts);
      const double y_ground = std::min(d.leg[0].toe.p.y(), d.leg[1].toe.p.y());
      const PlanarWrench reaction = ground_reaction(c, momentum_rate(c, fd.qdd), robot().gravity);
      const auto from_contacts =
          zero_moment_point(contact_wrench(d, fd.F_c, d.leg[0].toe.p), y_ground);
      const auto from_momentum = zero_moment_point(reaction, y_ground);
      ASSERT_EQ(from_contacts.has_value(), from_momentum.has_value());
      if (!from_contacts || reaction.force.y() < 0.1 * robot().weight()) continue;
      ++compared;
      // Relative to the ZMP's lever: the moments over f_y.
      const double lever =
          1.0 + (std::abs(reaction.moment) + std::abs(reaction.force.x())) / reaction.force.y();
      EXPECT_NEAR(from_contacts->x(), from_momentum->x(), kZmpTolerance * lever);
      const auto cmp = centroidal_moment_pivot(c.com, reaction.force, y_ground);
      ASSERT_TRUE(cmp);
      // The CMP is on the line through p_G along the force.
      EXPECT_NEAR(cross(*cmp - c.com, reaction.force), 0.0,
                  kZmpTolerance * reaction.force.norm() * lever);
    }
  EXPECT_GT(compared, 150);
}

TEST(Zmp, CmpIsTheZmpWithoutAngularMomentumRate) {
  const Vector2 com(0.3, 1.1), force(120.0, 900.0);
  const auto zmp = zero_moment_point(PlanarWrench{force, 0.0, com}, 0.05);
  const auto cmp = centroidal_moment_pivot(com, force, 0.05);
  ASSERT_TRUE(zmp && cmp);
  EXPECT_EQ(*zmp, *cmp);
  EXPECT_NEAR(cmp->x(), 0.3 - (1.1 - 0.05) * 120.0 / 900.0, test::kPlacementRounding);
  // A moment about G moves the ZMP by k̇_G / f_y, not the CMP.
  const auto shifted = zero_moment_point(PlanarWrench{force, 90.0, com}, 0.05);
  ASSERT_TRUE(shifted);
  EXPECT_NEAR(shifted->x() - cmp->x(), 0.1, test::kPlacementRounding);
}

TEST(Zmp, NoneWithoutAnUpwardForce) {
  for (const double f_y : {0.0, -10.0, std::numeric_limits<double>::quiet_NaN()}) {
    const PlanarWrench w{Vector2(5.0, f_y), 1.0, Vector2(0.0, 1.0)};
    EXPECT_FALSE(zero_moment_point(w, 0.0));
    EXPECT_FALSE(centroidal_moment_pivot(w.point, w.force, 0.0));
  }
}

}  // namespace
}  // namespace biped9::model
