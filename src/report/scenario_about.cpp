// The report's text on a scenario, from the scenario as loaded: which settings are the paper's
// (fixed by the paper) and the values this scenario has for biped9's own (read from it, so that
// a file's steps, heights and times are the ones stated), and what drives the robot.
#include "report/scenario_about.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

#include "sim/scenario.hpp"

namespace biped9::report {
namespace {

// Shortest readable form of a value ("0.95", "10", "1e-13").
std::string num(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", x);
  return text;
}

std::string controller() {
  return " Controller: the plan's Cartesian outputs (hip x and y, torso angle, swing ankle x, y "
         "and foot pitch) tracked by inverse dynamics of (49), with PD feedback (ω_n = 20 rad/s, "
         "critically damped) on the Cartesian errors, solved with the contact constraints; "
         "inverse kinematics only builds the initial state and checks, before the run, that the "
         "legs reach the plan. (The paper's step tracks joint trajectories obtained by inverse "
         "kinematics.)";
}

// "on the flat floor" or "on a ground profile of N points from x = a to b m".
std::string ground(const sim::Scenario& s) {
  const auto& p = s.ground.points();
  if (p.empty()) return "on the flat floor";
  return "on a ground profile of " + std::to_string(p.size()) +
         " points from x = " + num(p.front().x()) + " to " + num(p.back().x()) + " m";
}

std::string torso(const sim::Scenario& s) {
  const auto& q = s.torso_q0;
  const auto& nu = s.torso_nu0;
  return "Sec. IV-A. Paper: the free torso of Table I (58 kg, 4.20 kg m²), q0 = (20 m, 20 m, "
         "45°), ν0 = (0.2 m/s, 2 m/s, 0.001 rad/s) (the printed ν0 read with decimal commas), "
         "F = 0, Σ_v at the torso's CoM. This scenario: " +
         num(s.torso.mass) + " kg, " + num(s.torso.inertia) + " kg m², r_c/v = (" +
         num(s.torso.r_cv.x()) + ", " + num(s.torso.r_cv.y()) + ") m, q0 = (" + num(q(0)) + " m, " +
         num(q(1)) + " m, " + num(q(2) * 180 / std::numbers::pi) + "°), ν0 = (" + num(nu(0)) +
         " m/s, " + num(nu(1)) + " m/s, " + num(nu(2)) + " rad/s), " + num(s.duration) +
         " s (biped9's own: the duration and the integrator). No controller: "
         "F = 0.";
}

std::string flight(const sim::Scenario& s) {
  return "Paper: the flight model (41) with F_c = 0 and the robot of Table II. biped9's own: the "
         "whole scenario (q0 = (" +
         num(s.q0(0)) + " m, " + num(s.q0(1)) + " m, …), ẋ0 = " + num(s.qd0(0)) +
         " m/s, ẏ0 = " + num(s.qd0(1)) + " m/s, " + num(s.duration) +
         " s); the paper simulates no flight of the 9-DOF robot. No controller: zero torques, "
         "the ground ignored.";
}

std::string step(const sim::Scenario& s) {
  const control::StepParams& p = s.step;
  return "Sec. IV-B. Paper: one single-support step of the robot of Table II, 50 cm long (this "
         "scenario: " +
         num(p.step_length) + " m). biped9's own: the step's duration (" + num(p.duration) +
         " s), the hip height (" + num(p.hip_height) + " m), the swing clearance (" +
         num(p.clearance) + " m), the touchdown speed (" + num(p.touchdown_speed) +
         " m/s), the start speed (the hip's inverted-pendulum speed) and the friction "
         "coefficient μ (" +
         num(p.mu) + "), " + ground(s) + "." + controller();
}

std::string walk(const sim::Scenario& s) {
  const control::WalkParams& p = s.walk;
  return "Paper: a step of 50 cm (this scenario: " + num(p.step_length) +
         " m) and the robot of Table II. biped9's own: the walk itself (" +
         std::to_string(p.steps) +
         " steps, alternating legs, with double support and plastic impacts; the paper "
         "simulates one step), " +
         ground(s) + ", the hip height (" + num(p.hip_height) +
         " m), the single- and double-support times (" + num(p.single_support) + " s, " +
         num(p.double_support) + " s), the stop and settle times (" + num(p.stop) + " s, " +
         num(p.settle) + " s), the swing clearance (" + num(p.clearance) +
         " m), the touchdown speed (" + num(p.touchdown_speed) + " m/s), the start speed and μ (" +
         num(p.mu) + ")." + controller();
}

std::string run(const sim::Scenario& s) {
  const control::RunParams& p = s.run;
  return "Paper: the robot of Table II. biped9's own: the whole run (" + std::to_string(p.strides) +
         " strides at " + num(p.speed) + " m/s of " + num(p.stance_time) +
         " s single support and " + num(p.flight_time) + " s flight, " +
         std::to_string(p.stop_strides) + " more slowing to " + num(p.stop_speed) +
         " m/s, landing on both feet and coming to rest in " + num(p.stop) + " s, then " +
         num(p.settle) + " s standing; hip height " + num(p.hip_height) + " m, tuck " +
         num(p.tuck) + " m, swing clearance " + num(p.clearance) + " m, touchdown speed " +
         num(p.touchdown_speed) + " m/s, μ = " + num(p.mu) + ", " + ground(s) +
         "); the paper has no run." + controller() +
         " In each stance the CoM's x stands in for the hip's and the torso is held upright "
         "until the foot unloads; the legs scissor so that the flight's angular momentum about "
         "the CoM is what the legs need and the torso does not pitch.";
}

std::string jump(const sim::Scenario& s) {
  const control::JumpParams& p = s.jump;
  return "Paper: the robot of Table II. biped9's own: the whole jump (stand, crouch and take-off "
         "heights " +
         num(p.stand_height) + ", " + num(p.crouch_height) + ", " + num(p.takeoff_height) +
         " m, take-off speed " + num(p.takeoff_speed) +
         " m/s, the crouch, push, tuck and "
         "landing times " +
         num(p.crouch_time) + ", " + num(p.push_time) + ", " + num(p.tuck_time) + ", " +
         num(p.land_time) + " s, settling " + num(p.settle) + " s, tuck " + num(p.tuck) +
         " m, μ = " + num(p.mu) + ", " + ground(s) + "); the paper has no jump." + controller() +
         " In the jump the CoM's x stands in for the hip's, the push brings the angular momentum "
         "about the CoM to zero, and in flight the feet follow the CoM's parabola into the tuck.";
}

std::string gait(const sim::Scenario& s) {
  double length = 0.0;
  for (const control::PhaseSpec& p : s.gait.phases) length += p.duration;
  return "Paper: the robot of Table II. biped9's own: the whole gait, a gait file of " +
         std::to_string(s.gait.phases.size()) + " phases planned over " + num(length) + " s, " +
         ground(s) + ", μ = " + num(s.gait.mu) +
         (s.gait.hip_advance > 0 ? ", the hip to advance " + num(s.gait.hip_advance) + " m" : "") +
         (s.gait.stand_height > 0
              ? ", standing at the end with the hip " + num(s.gait.stand_height) + " m up"
              : "") +
         "." + controller();
}

}  // namespace

std::string scenario_about(const sim::Scenario& s) {
  switch (s.kind) {
    case sim::ScenarioKind::torso:
      return torso(s);
    case sim::ScenarioKind::flight:
      return flight(s);
    case sim::ScenarioKind::step:
      return step(s);
    case sim::ScenarioKind::walk:
      return walk(s);
    case sim::ScenarioKind::jump:
      return jump(s);
    case sim::ScenarioKind::run:
      return run(s);
    case sim::ScenarioKind::gait:
      return gait(s);
  }
  return "";
}

}  // namespace biped9::report
