// The simulator's stepper on ẍ = −x from (1, 0), whose solution is (cos t, −sin t), and on
// ẋ = a [t ≥ t_j], whose right-hand side jumps: x(t) = a (t − t_j) after t_j.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "sim/integrator.hpp"

namespace biped9::sim {
namespace {

using Oscillator = Stepper<2>;

void oscillator(const Oscillator::State& x, Oscillator::State& dxdt, double) {
  dxdt = {x[1], -x[0]};
}

// The error of x at t against the exact solution from the last step's start.
double local_error(const Oscillator& s, const Oscillator::State& x, double t) {
  const Oscillator::State& x0 = s.start();
  const double c = std::cos(t - s.t0()), sn = std::sin(t - s.t0());
  return std::max(std::abs(x[0] - (x0[0] * c + x0[1] * sn)),
                  std::abs(x[1] - (x0[1] * c - x0[0] * sn)));
}

// Dormand–Prince's local error grows as h⁶ (order 5): halfway through an accepted step, one step
// from its start errs 2⁶ = 64 times less than the step's end (62 measured), while the dense
// output there errs more than either (why an event's state is taken by step_to: simulator.cpp).
TEST(Stepper, DormandPrinceStepToIsAsAccurateAsItsSteps) {
  Oscillator s(oscillator, {Method::dopri5, 0.5, 1e-6, 1e-6});
  s.reset(0.0, {1.0, 0.0});
  double worst_end = 0, worst_step_to = 0, worst_dense = 0;
  while (s.t1() < 3.0) {
    s.step(10.0);
    worst_end = std::max(worst_end, local_error(s, s.state(), s.t1()));
    const double t = s.t0() + 0.5 * (s.t1() - s.t0());
    worst_step_to = std::max(worst_step_to, local_error(s, s.step_to(t), t));
    worst_dense = std::max(worst_dense, local_error(s, s.state_at(t), t));
  }
  EXPECT_GT(worst_end, 1e-8);  // the tolerance of 1e-6 leaves errors to compare
  EXPECT_LT(worst_step_to, worst_end / 32);
  EXPECT_GT(worst_dense, 100 * worst_step_to);
}

// A jump of the right-hand side inside a step: Dormand–Prince's error control shrinks the steps
// that straddle it with the jump's size, a of 1 to 3.8e-8 s, a of 1e12 until t + h = t, where
// the stepper gives up by name. The same jump at a step boundary (t_max = t_j, the value held
// over each step, the next restarting from it: the simulator's pushes) costs no small step, and
// x(1) = a / 2 to rounding (the method is exact for a constant derivative).
TEST(Stepper, AJumpInsideAStepShrinksItAndAtABoundaryCostsNothing) {
  using Line = Stepper<1>;
  const IntegratorSettings settings{Method::dopri5, 1e-2, 1e-10, 1e-10};
  const double t_jump = 0.5;
  const auto straddled = [&](double a) {
    Line s(
        [a, t_jump](const Line::State&, Line::State& dx, double t) { dx[0] = t < t_jump ? 0 : a; },
        settings);
    s.reset(0.0, {0.0});
    while (s.t1() < 1.0 && s.gave_up().empty()) s.step(1.0);
    return s;
  };
  const Line one = straddled(1.0);
  EXPECT_EQ(one.t1(), 1.0);
  EXPECT_LT(one.smallest_step(), 1e-7);
  const Line huge = straddled(1e12);
  EXPECT_EQ(huge.gave_up().rfind("the integrator's step fell to ", 0), 0u) << huge.gave_up();
  EXPECT_NEAR(huge.t1(), t_jump, 1e-15);

  for (const double a : {1.0, 1e12}) {
    double held = 0.0;  // the right-hand side over the current step
    Line s([&held](const Line::State&, Line::State& dx, double) { dx[0] = held; }, settings);
    s.reset(0.0, {0.0});
    while (s.t1() < 1.0) {
      s.step(s.t1() < t_jump ? t_jump : 1.0);
      if (s.t1() == t_jump) {
        held = a;
        s.restart();
      }
    }
    EXPECT_TRUE(s.gave_up().empty()) << a;
    EXPECT_GE(s.smallest_step(), 1e-4) << a;  // the first step's 1e-4 s, no smaller
    EXPECT_NEAR(s.state()[0], 0.5 * a, 16 * std::numeric_limits<double>::epsilon() * a) << a;
    EXPECT_LT(s.steps(), 110) << a;  // 100 of the largest step, 1e-2 s, and the start's
  }
}

}  // namespace
}  // namespace biped9::sim
