// The impact model (sim/impact.hpp): the impulse equations for a given set of held feet, and
// the unilateral choice of that set.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "model/terms.hpp"
#include "scenario_runs.hpp"
#include "sim/impact.hpp"
#include "sim/run.hpp"

namespace biped9::sim {
namespace {

using test::table2;

model::Data random_state(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  model::VectorQ q, qd;
  for (int k = 0; k < 9; ++k) q(k) = u(rng), qd(k) = 2 * u(rng);
  q(1) += 1.0;
  model::Data d;
  model::compute_terms(table2(), q, qd, d);
  return d;
}

// H (q̇⁺ − q̇⁻) = J_Aᵀ Λ, J_A q̇⁺ = 0, ΔK ≤ 0, Λ zero on the free feet.
void expect_impact_equations(const model::Data& d, const Impact& imp) {
  const model::VectorQ lhs = d.H * (imp.qd_plus - d.qd);
  EXPECT_LT((lhs - d.Jc.transpose() * imp.impulse).cwiseAbs().maxCoeff(), 1e-10);
  for (int j = 0; j < 2; ++j) {
    if (imp.held.held(j))
      EXPECT_LT((d.Jc.middleRows<3>(3 * j) * imp.qd_plus).cwiseAbs().maxCoeff(), 1e-12);
    else
      EXPECT_EQ(imp.impulse.segment<3>(3 * j).norm(), 0.0);
  }
  EXPECT_LE(imp.qd_plus.dot(d.H * imp.qd_plus), d.qd.dot(d.H * d.qd));
}

TEST(Impact, HoldingSolvesTheImpactEquations) {
  std::mt19937 rng(3);
  for (int i = 0; i < 50; ++i) {
    const model::Data d = random_state(rng);
    for (model::Contacts c : {model::Contacts{true, false}, model::Contacts{false, true},
                              model::Contacts{true, true}}) {
      const Impact imp = impact_holding(d, c);
      EXPECT_EQ(imp.held, c);
      expect_impact_equations(d, imp);
    }
  }
}

// Whether holding exactly `held` of two touching feet is consistent on ground with normal n_j
// under toe j: every held foot pushed (n_j · Λ_j ≥ 0), every other foot leaving the ground
// (n_j · toe velocity ≥ 0), written out by components.
using Normals = std::array<model::Vector2, 2>;
bool consistent(const model::Data& d, const Impact& imp, const Normals& n) {
  for (int j = 0; j < 2; ++j) {
    const double push = n[j].x() * imp.impulse(3 * j) + n[j].y() * imp.impulse(3 * j + 1);
    const double away = n[j].x() * d.Jc.row(3 * j).dot(imp.qd_plus) +
                        n[j].y() * d.Jc.row(3 * j + 1).dot(imp.qd_plus);
    if (imp.held.held(j) && push < -kImpulseTime * table2().weight()) return false;
    if (!imp.held.held(j) && away < -kSeparationSpeed) return false;
  }
  return true;
}

// The unilateral impact keeps the largest consistent set of feet (both, then foot 1 or foot 2
// alone, then none); with none consistent it keeps both, for the checks to name the pull. On
// flat ground and with each foot on a slope (±5°, ±30°) whose normal tilts the choice.
class UnilateralChoice : public testing::TestWithParam<std::array<double, 2>> {};

TEST_P(UnilateralChoice, KeepsTheLargestConsistentSet) {
  std::mt19937 rng(5);
  const model::Contacts touching{true, true};
  const Normals n = {model::Vector2(-std::sin(GetParam()[0]), std::cos(GetParam()[0])),
                     model::Vector2(-std::sin(GetParam()[1]), std::cos(GetParam()[1]))};
  int both = 0, one = 0, none = 0, inconsistent = 0;
  for (int i = 0; i < 400; ++i) {
    const model::Data d = random_state(rng);
    const Impact imp = plastic_impact(d, touching, table2().weight(), n);
    expect_impact_equations(d, imp);
    model::Contacts expected = touching;
    bool found = false;
    for (model::Contacts c :
         {touching, model::Contacts{true, false}, model::Contacts{false, true}, model::Contacts{}})
      if (!found && consistent(d, impact_holding(d, c), n)) {
        expected = c;
        found = true;
      }
    EXPECT_EQ(imp.held, expected) << i;
    if (!found)
      ++inconsistent;
    else if (expected.count() == 2)
      ++both;
    else if (expected.count() == 1)
      ++one;
    else
      ++none;
  }
  // Random states exercise every branch.
  EXPECT_GT(both, 20);
  EXPECT_GT(one, 20);
  EXPECT_GT(none + inconsistent, 0);
}

INSTANTIATE_TEST_SUITE_P(Slopes, UnilateralChoice,
                         testing::Values(std::array<double, 2>{0.0, 0.0},
                                         std::array<double, 2>{0.0873, -0.0873},
                                         std::array<double, 2>{0.5236, 0.5236},
                                         std::array<double, 2>{-0.5236, 0.0}));

// A slope's normal changes the choice: some states keep a foot on the flat that a 30° slope
// lets go (or the reverse), so the normal is not ignored.
TEST(Impact, SlopeNormalChangesTheChoice) {
  std::mt19937 rng(5);
  const Normals flat = {model::Vector2::UnitY(), model::Vector2::UnitY()};
  const Normals slope = {model::Vector2(-0.5, std::sqrt(0.75)),
                         model::Vector2(-0.5, std::sqrt(0.75))};
  int differ = 0;
  for (int i = 0; i < 400; ++i) {
    const model::Data d = random_state(rng);
    differ += plastic_impact(d, {true, true}, table2().weight(), flat).held !=
              plastic_impact(d, {true, true}, table2().weight(), slope).held;
  }
  EXPECT_GT(differ, 0);
}

// A walk's touchdown lands heel first: the foot already on the ground receives no impulse to
// the tolerance, the landing foot the momentum of its own rotation, m ω_td L3 / 2 upwards.
TEST(Impact, WalkTouchdownPullsNoFoot) {
  const ScenarioRun& run = test::scenario_run("walk");
  const double omega = 0.05 / 0.30, expected = 1.5 * omega * 0.15;
  int impacts = 0;
  for (const Transition& t : run.sim.transitions) {
    if (!t.impact) continue;
    ++impacts;
    const int landing = t.from == model::Phase::single1 ? 1 : 0;
    EXPECT_NEAR(t.impulse(3 * landing + 1), expected, 1e-5 * expected) << t.t;
    EXPECT_NEAR(t.impulse(3 * landing), 0.0, 1e-5 * expected) << t.t;
    EXPECT_LT(t.impulse.segment<3>(3 * (1 - landing)).norm(), 1e-8) << t.t;
  }
  EXPECT_EQ(impacts, 6);
}

}  // namespace
}  // namespace biped9::sim
