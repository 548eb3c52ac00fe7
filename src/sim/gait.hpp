// Gait plans: the sequence of contact phases of a scenario with the Cartesian references the
// controller tracks in each (Sec. IV-B), and the initial state they start from.
//
// Hip x follows a linear inverted pendulum over the stance foot in single support (centre of
// pressure at mid-foot) and quintics in double support that carry the centre of pressure from
// one mid-foot to the next; the hip height and torso angle are held; a swing ankle follows a
// minimum-jerk x profile and a clearance profile in y, foot flat. All in Σ0, SI units.
#pragma once

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include "model/robot.hpp"
#include "sim/ground.hpp"
#include "sim/ik.hpp"
#include "sim/phase.hpp"
#include "sim/reference.hpp"

namespace biped9::sim {

// How a planned phase ends.
enum class PhaseEnd {
  touchdown,  // a free foot reaches the ground (event), then a plastic impact
  release,    // the controller releases the feet in `release` at `duration`
  liftoff,    // the normal forces reach zero (event)
  time,       // at `duration` the next phase begins (the last one ends the scenario)
};

struct GaitPhase {
  Phase phase = Phase::double_support;
  PhaseEnd end = PhaseEnd::time;
  double duration = 0.0;  // s, planned

  // Torso references in local time τ = t − t_entry; with com_x, hip_x is the CoM's x instead.
  HipX hip_x;
  bool com_x = false;
  // Instead of the torso angle, drive the angular momentum about the CoM to zero (so that a
  // flight that follows does not spin).
  bool regulate_L = false;
  Quintic hip_y, psi;
  // Hip references restart from the actual state at entry: quintics from (x, ẋ), (y, ẏ), (ψ, ψ̇)
  // to rest at the middle of the feet, hip_rest_y and upright, in hip_rest_time.
  bool hip_from_state = false;
  double hip_rest_y = 0.0, hip_rest_time = 0.0;

  // Planned pose of each foot held in this phase (and of the swing foot at entry).
  std::array<FootPose, model::kNlegs> feet;

  // Single support: the swing foot's ankle path (x, the change of height and pitch as quintics
  // between the poses, made once with the phase).
  // It lands heel first: the ankle comes to rest on the ground at `duration` while the foot
  // turns flat about it, its toe meeting the ground at `touchdown_speed` (m/s), so the impact
  // stops only the foot's own rotation (README "Impacts").
  FootPose swing_from, swing_to;
  double clearance = 0.0, touchdown_speed = 0.0;
  double touchdown_pitch_rate = 0.0;  // ω_td = touchdown_speed / L3, rad/s
  Quintic swing_x, swing_rise, swing_pitch;

  // Double support: the feet let go at the end (PhaseEnd::release); their share of the load is
  // capped by 1 − smooth_step(τ, duration) so that they are unloaded by then.
  model::Contacts release;

  // Flight: each foot moves from where it is at lift-off to `tuck` (ankle relative to the hip,
  // Σ0 axes, and pitch) in `tuck_time`.
  std::array<FootPose, model::kNlegs> tuck;
  double tuck_time = 0.0;
};

// A phase that ends by an event (touchdown, lift-off) must end within this of its planned
// duration T: max(T/2, 0.05 s); earlier or later, the run has left its plan.
double phase_window(const GaitPhase& phase);

struct GaitPlan {
  std::vector<GaitPhase> phases;
  model::VectorQ q0, qd0;
  double mu = 0.8;         // friction coefficient for the checks
  double hip_advance = 0;  // planned forward travel of the hip, m
  Ground ground;           // what the feet stand on
};

struct StepParams {
  double step_length = 0.5, hip_height = 1.05, duration = 0.7, clearance = 0.05,
         touchdown_speed = 0.05, mu = 0.8;
};
struct WalkParams {
  int steps = 6;
  double step_length = 0.5, hip_height = 1.0, single_support = 0.6, double_support = 0.2,
         stop = 0.4, settle = 0.3, clearance = 0.05, touchdown_speed = 0.05, mu = 0.8;
};
struct JumpParams {
  double stand_height = 1.05, crouch_height = 0.85, takeoff_height = 1.03, takeoff_speed = 1.2,
         crouch_time = 0.6, push_time = 0.35, tuck = 0.12, tuck_time = 0.12, land_time = 0.7,
         settle = 0.5, mu = 0.8;
};

// A plan whose references the legs cannot reach, or that are not finite: what fails, and when.
// plan_of (scenario.hpp) names the fields that make it so.
struct UnreachablePlan : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Throw InputError("NAME: field = value: reason") for parameters out of range, UnreachablePlan
// for references the legs cannot reach. Footholds lie on `ground` (each foot flat on the
// segment under its toe), hip heights are above the ground under the stance feet.
GaitPlan plan_step(const model::Robot& robot, const StepParams& p, const std::string& name,
                   const Ground& ground = Ground());
GaitPlan plan_walk(const model::Robot& robot, const WalkParams& p, const std::string& name,
                   const Ground& ground = Ground());
GaitPlan plan_jump(const model::Robot& robot, const JumpParams& p, const std::string& name,
                   const Ground& ground = Ground());

// The swing foot's reference pose (ankle, pitch) with first and second derivatives at τ.
struct FootRef {
  model::Vector2 ankle, ankle_v, ankle_a;
  double pitch, pitch_v, pitch_a;
};
FootRef swing_reference(const GaitPhase& phase, double tau);

}  // namespace biped9::sim
