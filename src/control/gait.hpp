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

#include "control/gait_phases.hpp"
#include "control/ik.hpp"
#include "control/reference.hpp"
#include "model/ground.hpp"
#include "model/phase.hpp"
#include "model/robot.hpp"

namespace biped9::control {

// How a planned phase ends.
enum class PhaseEnd {
  touchdown,  // a free foot reaches the ground (event), then a plastic impact
  release,    // the controller releases the feet in `release` at `duration`
  liftoff,    // the normal forces reach zero (event)
  time,       // at `duration` the next phase begins (the last one ends the scenario)
};

// A free foot's planned path over its phase: ankle x and the change of height and pitch as
// quintics between the poses (made once with the phase), under the clearance bump. A path that
// lands (touchdown_speed > 0) lands heel first: the ankle comes to rest on the ground at the
// phase's end while the foot turns flat about it, its toe meeting the ground at
// `touchdown_speed` (m/s), so the impact stops only the foot's own rotation (docs/simulator.md
// "Impacts"). Else it ends at `to` moving at `to_velocity` (the ankle's, m/s, Σ0).
struct SwingPath {
  FootPose from, to;
  model::Vector2 to_velocity = model::Vector2::Zero();
  double clearance = 0.0, touchdown_speed = 0.0;
  double touchdown_pitch_rate = 0.0;  // ω_td = touchdown_speed / L3, rad/s
  Quintic x, rise, pitch;
};

struct GaitPhase {
  model::Phase phase = model::Phase::double_support;
  PhaseEnd end = PhaseEnd::time;
  double duration = 0.0;  // s, planned

  // Torso references in local time τ = t − t_entry; with com_x, hip_x is the CoM's x instead.
  HipX hip_x;
  bool com_x = false;
  // On a pendulum of rate omega (rad/s), how hip_x is held (Balance, gait_phases.hpp).
  Balance balance = Balance::playback;
  double omega = 0.0;
  // Instead of the torso angle, drive the angular momentum about the CoM to zero (so that a
  // flight that follows does not spin).
  bool regulate_L = false;
  Quintic hip_y, psi;
  // Hip references restart from the actual state at entry: quintics from (x, ẋ), (y, ẏ), (ψ, ψ̇)
  // to rest at the middle of the feet, hip_rest_y and upright, in hip_rest_time.
  // With rest_at_capture_point, the CoM comes to rest over its capture point at entry,
  // x + ẋ/ω (ω = √(g/h), h its height above the ground) instead of the middle of the feet.
  bool hip_from_state = false, rest_at_capture_point = false;
  double hip_rest_y = 0.0, hip_rest_time = 0.0;

  // Planned pose of each foot held in this phase (and of the swing foot at entry).
  std::array<FootPose, model::kNlegs> feet;

  // The free feet's paths: single support's swing foot, and in flight the feet in `lands`
  // (the others follow `tuck`).
  std::array<SwingPath, model::kNlegs> swing;
  model::Contacts lands;

  // Run: at entry the references restart from the actual state, quintics from its (p, v) to
  // the plan's (p, v, a) at `duration`: hip x (the CoM's with com_x), y, the torso angle and
  // each swing path.
  bool from_state = false;
  // After a pendulum balanced on its capture point (the walk's stop), the hip's x alone restarts
  // from the state at entry: a quintic from (x, ẋ) and the plan's ẍ there to hip_x's planned
  // end at hip_x_restart (s; 0: no restart).
  double hip_x_restart = 0.0;
  // Single support: the CoM's x (com_x; the hip's on a capture-point pendulum) tracked while the
  // centre of pressure that takes stays on the supported sole, else the centre of pressure held
  // at the sole's nearer end instead (the row n = s f_n for the CoM's), so that it never leaves
  // the foot, down to lift-off. Where zero_L_by > 0 (a run's stance), from
  // `zero_L_from` to `zero_L_by` (s) the torso angle's row blends into L̇ = 0 (angular momentum
  // about the CoM held), so that the foot unloads with no moment about the CoM: late, zero_L_by
  // being when the hip's planned ÿ first reaches −g (the foot unloads), so that the torso is
  // held upright and at rest until then and L at lift-off is the legs' own momentum, what the
  // flight needs for the torso not to pitch. Restarted from the state, the CoM's x reaches the
  // plan's (p, v) at zero_L_by with no acceleration, so that its horizontal force vanishes with
  // the normal force (inside the friction cone to lift-off).
  bool cop_limited = false;
  double zero_L_from = 0.0, zero_L_by = 0.0;

  // Double support: the feet let go at the end (PhaseEnd::release); their share of the load is
  // capped by 1 − smooth_step(τ, duration) so that they are unloaded by then.
  model::Contacts release;

  // Flight: each foot moves from where it is at lift-off to `tuck` (ankle relative to the hip,
  // Σ0 axes, and pitch) in `tuck_time`, arriving with `tuck_speed` (m/s, forward, relative to
  // the CoM).
  std::array<FootPose, model::kNlegs> tuck;
  double tuck_time = 0.0, tuck_speed = 0.0;
};

// A phase that ends by an event (touchdown, lift-off) must end within this of its planned
// duration T: max(T/2, 0.05 s); earlier or later, the run has left its plan.
double phase_window(const GaitPhase& phase);

struct GaitPlan {
  std::vector<GaitPhase> phases;
  model::VectorQ q0, qd0;
  double mu = 0.8;           // friction coefficient for the checks
  double hip_advance = 0;    // planned forward travel of the hip, m
  double stand_height = 0;   // the hip's height above the ground at the end, at rest (0: none)
  int strides = 0;           // a run's planned strides (a single support, then a flight)
  int running_strides = 0;   // of them, those at full speed (the rest slow it to a stop)
  double running_speed = 0;  // the CoM's planned mean speed over the running strides, m/s
  model::Ground ground;      // what the feet stand on
};

// The plan's length: the sum of its phases' planned durations, s.
inline double plan_length(const GaitPlan& plan) {
  double length = 0.0;
  for (const GaitPhase& ph : plan.phases) length += ph.duration;
  return length;
}

// Whether a run's DURATION (0: none) ends before the end of a plan of LENGTH, s: a duration
// within 1e-9 s of the length (the rounding of the phases' sum) covers the whole plan.
inline bool cuts_plan(double duration, double length) {
  return duration > 0 && duration < length - 1e-9;
}

struct StepParams {
  double step_length = 0.5, hip_height = 1.05, duration = 0.7, clearance = 0.05,
         touchdown_speed = 0.05, mu = 0.8;
};
struct WalkParams {
  int steps = 6;
  Balance balance = Balance::capture_point;
  double step_length = 0.5, hip_height = 1.0, single_support = 0.6, double_support = 0.2,
         stop = 0.4, settle = 0.3, clearance = 0.05, touchdown_speed = 0.05, mu = 0.8;
};
struct JumpParams {
  double stand_height = 1.05, crouch_height = 0.85, takeoff_height = 1.03, takeoff_speed = 1.2,
         crouch_time = 0.6, push_time = 0.35, tuck = 0.12, tuck_time = 0.12, land_time = 0.7,
         settle = 0.5, mu = 0.8;
};

// A run: `strides` strides (single support, then flight) at `speed`, starting in single support
// at that speed, then `stop_strides` more whose speed falls evenly to `stop_speed`; the CoM over
// the stance heel at touchdown and over its toe at lift-off. The legs scissor: a swing foot
// moves at twice the CoM's speed through the stance (forward at the CoM's speed relative to it,
// as the stance foot moves back), in flight the leg that lifted off swings forward to that
// speed as the landing leg sweeps back to rest, so that the legs' angular momentum about the
// CoM stays nearly constant and the torso upright. The last flight lands on both feet, the
// front one on its stride's foothold (the CoM over its heel), and the CoM comes to rest over its
// capture point in `stop` s.
struct RunParams {
  int strides = 8, stop_strides = 4;
  double speed = 1.55, stop_speed = 0.4, hip_height = 1.0, stance_time = 0.16, flight_time = 0.1,
         tuck = 0.15, stop = 0.8, settle = 0.4, clearance = 0.03, touchdown_speed = 0.05, mu = 0.8;
};

// What of a phase is out of reach: the pendulum's height, a held foot, or a swing foot at the
// start of its path or on its way to the end (none: the torso's references are not finite).
enum class ReachPart { none, hip_height, held_foot, swing_start, swing_end };

// A plan whose references the legs cannot reach, or that are not finite: what fails, and when.
// plan_of (scenario.hpp) names the fields that make it so.
struct UnreachablePlan : std::runtime_error {
  explicit UnreachablePlan(const std::string& what, int phase_index = -1,
                           ReachPart reach_part = ReachPart::none)
      : std::runtime_error(what), phase(phase_index), part(reach_part) {}
  int phase;  // the index of the phase that is out of reach, -1: none in particular
  ReachPart part;
};

// The phases of the step, walk and jump (compiled by compile_gait, gait_phases.hpp). Throw
// InputError("NAME: field = value: reason") for parameters out of range. Footholds lie on
// `ground` (each foot flat on the segment under its toe), hip heights are above the ground
// under the stance feet.
GaitSpec step_phases(const StepParams& p, const std::string& name);
GaitSpec walk_phases(const model::Robot& robot, const WalkParams& p, const std::string& name,
                     const model::Ground& ground = model::Ground());
GaitSpec jump_phases(const model::Robot& robot, const JumpParams& p, const std::string& name,
                     const model::Ground& ground = model::Ground());
// The run's phases (kind run) and its plan; InputError for parameters out of
// range, UnreachablePlan for references the legs cannot reach.
GaitSpec run_phases(const model::Robot& robot, const RunParams& p, const std::string& name,
                    const model::Ground& ground = model::Ground());
GaitPlan plan_run(const model::Robot& robot, const RunParams& p, const std::string& name,
                  const model::Ground& ground = model::Ground());

// The swing foot's reference pose (ankle, pitch) with first and second derivatives at τ.
struct FootRef {
  model::Vector2 ankle, ankle_v, ankle_a;
  double pitch, pitch_v, pitch_a;
};
FootRef swing_reference(const SwingPath& path, double duration, double tau);

}  // namespace biped9::control
