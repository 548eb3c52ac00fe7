// The simulator's stepper on ẍ = −x from (1, 0), whose solution is (cos t, −sin t).
#include <gtest/gtest.h>

#include <cmath>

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

}  // namespace
}  // namespace biped9::sim
