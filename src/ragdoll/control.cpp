// The gait controller on the ragdoll's state: at every Box2D step the terms of (41) at the
// ragdoll's (q, q̇), then the computed torque of control/controller.hpp with γ = 0. At a touchdown
// the model enters the next plan phase with its post-impact velocity; the ragdoll's weld makes
// its impact during the next Box2D step, so the controller enters with the velocity that the
// plastic impact of the ragdoll's own state gives (sim/impact.hpp), the one its weld tends to.
#include "ragdoll/control.hpp"

#include "model/terms.hpp"
#include "sim/impact.hpp"

namespace biped9::ragdoll {

GaitControl::GaitControl(const model::Robot& robot, const control::GaitPlan& plan)
    : robot_(robot), plan_(plan) {}

void GaitControl::start(const VectorQ& q, const VectorQ& qd) {
  controller_.emplace(robot_, plan_);
  model::compute_terms(robot_, q, qd, data_);
  controller_->enter(0, 0.0, data_);
}

model::Vector6 GaitControl::torques(double t, const VectorQ& q, const VectorQ& qd) {
  model::compute_terms(robot_, q, qd, data_);
  return controller_->control(t, data_, model::VectorC::Zero()).tau;
}

void GaitControl::on_switch(const ContactSwitch& s, const VectorQ& q, const VectorQ& qd) {
  if (s.plan_index < 0) return;
  model::compute_terms(robot_, q, qd, data_);
  if (s.impact)
    model::compute_terms(robot_, q, sim::impact_holding(data_, s.contacts).qd_plus, data_);
  controller_->enter(std::size_t(s.plan_index), s.t, data_);
}

}  // namespace biped9::ragdoll
