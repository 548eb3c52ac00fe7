// Gait planning. With z_c the CoM height of the plan's pose and ω = √(g / z_c):
// - single support over a stance foot with mid-foot p: the hip follows the pendulum
//   x = p + (v_m / ω) sinh ω(τ − T/2), crossing the distance d in T, so the centre of
//   pressure x − ẍ/ω² stays at p; at the ends v0 = k d with k = (ω/2) coth(ωT/2);
// - double support: a quintic joins (p + d/2, v0, ω² d/2) to (p' − d/2, v0, −ω² d/2), carrying
//   the centre of pressure from p to p'; a step length L is then d + v0 T_ds, d = L/(1 + k T_ds);
// - a walk starts in single support at the pendulum's speed (as the paper's step does) and stops
//   with a quintic to rest.
// - a run's stance k carries the CoM's x over d_k = T_s (v_{k-1} + v_k)/2 (a quintic between the
//   speeds), centred on the foot with a margin (F − d_k)/2 each end, the hip from and to its
//   height at ∓v_up, v_up = g T_f / 2 (a ballistic flight of T_f); flight k travels v_k T_f.
//   The legs scissor: the swing foot leaves the stance at 2 v_k, the tucking leg reaches v_k
//   relative to the CoM by touchdown, so that the legs' momentum about the CoM stays nearly
//   constant.
// The step, walk, jump and run are phase sequences (gait_phases.hpp, which compiles them).
#include "control/gait.hpp"

#include "control/gait_build.hpp"
#include "control/gait_phases.hpp"

#include <cmath>
#include <sstream>

#include "io/input_error.hpp"
#include "model/dynamics.hpp"
#include "model/energy.hpp"
#include "model/terms.hpp"

namespace biped9::control {
namespace build {

using model::Vector2;
using model::Vector3;

std::string fmt(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

double foot_length(const model::Robot& r, int leg) {
  return r.legs[leg][2].length;
}

FootPose foot_on_ground(const model::Robot& r, const model::Ground& ground, int leg, double toe_x) {
  const Vector2 toe(toe_x, ground.height(toe_x));
  const FootPose f = foot_with_toe(r.legs[leg][2], toe, ground.surface_under(toe_x).angle());
  // Flat on that surface, the sole must not pass under the profile behind the toe (a concave
  // corner or a riser's edge under the foot).
  const model::Ground::SolePoint low = ground.lowest_behind_toe(f.ankle, toe);
  if (low.clearance < -model::kFootBelowGround)
    throw UnreachablePlan("leg " + std::to_string(leg + 1) +
                          "'s foot with its toe at x = " + fmt(toe_x) + " m lies " +
                          fmt(-low.clearance) + " m below the ground at x = " + fmt(low.x) +
                          " m (flat on the surface under its toe)");
  return f;
}

double mid_foot_ground(const model::Robot& r, const model::Ground& ground, int leg, double toe_x) {
  const FootPose f = foot_on_ground(r, ground, leg, toe_x);
  return 0.5 * (f.ankle.y() + toe_of(r.legs[leg][2], f).y());
}

double com_height(const model::Robot& robot, double hip_height) {
  model::VectorQ q = model::VectorQ::Zero();
  q(1) = hip_height;
  for (int j = 0; j < model::kNlegs; ++j) {
    const auto q_m = leg_ik(robot, j, Vector2(0, hip_height), 0.0, {Vector2::Zero(), 0.0});
    if (!q_m)
      throw UnreachablePlan("leg " + std::to_string(j + 1) +
                                " cannot reach the ground from a hip height of " + fmt(hip_height) +
                                " m",
                            -1, ReachPart::hip_height);
    q.segment<3>(model::leg_offset(j)) = *q_m;
  }
  model::Data d;
  model::compute_terms(robot, q, model::VectorQ::Zero(), d);
  return model::compute_energetics(robot, d).com.y();
}

namespace {
// The joint angles of both legs at local time τ of a phase (held feet at their planned poses,
// the swing foot on its reference); empty with a reason (and in PART what is out of reach) when
// a leg cannot reach.
std::string leg_angles(const model::Robot& robot, const GaitPhase& ph, double tau,
                       model::VectorQ& q, ReachPart* part = nullptr) {
  const Vector2 hip(ph.hip_x(tau).p, ph.hip_y(tau).p);
  const double psi = ph.psi(tau).p;
  if (!hip.allFinite() || !std::isfinite(psi))
    return "at t = " + fmt(tau) + " s of phase " + model::phase_name(ph.phase) +
           ", the torso's references are not finite";
  q.head<3>() << hip, psi;
  const model::Contacts held = model::contacts_of(ph.phase);
  for (int j = 0; j < model::kNlegs; ++j) {
    FootPose pose = ph.feet[j];
    if (!held.held(j)) {
      const FootRef f = swing_reference(ph.swing[j], ph.duration, tau);
      pose = {f.ankle, f.pitch};
    }
    const auto q_m = leg_ik(robot, j, hip, psi, pose);
    if (!q_m) {
      if (part)
        *part = held.held(j) ? ReachPart::held_foot
                : tau > 0    ? ReachPart::swing_end
                             : ReachPart::swing_start;
      const double reach =
          std::sqrt(std::pow(robot.legs[j][0].length, 2) + std::pow(robot.legs[j][1].length, 2) +
                    2 * robot.legs[j][0].length * robot.legs[j][1].length * std::cos(0.05));
      return "at t = " + fmt(tau) + " s of phase " + model::phase_name(ph.phase) + ", leg " +
             std::to_string(j + 1) + "'s ankle is " + fmt((pose.ankle - hip).norm()) +
             " m from the hip, beyond the leg's reach of " + fmt(reach) +
             " m (knee 0.05 rad from straight)";
    }
    q.segment<3>(model::leg_offset(j)) = *q_m;
  }
  return "";
}

// Refuses a plan with any leg out of reach, sampled every 5 ms.
void check_reach(const model::Robot& robot, const GaitPlan& plan) {
  double t0 = 0.0;
  for (const GaitPhase& ph : plan.phases) {
    if (ph.phase != model::Phase::flight && !ph.hip_from_state) {
      const int n = std::max(1, int(std::ceil(ph.duration / 0.005)));
      for (int i = 0; i <= n; ++i) {
        model::VectorQ q;
        ReachPart part = ReachPart::none;
        const std::string why = leg_angles(robot, ph, ph.duration * i / n, q, &part);
        if (!why.empty())
          throw UnreachablePlan(why + " (" + fmt(t0 + ph.duration * i / n) + " s into the plan)",
                                int(&ph - plan.phases.data()), part);
      }
    }
    t0 += ph.duration;
  }
}

// q̇ at Q with the torso's velocities HIP_V (ẋ, ẏ, ψ̇): held feet at rest, free ones on their
// references at τ = 0, through J_c.
model::VectorQ leg_velocities(const model::Robot& robot, const GaitPhase& ph,
                              const model::VectorQ& q, const model::Vector3& hip_v) {
  model::VectorQ qd = model::VectorQ::Zero();
  qd.head<3>() = hip_v;
  model::Data d;
  model::compute_terms(robot, q, qd, d);
  const model::Contacts held = model::contacts_of(ph.phase);
  for (int j = 0; j < model::kNlegs; ++j) {
    model::Vector3 foot_v = model::Vector3::Zero();
    if (!held.held(j)) {
      const FootRef f = swing_reference(ph.swing[j], ph.duration, 0.0);
      const double L3 = robot.legs[j][2].length;
      foot_v << f.ankle_v + L3 * f.pitch_v * Vector2(-std::sin(f.pitch), std::cos(f.pitch)),
          f.pitch_v;
    }
    const auto J = d.Jc.middleRows<3>(3 * j);
    const model::Vector3 rhs = foot_v - J.leftCols<3>() * qd.head<3>();
    qd.segment<3>(model::leg_offset(j)) =
        model::solve_leg_block(J.middleCols<3>(model::leg_offset(j)), rhs);
  }
  return qd;
}

// q0 from the first phase's references by IK (with com_x, the hip shifted until the CoM is on
// its reference), q̇0 from their velocities through J_c (with com_x, the hip's speed shifted
// until the CoM's is on its reference).
void initial_state(const model::Robot& robot, GaitPlan& plan) {
  GaitPhase& ph = plan.phases.front();
  model::VectorQ q;
  leg_angles(robot, ph, 0.0, q);
  if (ph.com_x) {
    const double target = ph.hip_x(0).p;
    double hip_x = target;
    for (int it = 0; it < 50; ++it) {
      model::Data d;
      model::compute_terms(robot, q, model::VectorQ::Zero(), d);
      const double err = model::compute_energetics(robot, d).com.x() - target;
      if (std::abs(err) < 1e-15) break;
      hip_x -= err;
      GaitPhase shifted = ph;
      shifted.hip_x = Quintic::hold(hip_x);
      leg_angles(robot, shifted, 0.0, q);
    }
  }
  model::VectorQ qd =
      leg_velocities(robot, ph, q, Vector3(ph.hip_x(0).v, ph.hip_y(0).v, ph.psi(0).v));
  if (ph.com_x) {
    // The hip's speed shifted until the CoM's is on its reference (the legs move relative to it).
    const double target = ph.hip_x(0).v;
    for (int it = 0; it < 50; ++it) {
      model::Data d;
      model::compute_terms(robot, q, qd, d);
      const double err = model::compute_energetics(robot, d).com_velocity.x() - target;
      if (std::abs(err) < 1e-15) break;
      qd = leg_velocities(robot, ph, q, Vector3(qd(0) - err, qd(1), qd(2)));
    }
  }
  plan.q0 = q;
  plan.qd0 = qd;
}

}  // namespace

GaitPhase torso_held(model::Phase phase, PhaseEnd end, double duration, HipX x, double hip_height) {
  GaitPhase ph;
  ph.phase = phase;
  ph.end = end;
  ph.duration = duration;
  ph.hip_x = x;
  ph.hip_y = Quintic::hold(hip_height);
  ph.psi = Quintic::hold(0.0);
  return ph;
}

// A path from rest at FROM to TO in T, landing there at touchdown_speed (or, 0, ending at
// to_velocity).
SwingPath swing_path(const model::Robot& robot, int leg, double T, const FootPose& from,
                     const FootPose& to, double clearance, double touchdown_speed,
                     const Vector2& to_velocity) {
  SwingPath s;
  s.from = from;
  s.to = to;
  s.to_velocity = to_velocity;
  s.clearance = clearance;
  s.touchdown_speed = touchdown_speed;
  s.touchdown_pitch_rate = touchdown_speed / foot_length(robot, leg);
  s.x = Quintic(T, {from.ankle.x(), 0, 0}, {to.ankle.x(), to_velocity.x(), 0});
  s.rise = Quintic(T, {from.ankle.y(), 0, 0}, {to.ankle.y(), to_velocity.y(), 0});
  s.pitch = Quintic(T, {from.pitch, 0, 0}, {to.pitch, 0, 0});
  return s;
}

void finish(const model::Robot& robot, GaitPlan& plan) {
  check_reach(robot, plan);
  initial_state(robot, plan);
}

}  // namespace build

namespace {

using namespace build;

void require(bool ok, const std::string& name, const std::string& field, double value,
             const std::string& reason) {
  if (!ok) throw InputError(name + ": " + field + " = " + fmt(value) + ": " + reason);
}

void require_positive(const std::string& name, const std::string& field, double v) {
  require(std::isfinite(v) && v > 0.0, name, field, v, "must be positive");
}

}  // namespace

double phase_window(const GaitPhase& ph) {
  return std::max(0.5 * ph.duration, 0.05);
}

FootRef swing_reference(const SwingPath& path, double T, double tau) {
  const Ref x = path.x(tau);
  // The clearance profile over the min-jerk rise (or fall) from one foothold's height to the
  // next, with its derivatives.
  Ref y = swing_height(tau, T, path.clearance);
  const Ref rise = path.rise(tau);
  y = {y.p + rise.p, y.v + rise.v, y.a + rise.a};
  const Ref b = path.pitch(tau), slap = toe_slap(tau, T, path.touchdown_pitch_rate);
  return {Vector2(x.p, y.p), Vector2(x.v, y.v), Vector2(x.a, y.a),
          b.p + slap.p,      b.v + slap.v,      b.a + slap.a};
}

GaitSpec step_phases(const StepParams& p, const std::string& name) {
  require_positive(name, "step_length", p.step_length);
  require_positive(name, "duration", p.duration);
  require_positive(name, "hip_height", p.hip_height);
  require(p.clearance >= 0, name, "clearance", p.clearance, "must not be negative");
  require_positive(name, "touchdown_speed", p.touchdown_speed);
  const double L = p.step_length;
  // Stance toe at x = 0, the swing toe from L behind it to L ahead; the hip crosses L.
  PhaseSpec ss;
  ss.support = model::Phase::single1;
  ss.duration = p.duration;
  ss.toes = {0.0, -L};
  ss.swing_to = L;
  ss.hip_height = p.hip_height;
  ss.hip_travel = L;
  ss.clearance = p.clearance;
  ss.touchdown_speed = p.touchdown_speed;
  GaitSpec spec;
  spec.phases = {ss};
  spec.mu = p.mu;
  spec.hip_advance = L;
  return spec;
}

GaitSpec walk_phases(const model::Robot& robot, const WalkParams& p, const std::string& name,
                     const model::Ground& ground) {
  require(p.steps >= 1 && p.steps <= 1000, name, "steps", p.steps, "must be 1 to 1000");
  require_positive(name, "step_length", p.step_length);
  require_positive(name, "single_support", p.single_support);
  require_positive(name, "double_support", p.double_support);
  require_positive(name, "stop", p.stop);
  require(p.settle >= 0, name, "settle", p.settle, "must not be negative");
  const double L = p.step_length, h = p.hip_height;
  const double w = std::sqrt(robot.gravity / com_height(robot, h));
  const double k = 0.5 * w / std::tanh(0.5 * w * p.single_support);
  const double d = L / (1.0 + k * p.double_support);
  const double half_foot = 0.5 * foot_length(robot, 0);
  const auto mid = [&](int step) { return step * L - half_foot; };
  // The mid-foot of step s's stance foot at mid(s), L apart whatever each foot's length.
  const auto toe = [&](int s) {
    return s * L + 0.5 * (foot_length(robot, ((s % 2) + 2) % 2) - foot_length(robot, 0));
  };

  // The hip h above the ground under the middle of the stance foot of step s (s = steps: the
  // last foot to land); between steps, halfway. A single support carries the hip from one
  // halfway height to the next, a double support holds it, so that the hip climbs (or
  // descends) over the whole step.
  const auto level = [&](int s) { return h + mid_foot_ground(robot, ground, s % 2, toe(s)); };
  const auto between = [&](int s) { return s < 0 ? level(0) : 0.5 * (level(s) + level(s + 1)); };

  GaitSpec spec;
  spec.mu = p.mu;
  spec.hip_advance = p.steps * L;
  spec.balance = p.balance;
  for (int s = 0; s < p.steps; ++s) {
    const int stance = s % 2;
    PhaseSpec ss;
    ss.support = model::single_on(stance);
    ss.duration = p.single_support;
    ss.toes[stance] = toe(s);
    ss.toes[1 - stance] = toe(s - 1);
    ss.swing_to = toe(s + 1);
    ss.hip_height = h;
    ss.hip_travel = d;
    ss.hip_y = std::array{between(s - 1), between(s)};
    ss.clearance = p.clearance;
    ss.touchdown_speed = p.touchdown_speed;
    spec.phases.push_back(ss);
    // Both feet down, the hip held at its height; between steps the hip joins the two
    // pendulums, after the last it comes to rest steps · L ahead of where it started (3 m for
    // 6 steps of 0.5 m), between the feet.
    PhaseSpec ds;
    ds.toes[stance] = toe(s);
    ds.toes[1 - stance] = toe(s + 1);
    ds.hip_y = std::array{between(s), between(s)};
    ds.duration = p.double_support;
    if (s + 1 == p.steps) {
      ds.duration = p.stop + p.settle;
      ds.rest_x = mid(0) - 0.5 * d + p.steps * L;
      ds.rest_time = p.stop;
    }
    spec.phases.push_back(ds);
  }
  return spec;
}

GaitSpec jump_phases(const model::Robot& robot, const JumpParams& p, const std::string& name,
                     const model::Ground& ground) {
  require_positive(name, "stand_height", p.stand_height);
  require_positive(name, "crouch_height", p.crouch_height);
  require(p.crouch_height < p.stand_height, name, "crouch_height", p.crouch_height,
          "must be below stand_height");
  require(p.takeoff_height > p.crouch_height, name, "takeoff_height", p.takeoff_height,
          "must be above crouch_height");
  require_positive(name, "takeoff_speed", p.takeoff_speed);
  require_positive(name, "crouch_time", p.crouch_time);
  require_positive(name, "push_time", p.push_time);
  require_positive(name, "tuck_time", p.tuck_time);
  require_positive(name, "land_time", p.land_time);
  require(p.tuck >= 0, name, "tuck", p.tuck, "must not be negative");
  // Each foot's middle under the hip at x = 0.
  const std::array<double, 2> toes = {0.5 * foot_length(robot, 0), 0.5 * foot_length(robot, 1)};

  // Heights above the ground under the middle of the feet.
  const double y0 = 0.5 * (mid_foot_ground(robot, ground, 0, toes[0]) +
                           mid_foot_ground(robot, ground, 1, toes[1]));
  const double stand = y0 + p.stand_height, low = y0 + p.crouch_height,
               takeoff = y0 + p.takeoff_height;

  // Crouch with the CoM over the feet (no horizontal force as the feet unload), push off to
  // the take-off speed, fly, land and stand up.
  PhaseSpec crouch;
  crouch.duration = p.crouch_time;
  crouch.toes = toes;
  crouch.com_x = std::array{0.0, 0.0};
  crouch.hip_y = std::array{stand, low};
  PhaseSpec push = crouch;
  push.duration = p.push_time;
  push.hip_y = std::array{low, takeoff};
  push.hip_vy = std::array{0.0, p.takeoff_speed};
  PhaseSpec flight;
  flight.support = model::Phase::flight;
  flight.duration = 2 * p.takeoff_speed / robot.gravity;
  flight.tuck = p.tuck;
  flight.tuck_time = p.tuck_time;
  PhaseSpec land;
  land.duration = p.land_time + p.settle;
  land.toes = toes;
  land.com_rest = ComRest::feet;
  land.rest_time = p.land_time;
  land.rest_y = stand;
  GaitSpec spec;
  spec.phases = {crouch, push, flight, land};
  spec.mu = p.mu;
  spec.stand_height = p.stand_height;
  return spec;
}

GaitSpec run_phases(const model::Robot& robot, const RunParams& p, const std::string& name,
                    const model::Ground& ground) {
  require(p.strides >= 1 && p.strides <= 1000, name, "strides", p.strides, "must be 1 to 1000");
  require(p.stop_strides >= 1 && p.stop_strides <= 1000, name, "stop_strides", p.stop_strides,
          "must be 1 to 1000: the run slows to stop_speed before it lands on both feet");
  for (const auto& [field, v] : {std::pair{"speed", p.speed},
                                 {"stop_speed", p.stop_speed},
                                 {"hip_height", p.hip_height},
                                 {"stance_time", p.stance_time},
                                 {"flight_time", p.flight_time},
                                 {"stop", p.stop},
                                 {"touchdown_speed", p.touchdown_speed}})
    require_positive(name, field, v);
  const double F = foot_length(robot, 0), g = robot.gravity;
  const double Ts = p.stance_time, Tf = p.flight_time;
  const int n = p.strides + p.stop_strides;
  // The CoM's speed at the end of stance k (through flight k): `speed` over the running
  // strides, then falling evenly to stop_speed; before the first, `speed`.
  const auto speed = [&](int k) {
    if (k < p.strides) return p.speed;
    const int slowed = std::min(k - p.strides + 1, p.stop_strides);
    return p.speed + (p.stop_speed - p.speed) * slowed / p.stop_strides;
  };
  // Stance k: the CoM's x from com[k] over d(k), centred on the foot with a margin of
  // (F − d(k))/2 each end (its quintic's mean speed is the mean of its end speeds); com[k + 1]
  // after flight k.
  const auto d = [&](int k) { return 0.5 * Ts * (speed(k - 1) + speed(k)); };
  std::vector<double> com(n + 1, 0.0);
  for (int k = 0; k < n; ++k) com[k + 1] = com[k] + d(k) + speed(k) * Tf;
  for (int k = 0; k < n; ++k)
    require(d(k) < F, name, "speed", speed(k), "crosses more than the foot in the stance time");
  const auto ankle_at = [&](int k) { return com[k] - 0.5 * (F - d(k)); };
  const double v_up = 0.5 * g * Tf;  // a ballistic flight of Tf from and to the same height
  const auto hip_y = [&](int k) {
    return p.hip_height + mid_foot_ground(robot, ground, k % 2, ankle_at(k) + F);
  };

  GaitSpec spec;
  spec.mu = p.mu;
  spec.stand_height = p.hip_height;
  spec.strides = n;
  spec.running_strides = p.strides;
  spec.running_speed = (com[p.strides] - com[0]) / (p.strides * (Ts + Tf));
  for (int k = 0; k < n; ++k) {
    const int stance = k % 2, swing = 1 - stance;
    const bool last = k + 1 == n;
    const double v = speed(k);
    // Stance k: the CoM's x from speed(k − 1) to v, the hip from and to its height moving down,
    // then up, at v_up (ending faster down than gravity, so that the foot unloads); the swing
    // foot from behind (where the last flight's tuck left it) to one flight's travel behind
    // its next foothold, moving at 2v.
    PhaseSpec st;
    st.support = model::single_on(stance);
    st.duration = Ts;
    // The swing foot in the air, where it last stood (the first stands over the stance foot).
    st.toes[stance] = ankle_at(k) + F;
    st.toes[swing] = ankle_at(k > 0 ? k - 1 : k) + F;
    st.com_x = std::array{com[k], com[k] + d(k)};
    st.com_vx = std::array{speed(k - 1), v};
    st.hip_y = std::array{hip_y(k), hip_y(k)};
    st.hip_vy = std::array{-v_up, v_up};
    const double next_ankle = ankle_at(k + 1);
    // (The first swing starts at rest, over the stance ankle: it covers v Ts to reach 2v.)
    const double behind_x = k > 0 ? ankle_at(k - 1) + speed(k - 1) * Tf : ankle_at(k);
    const std::array<double, 2> behind = {behind_x, hip_y(k) - p.hip_height + p.tuck};
    st.swing_from = behind;
    st.swing_via = std::array{next_ankle - v * Tf, behind[1] - 0.5 * p.tuck};
    st.swing_velocity = std::array{2 * v, 0.0};
    spec.phases.push_back(st);
    // Flight k: ballistic; the swing foot lands heel first on its foothold, the stance foot
    // tucks and swings forward to v relative to the CoM (in the last, it lands again where it
    // was).
    PhaseSpec fl;
    fl.support = model::Phase::flight;
    fl.duration = Tf;
    fl.lands = {swing == 0 || last, swing == 1 || last};
    fl.swing_to = next_ankle + F;
    fl.clearance = p.clearance;
    fl.touchdown_speed = p.touchdown_speed;
    fl.tuck = p.tuck;
    fl.tuck_time = Tf;
    fl.tuck_speed = v;
    spec.phases.push_back(fl);
  }
  // Both feet down: the CoM to rest over its capture point, the hip at its height.
  PhaseSpec stop;
  stop.duration = p.stop + p.settle;
  const int front = n % 2;
  stop.toes[front] = ankle_at(n) + F;
  stop.toes[1 - front] = ankle_at(n - 1) + F;
  stop.com_rest = ComRest::capture_point;
  stop.rest_y = hip_y(n);
  stop.rest_time = p.stop;
  spec.phases.push_back(stop);
  return spec;
}

GaitPlan plan_run(const model::Robot& robot, const RunParams& p, const std::string& name,
                  const model::Ground& ground) {
  return compile_gait(robot, run_phases(robot, p, name, ground), ground, name);
}

}  // namespace biped9::control
