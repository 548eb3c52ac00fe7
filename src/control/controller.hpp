// The gait controller (Sec. IV-B): inverse dynamics on the reduced, fully actuated model with PD
// feedback on the tracking error of the plan's Cartesian references.
#pragma once

#include <array>
#include <limits>

#include "control/gait.hpp"
#include "model/data.hpp"
#include "model/dynamics.hpp"

namespace biped9::control {

struct ControlOutput {
  model::Vector6 tau = model::Vector6::Zero();      // joint torques τ1..τ6, N·m
  model::VectorQ qdd = model::VectorQ::Zero();      // the accelerations they produce
  model::VectorC F_c = model::VectorC::Zero();      // implied toe wrenches (Σ0), 0 when free
  model::Vector3 hip_ref = model::Vector3::Zero();  // hip x, y and torso angle references
  double e_track = 0.0;  // largest position tracking error (hip, controlled toes), m
};

class GaitController {
 public:
  // Upward acceleration of a toe leaving the ground at lift-off, m/s².
  static constexpr double kLiftAcceleration = 2.0;
  // A phase that begins this close to its planned start runs on the plan's clock, s.
  static constexpr double kClockSnap = 1e-6;

  // ω_n: bandwidth of the tracking error dynamics ë + 2ω_n ė + ω_n² e = 0, rad/s.
  GaitController(const model::Robot& robot, const GaitPlan& plan, double omega_n = 20.0);

  // Starts phase `index` of the plan at time t with the actual state in `d` (terms computed).
  void enter(std::size_t index, double t, const model::Data& d);
  std::size_t index() const { return index_; }
  const GaitPhase& phase() const { return plan_.phases[index_]; }
  // The phase's clock origin: its planned start when entered within kClockSnap of it, else t.
  double entered_at() const { return t_entry_; }
  const GaitPlan& plan() const { return plan_; }

  // Torques at time t and state d (terms computed); γ: the drift correction of the held feet.
  // It keeps the references of its last time (references()), so one controller serves one
  // thread at a time.
  ControlOutput control(double t, const model::Data& d, const model::VectorC& gamma) const;

 private:
  // The plan's references at phase time τ, which depend on τ alone: the hip's (x, y, ψ) and each
  // free toe's (x, y, angle; a held toe's left as it was).
  struct References {
    double tau = std::numeric_limits<double>::quiet_NaN();
    std::array<Ref, 3> hip;
    std::array<std::array<Ref, 3>, model::kNlegs> toe;
  };
  // The references at τ, computed once per τ: an integrator step's stages that share a time,
  // and a step's end and the next step's start, read them again from refs_ (reset by enter).
  const References& references(double tau) const;
  void restart_from_state(const model::Data& d);
  void restart_hip_x(const model::Data& d);
  void blend_zero_L(const model::Data& d, double tau, model::MatrixQ& A, model::VectorQ& rhs) const;
  void limit_zmp(const model::Data& d, double tau, model::MatrixQ& A, model::VectorQ& rhs,
                 model::VectorQ& qdd) const;
  void limit_cop(const model::Data& d, model::MatrixQ& A, model::VectorQ& rhs,
                 model::VectorQ& qdd) const;
  void distribute_double_support(const model::Data& d, double tau, const model::VectorQ& qdd,
                                 ControlOutput& out) const;

  const model::Robot& robot_;
  GaitPlan plan_;
  double kp_, kd_;
  std::size_t index_ = 0;
  double t_entry_ = 0.0;
  std::array<Quintic, 3> hip_from_state_;  // hip_from_state phases
  // Flight: the CoM's state at lift-off and each toe's offset from it (x, y) and angle.
  model::Vector2 com0_ = model::Vector2::Zero(), com_v0_ = model::Vector2::Zero();
  std::array<std::array<Quintic, 3>, model::kNlegs> toe_flight_;
  mutable References refs_;
};

}  // namespace biped9::control
