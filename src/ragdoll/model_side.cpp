// ẋ = (q̇, q̈) with x = (q, q̇) ∈ R¹⁸ and q̈ from (41) in flight (F_c = 0) or from the KKT system
// of (49) with the held feet's J_cj q̈ + J̇_cj q̇ = 0 (no drift correction: this side is for
// short comparisons), τ = (0, 0, 0, τ_m(t, q, q̇)) (44). Classic RK4 (Boost.Odeint), fixed step,
// contacts constant over a sample interval (a change of the schedule is a switch at its start).
#include "ragdoll/model_side.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <utility>

#include <boost/numeric/odeint/stepper/runge_kutta4.hpp>

#include "model/terms.hpp"

namespace biped9::ragdoll {
namespace {

using State = std::array<double, 2 * model::kNq>;

}  // namespace

ScheduledModel::ScheduledModel(const model::Robot& robot, const VectorQ& q0, const VectorQ& qd0,
                               TorqueSource torques, ContactSchedule contacts, double step)
    : robot_(robot),
      torques_(std::move(torques)),
      schedule_(std::move(contacts)),
      step_(step),
      q_(q0),
      qd_(qd0) {}

SideSample ScheduledModel::sample(Contacts contacts) {
  model::compute_terms(robot_, q_, qd_, data_);
  const VectorQ tau = model::actuation(torques_(t_, q_, qd_));
  SideSample s{q_, qd_, VectorC::Zero(), contacts};
  if (contacts.count() > 0) s.F_c = model::forward_dynamics_contact(data_, tau, contacts).F_c;
  return s;
}

SideSample ScheduledModel::start() {
  contacts_ = schedule_(t_);
  return sample(contacts_);
}

Interval ScheduledModel::advance(double t) {
  const Contacts contacts = schedule_(t_);
  Interval out;
  if (!(contacts == contacts_)) out.switches.push_back({t_, contacts});
  contacts_ = contacts;
  const auto rhs = [&](const State& x, State& dxdt, double time) {
    const Eigen::Map<const VectorQ> q(x.data()), qd(x.data() + model::kNq);
    model::compute_terms(robot_, q, qd, data_);
    const VectorQ tau = model::actuation(torques_(time, q, qd));
    Eigen::Map<VectorQ>(dxdt.data()) = qd;
    Eigen::Map<VectorQ>(dxdt.data() + model::kNq) =
        contacts.count() == 0 ? model::forward_dynamics_flight(data_, tau)
                              : model::forward_dynamics_contact(data_, tau, contacts).qdd;
  };
  State x;
  Eigen::Map<VectorQ>(x.data()) = q_;
  Eigen::Map<VectorQ>(x.data() + model::kNq) = qd_;
  const long n = std::max(1L, long(std::ceil((t - t_) / step_ - 1e-9)));
  const double h = (t - t_) / double(n);
  boost::numeric::odeint::runge_kutta4<State> rk4;
  for (long i = 0; i < n; ++i) rk4.do_step(rhs, x, t_ + double(i) * h, h);
  q_ = Eigen::Map<const VectorQ>(x.data());
  qd_ = Eigen::Map<const VectorQ>(x.data() + model::kNq);
  t_ = t;
  out.end = sample(contacts);
  return out;
}

std::string ScheduledModel::integrator() const {
  char text[96];
  std::snprintf(text, sizeof text, "Boost.Odeint runge_kutta4, step <= %g s", step_);
  return text;
}

}  // namespace biped9::ragdoll
