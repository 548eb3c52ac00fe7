// Sec. IV-A: Kirchhoff (13)–(14) and Lagrange (16) within 1e-9 m of each other (Fig. 5) and of
// the closed form (the CoM on a parabola, ψ̇ constant), at the CoM and with r_c/v = (0, 0.21).
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>

#include "scenario_runs.hpp"

namespace biped9::sim {
namespace {

class TorsoRun : public ::testing::TestWithParam<const char*> {};

TEST_P(TorsoRun, FormulationsAgreeWithEachOtherAndTheClosedForm) {
  const ScenarioRun& run = test::scenario_run(GetParam());
  const Scenario& s = run.scenario;
  ASSERT_EQ(run.torso.size(), 5001u);
  double gap = 0, k = 0, l = 0, spin = 0;
  for (const TorsoSample& x : run.torso) {
    // Independent closed form: the CoM c(t) = c0 + ċ0 t − ½ g t² ĵ, ψ = ψ0 + ω0 t.
    const double c = std::cos(s.torso_q0.z()), sn = std::sin(s.torso_q0.z());
    const model::Vector2 v0(c * s.torso_nu0.x() - sn * s.torso_nu0.y(),
                            sn * s.torso_nu0.x() + c * s.torso_nu0.y());
    const double w = s.torso_nu0.z();
    const model::Vector2 r0(c * s.torso.r_cv.x() - sn * s.torso.r_cv.y(),
                            sn * s.torso.r_cv.x() + c * s.torso.r_cv.y());
    const model::Vector2 c0 = s.torso_q0.head<2>() + r0;
    const model::Vector2 cd0 = v0 + w * model::Vector2(-r0.y(), r0.x());
    const double psi = s.torso_q0.z() + w * x.t;
    const model::Vector2 cm = c0 + cd0 * x.t - model::Vector2(0, 0.5 * 9.81 * x.t * x.t);
    const model::Vector2 r(std::cos(psi) * s.torso.r_cv.x() - std::sin(psi) * s.torso.r_cv.y(),
                           std::sin(psi) * s.torso.r_cv.x() + std::cos(psi) * s.torso.r_cv.y());
    const model::Vector2 hip = cm - r;
    gap = std::max(gap, (x.q_k.head<2>() - x.q_l.head<2>()).norm());
    EXPECT_DOUBLE_EQ(x.e_p, (x.q_k.head<2>() - x.q_l.head<2>()).norm());
    // The paper's e_p, a difference of norms: never more than the distance (triangle
    // inequality), but for the rounding of the two norms (each within 2 ulp of ‖P‖ ≈ 28 m).
    EXPECT_DOUBLE_EQ(x.e_p_norms, std::abs(x.q_k.head<2>().norm() - x.q_l.head<2>().norm()));
    EXPECT_LE(x.e_p_norms, x.e_p + 4 * DBL_EPSILON * x.q_k.head<2>().norm());
    k = std::max(k, (x.q_k.head<2>() - hip).norm());
    l = std::max(l, (x.q_l.head<2>() - hip).norm());
    spin = std::max({spin, std::abs(x.q_k.z() - psi), std::abs(x.q_l.z() - psi)});
  }
  EXPECT_LT(gap, 1e-9);
  EXPECT_LT(k, 1e-9);
  EXPECT_LT(l, 1e-9);
  EXPECT_LT(spin, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Sec4A, TorsoRun, ::testing::Values("torso", "torso-offset"));

}  // namespace
}  // namespace biped9::sim
