// The simulator writes the samples with t_s <= t_e + 1e-12 before it handles a transition at
// t_e, so the transition belongs to the interval ending at the first sample with t_s > t_e +
// 1e-12 (and a sample at t_e itself still shows the phase before it).
#include "ragdoll/sim_replay.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>

#include "model/phase.hpp"

namespace biped9::ragdoll {

std::string simulator_summary(const sim::SimSettings& s) {
  char text[200];
  if (s.integrator.method == sim::Method::dopri5)
    std::snprintf(text, sizeof text,
                  "sim::Simulator, Boost.Odeint runge_kutta_dopri5 (abs_tol %g, rel_tol %g, "
                  "max step %g s), Baumgarte %g rad/s",
                  s.integrator.abs_tol, s.integrator.rel_tol, s.integrator.dt, s.baumgarte);
  else
    std::snprintf(text, sizeof text, "sim::Simulator, RK4 step %g s, Baumgarte %g rad/s",
                  s.integrator.dt, s.baumgarte);
  return text;
}

SimReplay::SimReplay(const sim::SimResult& result, double sample_dt, std::string integrator)
    : result_(result), sample_dt_(sample_dt), integrator_(std::move(integrator)) {
  if (result_.samples.empty()) throw std::invalid_argument("SimReplay: the run has no samples");
}

SideSample SimReplay::sample(std::size_t i) const {
  const sim::Sample& s = result_.samples[i];
  return {s.q, s.qd, s.F_c, model::contacts_of(s.phase)};
}

SideSample SimReplay::start() {
  last_ = 0;
  transition_ = 0;
  return sample(0);
}

Interval SimReplay::advance(double t) {
  // The first sample at t (a repeated time keeps the sample written before the transition).
  const double tol = 1e-6 * sample_dt_;
  std::size_t i = last_ + 1;
  while (i < result_.samples.size() && result_.samples[i].t < t - tol) ++i;
  if (i >= result_.samples.size() || std::abs(result_.samples[i].t - t) > tol)
    throw std::out_of_range("SimReplay: no sample at t = " + std::to_string(t));
  Interval out;
  out.end = sample(i);
  const double t_end = result_.samples[i].t;
  for (; transition_ < result_.transitions.size(); ++transition_) {
    const sim::Transition& tr = result_.transitions[transition_];
    if (!(tr.t + 1e-12 < t_end)) break;
    out.switches.push_back({tr.t, model::contacts_of(tr.to), tr.plan_index, tr.impact, tr.impulse});
  }
  last_ = i;
  return out;
}

}  // namespace biped9::ragdoll
