// g_T = ∂V/∂q (42), V = Σ m_i g y_cm,i: gravity pulls down, so g_y = M g.
#include <gtest/gtest.h>

#include <random>

#include "model/energy.hpp"
#include "support/finite_diff.hpp"
#include "support/random_state.hpp"
#include "terms_fixture.hpp"

namespace biped9::model {
namespace {

using test::robot;
using test::terms_at;

TEST(Gravity, IsTheGradientOfThePotential) {
  std::mt19937 rng(6);
  for (int i = 0; i < 50; ++i) {
    const test::State s = test::random_state(rng);
    const VectorQ dV = test::gradient(
        [&](const VectorQ& q) { return compute_energetics(robot(), terms_at(q, s.qd)).potential; },
        s.q);
    const VectorQ g = terms_at(s.q, s.qd).g;
    EXPECT_LT(test::rel_error(g, dV), 1e-8);
    EXPECT_NEAR(g(0), 0.0, 1e-12);
    EXPECT_NEAR(g(1), robot().weight(), 1e-11);
  }
}

}  // namespace
}  // namespace biped9::model
