// The simulator's right-hand side in one contact phase: the state x = (q, q̇), the held feet
// and their anchors, the controller, and ẋ = (q̇, q̈) with q̈ from the KKT system of (49) under
// Baumgarte's correction γ = 2ω_b J_c q̇ + ω_b² (pose − anchor) of the held feet; the pushes
// add J_cm^T f to the actuation (sim::Push), f held constant over a step (`push`, set at each
// of the pushes' edges) so that the right-hand side is smooth inside every step.
#pragma once

#include <array>

#include "sim/simulator.hpp"

namespace biped9::sim {

// The pose (toe x, toe y, foot angle) of a foot, Σ0.
model::Vector3 foot_pose(const model::Data& d, int leg);

class HybridSystem {
 public:
  static constexpr int kNx = 2 * model::kNq;
  using State = std::array<double, kNx>;

  // `controller` may be null: zero torques.
  HybridSystem(const model::Robot& robot, const SimSettings& settings,
               control::GaitController* controller)
      : robot_(robot), s_(settings), ctl_(controller) {}

  // Everything at (t, x): the model's terms, the controller's output, the contact dynamics.
  struct Eval {
    model::Data d;
    control::ControlOutput u;
    model::ContactDynamics fd;
    double drift = 0;  // largest distance of a held toe from its anchor, m
    model::Vector2 push = model::Vector2::Zero();  // the pushes' force on the torso's CoM, N
  };
  // With the pushes' force FORCE on the torso's CoM (N, Σ0).
  void eval(double t, const State& x, const model::Vector2& force, Eval& e) const;
  // With the force of the current interval, `push`.
  void eval(double t, const State& x, Eval& e) const { eval(t, x, push, e); }
  void rhs(const State& x, State& dx, double t) const;
  Sample sample(double t, const Eval& e) const;

  model::Contacts contacts;
  std::array<model::Vector3, model::kNlegs> anchor{};
  // The pushes' force from the last of their edges (push_edges) to the next, N, Σ0.
  model::Vector2 push = model::Vector2::Zero();

 private:
  const model::Robot& robot_;
  const SimSettings& s_;
  control::GaitController* ctl_;
  mutable Eval scratch_;
};

}  // namespace biped9::sim
