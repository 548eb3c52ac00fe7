#include "sim/hybrid_system.hpp"

#include <algorithm>

#include "model/terms.hpp"

namespace biped9::sim {

model::Vector3 foot_pose(const model::Data& d, int leg) {
  return {d.leg[leg].toe.p.x(), d.leg[leg].toe.p.y(), d.leg[leg].theta[2]};
}

model::Vector2 push_force(const std::vector<Push>& pushes, double t, PushSide side) {
  model::Vector2 f = model::Vector2::Zero();
  for (const Push& p : pushes)
    if (side == PushSide::starting ? t >= p.t && t < p.t + p.duration
                                   : t > p.t && t <= p.t + p.duration)
      f += p.force;
  return f;
}

std::vector<double> push_edges(const std::vector<Push>& pushes) {
  std::vector<double> times;
  for (const Push& p : pushes) times.insert(times.end(), {p.t, p.t + p.duration});
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  // The sum changes only at these times: constant from each to the next.
  std::vector<double> edges;
  model::Vector2 before = model::Vector2::Zero();
  for (const double t : times) {
    const model::Vector2 f = push_force(pushes, t);
    if (f != before) edges.push_back(t);
    before = f;
  }
  return edges;
}

void HybridSystem::eval(double t, const State& x, const model::Vector2& force, Eval& e) const {
  model::compute_terms(robot_, Eigen::Map<const model::VectorQ>(x.data()),
                       Eigen::Map<const model::VectorQ>(x.data() + model::kNq), e.d);
  model::VectorC gamma = model::VectorC::Zero();
  e.drift = 0;
  const double w = s_.baumgarte;
  for (int j = 0; j < model::kNlegs; ++j) {
    if (!contacts.held(j)) continue;
    const model::LegData& L = e.d.leg[j];
    const model::Vector3 err = foot_pose(e.d, j) - anchor[j];
    const model::Vector3 rate(L.toe.v.x(), L.toe.v.y(), L.omega[2]);
    gamma.segment<3>(3 * j) = 2 * w * rate + w * w * err;
    e.drift = std::max(e.drift, err.head<2>().norm());
  }
  e.u = ctl_ ? ctl_->control(t, e.d, gamma) : control::ControlOutput{};
  model::VectorQ tau = model::actuation(e.u.tau);
  // A push f on the torso's CoM: J_cm^T f = (f, (R(ψ_v) r_cv) × f, 0).
  e.push = force;
  const model::Vector2 r = e.d.torso_cm - e.d.q.head<2>();
  tau.head<2>() += e.push;
  tau(2) += r.x() * e.push.y() - r.y() * e.push.x();
  e.fd = model::forward_dynamics_contact(e.d, tau, contacts, gamma);
}

void HybridSystem::rhs(const State& x, State& dx, double t) const {
  eval(t, x, scratch_);
  for (int i = 0; i < model::kNq; ++i) {
    dx[i] = x[model::kNq + i];
    dx[model::kNq + i] = scratch_.fd.qdd(i);
  }
}

Sample HybridSystem::sample(double t, const Eval& e) const {
  Sample s;
  s.t = t;
  s.phase = model::phase_of(contacts);
  s.q = e.d.q;
  s.qd = e.d.qd;
  s.qdd = e.fd.qdd;
  s.tau = e.u.tau;
  s.F_c = e.fd.F_c;
  s.e = model::compute_energetics(robot_, e.d);
  s.hip_ref = e.u.hip_ref;
  s.e_track = e.u.e_track;
  s.drift = e.drift;
  s.push = e.push;
  for (int j = 0; j < model::kNlegs; ++j) {
    s.ankle[j] = e.d.leg[j].r_joint[2];
    s.toe[j] = e.d.leg[j].toe.p;
  }
  return s;
}

}  // namespace biped9::sim
