// The model's side of a comparison, as the comparison engine (compare.hpp) drives it: started
// once, then advanced from output sample to output sample, telling the engine when inside the
// interval its held feet (and its plan phase) changed. Two sides: ScheduledModel, a small local
// one (Boost.Odeint runge_kutta4 on (q, q̇) with model::forward_dynamics_flight /
// forward_dynamics_contact, the feet held as an external contact schedule says), and
// SimReplay (sim_replay.hpp), a finished run of the simulator. SI units, Σ0; F_c as in
// model/dynamics.hpp.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "model/dynamics.hpp"

namespace biped9::ragdoll {

using model::Contacts;
using model::VectorC;
using model::VectorQ;

// Joint torques τ1..τ6 (N·m) from the time and the state of the side that asks (each side
// evaluates it on its own state: a closed-loop controller runs on both independently).
using TorqueSource = std::function<model::Vector6(double t, const VectorQ& q, const VectorQ& qd)>;
// The feet held over the sample interval that starts at t.
using ContactSchedule = std::function<Contacts(double t)>;

// One output sample of a side: its state and toe wrenches at t, and the feet it held over the
// interval that ends at t (at t = 0: those it starts with).
struct SideSample {
  VectorQ q, qd;
  VectorC F_c;
  Contacts contacts;
};

// A change of the model's held feet or of its plan phase at time t, s.
struct ContactSwitch {
  double t;
  Contacts contacts;    // held from t on
  int plan_index = -1;  // the plan phase from t on; -1: none (no plan, or the run ends)
  bool impact = false;  // a touchdown: the model applied a plastic impact at t
  VectorC impulse = VectorC::Zero();  // its impulse Λ at the toes, N·s, Σ0
};

// The sample at the end t1 of an interval [t0, t1] and the switches with t0 <= t < t1, in time
// order (a switch at t1 belongs to the next interval, as the sample at t1 still shows the
// contacts before it).
struct Interval {
  SideSample end;
  std::vector<ContactSwitch> switches;
};

class ModelSide {
 public:
  virtual ~ModelSide() = default;
  virtual SideSample start() = 0;              // the sample at t = 0
  virtual Interval advance(double t) = 0;      // from the last sample to t
  virtual std::string integrator() const = 0;  // one line for the output, e.g. method and step
};

class ScheduledModel : public ModelSide {
 public:
  // `step`: the RK4 step, s; an interval is cut into equal steps no longer than it.
  ScheduledModel(const model::Robot& robot, const VectorQ& q0, const VectorQ& qd0,
                 TorqueSource torques, ContactSchedule contacts, double step);

  SideSample start() override;
  Interval advance(double t) override;
  std::string integrator() const override;

 private:
  SideSample sample(Contacts contacts);

  model::Robot robot_;
  TorqueSource torques_;
  ContactSchedule schedule_;
  double step_;
  double t_ = 0.0;
  Contacts contacts_;  // held over the last interval (at t = 0: at the start)
  VectorQ q_, qd_;
  model::Data data_;
};

}  // namespace biped9::ragdoll
