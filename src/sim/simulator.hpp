// The hybrid simulator: the biped's equation of motion (49) in the contact phases of (46), with
// the gait controller in the loop, events located in time, and impacts at touchdown.
//
// Between events the state x = (q, q̇) follows q̈ from the KKT system of the held feet, whose
// toes and foot angles are kept by Baumgarte's correction γ = 2ω_b J_c q̇ + ω_b² (pose − anchor).
// Events: a free toe reaching the plan's ground profile (ground.hpp; touchdown: plastic impact,
// impact.hpp, the foot held from then on), a held foot's normal force reaching zero (lift-off), the
// controller's planned releases, and the end of each planned phase. Normal forces are along the
// normal of the ground under the toe. A phase that ends by an event must end within its window,
// max(T/2, 0.05 s) of its planned duration T: an event that comes earlier, or none by then, fails
// the run. A run stops at the first sign of failure with its time and cause.
#pragma once

#include <array>
#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "control/controller.hpp"
#include "model/energy.hpp"
#include "sim/integrator.hpp"

namespace biped9::sim {

// A push (docs/files.md "Scenario files", `pushes`): FORCE (N, Σ0) on the torso's CoM from t to
// t + duration (s), entering the dynamics as the generalized force J_cm^T f with
// J_cm = [I₂, ẑ × R(ψ_v) r_cv, 0] the Jacobian of the torso's CoM (p_cm = (x, y) + R(ψ_v) r_cv).
struct Push {
  double t = 0, duration = 0;
  model::Vector2 force = model::Vector2::Zero();
};
// Which interval a time at a push's edge belongs to: the one starting there, or the one ending
// there (a row at a phase's end, which carries the ending phase's contacts).
enum class PushSide { starting, ending };
// The sum of the pushes acting at t (t_p ≤ t < t_p + d_p; ending: t_p < t ≤ t_p + d_p), N.
model::Vector2 push_force(const std::vector<Push>& pushes, double t,
                          PushSide side = PushSide::starting);
// The times, increasing, at which push_force jumps (a start or an end that changes the sum; a
// push of zero force has none): each is a step boundary of the simulator, the force over a step
// being constant, that of its interval.
std::vector<double> push_edges(const std::vector<Push>& pushes);

struct SimSettings {
  IntegratorSettings integrator;
  double output_dt = 1e-3;       // s between output samples
  double baumgarte = 20.0;       // ω_b, rad/s
  double drift_limit = 1e-3;     // m: a held toe further than this from its anchor fails
  double torque_limit = 5000.0;  // N·m: a controller asking for more has saturated
  double min_knee_sine = 1e-3;   // |sin q_knee| below this: the leg is singular
  double state_limit = 1e6;      // m, rad, m/s, rad/s: a state coordinate beyond it has diverged
  std::vector<Push> pushes;      // on the torso's CoM (gaits)
  std::function<void(double t, double t_end)> progress;  // called about every 0.1 s of sim time
  const std::atomic<bool>* cancel = nullptr;  // set to stop: Cancelled thrown at the next step
};

// One output sample.
struct Sample {
  double t;
  model::Phase phase;
  model::VectorQ q, qd;
  model::VectorQ qdd;  // q̈ from the KKT system, with tau, F_c and push (m/s², rad/s²)
  model::Vector6 tau;
  model::VectorC F_c;  // toe wrenches from the KKT system, zero for free feet
  model::Energetics e;
  model::Vector3 hip_ref;
  double e_track;       // controller's tracking error, m
  double drift;         // largest distance of a held toe from its anchor, m
  model::Vector2 push;  // the pushes' force on the torso's CoM, N, Σ0
  std::array<model::Vector2, 2> ankle, toe;
};

// A change of contact phase or of planned phase, with what the impact did when there was one.
struct Transition {
  double t;
  model::Phase from, to;
  std::string cause;
  int plan_index = -1;  // the plan's phase from here on (-1: the run ended)
  bool impact = false;
  double kinetic_before = 0, kinetic_after = 0;  // J
  double residual = 0;  // max |J_c q̇⁺| over the feet held after it, m/s
  model::VectorC impulse = model::VectorC::Zero();  // Λ, N·s
  // The state at t: q, and q̇ before and after (equal without an impact), m, rad, m/s, rad/s.
  model::VectorQ q = model::VectorQ::Zero(), qd_minus = model::VectorQ::Zero(),
                 qd_plus = model::VectorQ::Zero();
  std::array<model::Vector2, model::kNlegs> heel{}, toe{};  // each foot's ankle and toe, Σ0, m
};

struct SimResult {
  std::vector<Sample> samples;
  std::vector<Transition> transitions;
  std::string failure;  // empty when the run completed
  double end_time = 0;
  long steps = 0;            // integrator steps taken
  double smallest_step = 0;  // the smallest step the integrator chose, s (Stepper::smallest_step)
  int phases_ended = 0;      // planned phases that ended as planned
};

class Simulator {
 public:
  // The robot is kept by reference.
  Simulator(const model::Robot& robot, const SimSettings& settings);

  // The plan gives the phases and the initial state; the run lasts until the plan's last phase
  // ends, or `duration` s when that is positive (a cut).
  SimResult run_plan(const control::GaitPlan& plan, double duration = 0.0);
  // Zero torques, the ground ignored.
  SimResult run_flight(const model::VectorQ& q0, const model::VectorQ& qd0, double duration);

 private:
  const model::Robot& robot_;
  SimSettings settings_;
};

}  // namespace biped9::sim
