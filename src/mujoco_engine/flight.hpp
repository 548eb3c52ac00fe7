// The flights of a run integrated by MuJoCo: from biped9's state at lift-off (t0) to the
// touchdown time t1, with MuJoCo's RK4 (mjINT_RK4, contacts off) in equal steps of at most
// `max_step`, the run's torques evaluated at every stage of every step on MuJoCo's own state
// (mjcb_control sets qfrc_applied = S τ(t, q, q̇) + J_cmᵀ f), so that both sides integrate the
// same closed-loop ODE and differ only by their integrators' errors. For a gait the torques are
// the simulator's gait controller, entered into each plan phase as the run entered it (at its
// transitions' times and states); a flight scenario has none (zero torques) and is one flight,
// the whole run. SI units, Σ0.
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "control/gait.hpp"
#include "mujoco_engine/mujoco_robot.hpp"
#include "sim/simulator.hpp"

namespace biped9::mujoco_engine {

struct Flight {
  double t0 = 0, t1 = 0;   // lift-off and touchdown, s
  model::VectorQ q0, qd0;  // biped9's state at t0
  model::VectorQ q1, qd1;  // biped9's state at t1, before the impact
  int plan_index = -1;     // the plan phase flown (-1: no plan, zero torques)
};

// The flights of RUN: each from a transition into flight to the touchdown that ends it (one
// still in the air at the run's end has no touchdown to compare and is left out); with
// `whole_run`, the run itself from its first sample to its last.
std::vector<Flight> flights_of(const sim::SimResult& run, bool whole_run);

using Torques =
    std::function<model::Vector6(double t, const model::VectorQ& q, const model::VectorQ& qd)>;
// The torques of FLIGHT: the plan's controller as the run had it then (PLAN null: zero), and
// the times inside the flight where their time derivatives jump (the end of the toes' tuck, a
// quintic held at its end): a step of RK4 across one is of lower order, so the steps stop there.
struct FlightTorques {
  Torques law;
  std::vector<double> breaks;  // s
};
FlightTorques flight_torques(const model::Robot& robot, const control::GaitPlan* plan,
                             const sim::SimResult& run, const Flight& flight);

struct FlightEnd {
  model::VectorQ q, qd;  // MuJoCo's state at t1
  long steps = 0;
};
FlightEnd integrate_flight(MujocoRobot& robot, const Flight& flight, const FlightTorques& torques,
                           const std::vector<sim::Push>& pushes, double max_step);

}  // namespace biped9::mujoco_engine
