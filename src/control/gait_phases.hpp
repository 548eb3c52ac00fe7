// Gaits as data (docs/files.md "Gait files"): a gait is a sequence of phases, each with its
// support, duration and targets, which compile_gait turns into the GaitPlan the controller follows.
// The built-in kinds (step, walk, jump) are generators of such sequences (gait.hpp).
//
// What each phase's targets mean (Σ0, SI units; F the foot's length, g gravity):
// - toes: each foot's toe x at entry; a foot on the ground lies flat on the segment under it.
// - How the phase ends follows from the next phase's support: a single support ends at the
//   swing foot's touchdown (by lift-off before a flight), a double support by releasing the
//   foot the next single support lifts (by lift-off before a flight, at its duration
//   otherwise), a flight at a touchdown; the last phase at its duration (a single support or a
//   flight: at its touchdown).
// - Hip x, one of:
//   hip_travel d (single support): the linear inverted pendulum over the stance mid-foot
//     p = toe − F/2, x = p + (v_m/ω) sinh ω(τ − T/2), crossing d in T centred on p, with
//     ω = √(g / z_c), z_c the CoM height with the hip hip_height over the ankles; it enters at
//     (p − d/2, k d, −ω² d/2) and leaves at (p + d/2, k d, ω² d/2), k = (ω/2) coth(ωT/2);
//   com_x [x0, x1] (com_vx [v0, v1]): the CoM's x on a quintic, at rest at both ends unless
//     com_vx is given (accelerations zero at both ends);
//   rest_x x (double support): a quintic from the previous phase's planned end state to rest
//     at x in rest_time (then held for the rest of the phase);
//   com_rest "feet" or "capture_point" (double support): from the state at entry, the CoM to
//     rest over the middle of the feet or over its capture point x + ẋ/ω, the hip to rest_y and
//     the torso upright, in rest_time;
//   none: a double support before a hip_travel single support leads into its pendulum, a
//     quintic from the previous phase's planned end (after a pendulum: its exit state, carrying
//     the centre of pressure from one mid-foot to the next) to the pendulum's entry state; a
//     flight holds the previous phase's planned end.
// - A phase whose end is not where the last one planned to leave the robot restarts its
//   references from the state at entry (quintics to its planned ends): com_x after a phase that
//   planned the hip's x, a double support into a pendulum after anything but a pendulum or a
//   rest_x, a run's stance and a flight that lands.
// - Hip y: hip_y [y0, y1] (hip_vy [v0, v1]) on a quintic, its end acceleration −1.5 g before a
//   flight (so that the feet unload) and zero otherwise; by default held at the previous
//   phase's planned end, or for the first phase hip_height above the ground under the stance
//   mid-feet (their mean in double support).
// - torso_angle ψ (rad), held (default 0). A double support before a flight drives the angular
//   momentum about the CoM to zero instead (the flight does not spin).
// - Single support: the swing foot from its toe at entry (or the ankle at swing_from) to
//   swing_to, over the clearance bump, landing heel first with its toe at touchdown_speed
//   (gait.hpp, SwingPath). Before a flight (a run's stance) it ends instead at swing_via moving
//   at swing_velocity; the references restart from the state at entry (quintics to the plan's
//   ends), the centre of pressure is held on the sole (cop_limited) and the torso angle's row
//   blends into L̇ = 0 over [0.7 τ_u, τ_u], τ_u when the hip's planned ÿ first reaches −g
//   (the CoM's x restarted to reach the plan's position and speed at τ_u, not accelerating).
// - Flight: each foot from where it is at lift-off to the tuck, `tuck` (m) above its pose
//   relative to the hip's planned position at lift-off, in tuck_time, arriving at tuck_speed
//   forward relative to the CoM (default 0: at rest relative to it); a foot in `lands` instead
//   lands heel first at touchdown_speed: the stance's swing foot from swing_via on swing_to,
//   the stance foot back on its foothold over the clearance bump.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "model/ground.hpp"
#include "model/phase.hpp"
#include "model/robot.hpp"

namespace biped9::control {

struct GaitPlan;

// How the CoM comes to rest in a double support that starts from the state at entry.
enum class ComRest { feet, capture_point };

// How the hip's x is held on its pendulum (a single support's hip_travel and the double support
// leading into one): played back, its error driven to zero at the tracking bandwidth whatever
// centre of pressure that takes; or balanced on its capture point, the error's divergent
// component ξ = e + ė/ω driven to zero at kCaptureGain ω with the centre of pressure held on
// the sole (controller.cpp).
enum class Balance { playback, capture_point };

struct PhaseSpec {
  model::Phase support = model::Phase::double_support;
  double duration = 0.0;                               // s
  std::array<double, 2> toes{};                        // m, each foot's toe x at entry
  double hip_height = 0.0;                             // m above the ground; 0: not given
  std::optional<double> hip_travel;                    // m, single support's pendulum
  std::optional<std::array<double, 2>> com_x, com_vx;  // m, m/s
  std::optional<double> rest_x;                        // m
  std::optional<ComRest> com_rest;
  double rest_time = 0.0, rest_y = 0.0;                // s, m (rest_x, com_rest)
  std::optional<std::array<double, 2>> hip_y, hip_vy;  // m, m/s
  double torso_angle = 0.0;                            // rad
  std::optional<double> swing_to;                      // m, the swing toe's landing x
  double clearance = 0.0, touchdown_speed = 0.0;       // m, m/s
  // Single support: the swing ankle at entry when in the air (m); before a flight, at lift-off
  // (m) and its velocity then (m/s).
  std::optional<std::array<double, 2>> swing_from, swing_via, swing_velocity;
  double tuck = 0.0, tuck_time = 0.0, tuck_speed = 0.0;  // m, s, m/s (flight)
  model::Contacts lands;                                 // flight: the feet that land on a path
};

// A gait as data: its phases and what its checks compare with.
struct GaitSpec {
  std::vector<PhaseSpec> phases;
  double mu = 0.8;            // friction coefficient for the checks
  double hip_advance = 0.0;   // m, the hip's planned forward travel (0: not checked)
  double stand_height = 0.0;  // m, the hip above the ground at the end, at rest (0: not checked)
  // A run's planned strides (single support, then flight), the first running_strides of them
  // at full speed (0: not a run), and the CoM's mean speed over those, m/s.
  int strides = 0, running_strides = 0;
  double running_speed = 0.0;
  Balance balance = Balance::playback;  // the pendulums' (file key "balance")
};

// The plan of SPEC on GROUND. Throws InputError("WHERE: phases[i].field: reason") for targets
// that make no plan (a missing target, a support that cannot follow the last), UnreachablePlan
// for references the legs cannot reach (gait.hpp).
GaitPlan compile_gait(const model::Robot& robot, const GaitSpec& spec, const model::Ground& ground,
                      const std::string& where);

// Refuses (InputError "WHERE: phases[i].field: (support) reason") phases that contradict one
// another: toes not where the phases before leave the feet, a flight that does not land on the
// support after it, a key stated where nothing reads it (gait_coherence.cpp lists them).
void require_coherent(const GaitSpec& spec, const std::string& where);

// "playback", "capture_point" and back.
const char* balance_name(Balance balance);
std::optional<Balance> parse_balance(const std::string& name);

// "leg1", "leg2", "both", "none" for single1, single2, double, flight, and back.
const char* support_name(model::Phase support);
std::optional<model::Phase> parse_support(const std::string& name);

}  // namespace biped9::control
