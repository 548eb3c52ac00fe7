// Integrators of the simulator, behind one small interface: advance, and the state at any time
// inside the last step (for output samples and event location). A step ends at its t_max at the
// latest (Dormand–Prince's clipped there by its dense output), so that the simulator's stops (a
// phase's end, a push's edge) are step boundaries; after one the next step restarts from the
// derivative there (restart), where the right-hand side may have jumped.
// - RK4: classical fixed step; inside a step, the state at t is one RK4 step of t − t0 from
//   the step's start (4th order, like the step itself).
// - Dormand–Prince 5(4): Boost.Odeint's adaptive runge_kutta_dopri5 with its dense output; an
//   event's state is one Dormand–Prince step of t − t0 from the step's start.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <memory>
#include <string>

#include <boost/numeric/odeint.hpp>

namespace biped9::sim {

enum class Method { rk4, dopri5 };

struct IntegratorSettings {
  Method method = Method::dopri5;
  double dt = 1e-2;        // RK4 step; Dormand–Prince largest step, s
  double abs_tol = 1e-10;  // Dormand–Prince error tolerances
  double rel_tol = 1e-10;
  // Steps a run may take: an adaptive step that shrinks without end (a stiff or runaway state)
  // fails the run by name instead of running on. The 100 s walk takes about 55,000.
  long max_steps = 1'000'000;
};

template <std::size_t N>
class Stepper {
 public:
  using State = std::array<double, N>;
  using System = std::function<void(const State&, State&, double)>;

  Stepper(System system, const IntegratorSettings& s) : system_(std::move(system)), s_(s) {}

  // (Re)starts at (t, x), after a discontinuity.
  void reset(double t, const State& x) {
    t0_ = t1_ = t;
    x0_ = x1_ = x;
    if (s_.method == Method::dopri5) {
      dense_ = boost::numeric::odeint::make_dense_output(
          s_.abs_tol, s_.rel_tol, s_.dt, boost::numeric::odeint::runge_kutta_dopri5<State>());
      dense_.initialize(x, t, std::min(s_.dt, 1e-4));
      restart_ = false;
    }
  }

  // The right-hand side jumps at t1 (a push starts or ends): the next step starts from (t1, x1)
  // with the derivative there, not the one the last step ended with (Dormand–Prince keeps it),
  // at the step size reached so far.
  void restart() { restart_ = true; }

  // One step, not past t_max; returns the new time.
  double step(double t_max) {
    ++steps_;
    t_max_ = t_max;
    t0_ = t1_;
    x0_ = x1_;
    if (s_.method == Method::rk4) {
      const double h = std::min(s_.dt, t_max - t0_);
      rk4_.do_step(std::ref(system_), x0_, t0_, x1_, h);
      t1_ = (h == t_max - t0_) ? t_max : t0_ + h;
      smallest_ = std::min(smallest_, h);
      return t1_;
    }
    // A step clipped at t_max leaves the dense output valid over it until the next step, which
    // starts afresh at t_max.
    if (restart_) dense_.initialize(x0_, t0_, dense_.current_time_step());
    restart_ = false;
    const auto [a, b] = dense_.do_step(std::ref(system_));
    smallest_ = std::min(smallest_, b - a);
    if (b >= t_max) {
      dense_.calc_state(t_max, x1_);
      t1_ = t_max;
      restart_ = true;
    } else {
      t1_ = b;
      x1_ = dense_.current_state();
    }
    return t1_;
  }

  // The state at t ∈ [t0, t1] of the last step: Dormand–Prince's from its dense output.
  State state_at(double t) const {
    if (s_.method == Method::rk4 || t <= t0_ || t >= t1_) return step_to(t);
    State x;
    dense_.calc_state(t, x);
    return x;
  }

  // The state at t ∈ [t0, t1] by one step of the method from the last step's start, shorter
  // than the accepted step: for an event's state. Dormand–Prince's dense output is of lower
  // order than its step, and at a touchdown it gave velocities 1e-8 m/s off where the step
  // gives 1e-11.
  State step_to(double t) const {
    if (t >= t1_) return x1_;
    if (t <= t0_) return x0_;
    State x;
    const auto system = std::ref(const_cast<System&>(system_));
    if (s_.method == Method::rk4) {
      rk4_.do_step(system, x0_, t0_, x, t - t0_);
    } else {
      // The stepper is given the derivative at x0: its own would be the one it kept last.
      State dxdt0, dxdt;
      system_(x0_, dxdt0, t0_);
      boost::numeric::odeint::runge_kutta_dopri5<State>().do_step(system, x0_, dxdt0, t0_, x, dxdt,
                                                                  t - t0_);
    }
    return x;
  }

  // Why the integrator gives up after its last step ("" when it goes on): more than max_steps
  // steps since it was made (restarts included), or a step of a few units in the last place of
  // t short of its t_max, which no longer advances t (t + h = t).
  std::string gave_up() const {
    const double h = t1_ - t0_;
    char text[160];
    if (steps_ > s_.max_steps)
      std::snprintf(text, sizeof text,
                    "the integrator took more than %ld steps (integrator.max_steps), the last "
                    "%.3g s: the state is too stiff or too fast to follow",
                    s_.max_steps, h);
    else if (t1_ < t_max_ &&
             h <= 4 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(t0_)))
      std::snprintf(text, sizeof text,
                    "the integrator's step fell to %.3g s: the state is too stiff or too fast to "
                    "follow",
                    h);
    else
      return "";
    return text;
  }

  long steps() const { return steps_; }
  // The smallest step the method took, s: Dormand–Prince's as its error control chose it (a step
  // ending past t_max counts whole), RK4's as taken; infinite before the first.
  double smallest_step() const { return smallest_; }
  double t0() const { return t0_; }
  double t1() const { return t1_; }
  const State& start() const { return x0_; }
  const State& state() const { return x1_; }

 private:
  using Dense = decltype(boost::numeric::odeint::make_dense_output(
      1.0, 1.0, 1.0, boost::numeric::odeint::runge_kutta_dopri5<State>()));

  System system_;
  IntegratorSettings s_;
  mutable boost::numeric::odeint::runge_kutta4<State> rk4_;
  mutable Dense dense_;
  double t0_ = 0, t1_ = 0, t_max_ = 0;
  long steps_ = 0;
  double smallest_ = std::numeric_limits<double>::infinity();
  bool restart_ = false;
  State x0_{}, x1_{};
};

}  // namespace biped9::sim
