// The ragdoll's side of the torques in a comparison (compare.hpp): a controller evaluated on the
// ragdoll's own state (q, q̇) before every Box2D step, started at t = 0 and told of every switch
// of the model's held feet and plan phase at its time. Torques τ1..τ6 in N·m, SI units, Σ0.
#pragma once

#include <optional>
#include <utility>

#include "control/controller.hpp"
#include "ragdoll/model_side.hpp"

namespace biped9::ragdoll {

class RagdollController {
 public:
  virtual ~RagdollController() = default;
  virtual void start(const VectorQ& q, const VectorQ& qd) = 0;
  virtual model::Vector6 torques(double t, const VectorQ& q, const VectorQ& qd) = 0;
  // At s.t, after the ragdoll's welds were changed to s.contacts; (q, q̇) its state then.
  virtual void on_switch(const ContactSwitch& s, const VectorQ& q, const VectorQ& qd) = 0;
};

// A torque law τ(t, q, q̇) without memory (flight, standing, tests).
class TorqueLaw : public RagdollController {
 public:
  explicit TorqueLaw(TorqueSource law) : law_(std::move(law)) {}
  void start(const VectorQ&, const VectorQ&) override {}
  model::Vector6 torques(double t, const VectorQ& q, const VectorQ& qd) override {
    return law_(t, q, qd);
  }
  void on_switch(const ContactSwitch&, const VectorQ&, const VectorQ&) override {}

 private:
  TorqueSource law_;
};

// The simulator's gait controller (control::GaitController) on the ragdoll: its own instance of the
// same plan, the terms computed at the ragdoll's state, entering plan phase s.plan_index at each
// switch that has one. The drift correction γ of the held feet is zero (README "Box2D
// comparison": the weld itself holds the foot).
class GaitControl : public RagdollController {
 public:
  GaitControl(const model::Robot& robot, const control::GaitPlan& plan);
  GaitControl(const GaitControl&) = delete;  // the controller refers to robot_
  GaitControl& operator=(const GaitControl&) = delete;
  void start(const VectorQ& q, const VectorQ& qd) override;
  model::Vector6 torques(double t, const VectorQ& q, const VectorQ& qd) override;
  void on_switch(const ContactSwitch& s, const VectorQ& q, const VectorQ& qd) override;

 private:
  model::Robot robot_;
  control::GaitPlan plan_;
  std::optional<control::GaitController> controller_;
  model::Data data_;
};

}  // namespace biped9::ragdoll
