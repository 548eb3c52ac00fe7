// Contact forces of held feet (docs/CONVENTIONS.md "Contact") in the frame (t, n) of the ground
// surface the sole lies on (ground.hpp, Ground::support): f_n = n · f ≥ 0, |t · f| ≤ μ f_n, and
// the centre of pressure toe + s t on the supported part [s_lo, s_hi] of the sole, n ∈ [s_lo f_n,
// s_hi f_n] (the linear form, defined as f_n → 0; on flat ground s_lo = x_ankle − x_toe, s_hi = 0).
// Flight: E, ċ_x, L about the CoM constant and the CoM on its parabola, but for what the stated
// pushes add (push_loads.hpp). Torso: Kirchhoff against Lagrange and both against the closed
// form.
// The run against its plan: flight times and the running strides' mean speed.
#include "sim/checks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <limits>

#include "sim/flight_drift.hpp"
#include "sim/impact.hpp"
#include "sim/push_loads.hpp"

namespace biped9::sim {
namespace {

// Tolerances.
// The torso's Kirchhoff and Lagrange runs against each other and the closed form, m: ten times
// the integrator's default tolerances (1e-10).
constexpr double kTorsoGap = 1e-9;
// Contact forces, as a fraction of the weight (N; N m for the centre of pressure's moment): the
// simulator's own lift-off guard, a held foot's normal force reaching −1e-6 W before its lift-off
// is located.
constexpr double kForceFraction = 1e-6;
// A held toe's distance from its anchor, m: a thousandth of the simulator's drift limit, where
// Baumgarte's correction keeps it near 1e-12 m.
constexpr double kToeDrift = 1e-6;
// The controller's tracking error, m: a millimetre, its references followed exactly but where a
// phase restarts them from the state (6.1e-4 m in the run).
constexpr double kTracking = 1e-3;
// An impact's |J_c q̇⁺|, m/s: zero but for the rounding of its KKT solve (7e-16 m/s measured).
constexpr double kImpactResidual = 1e-10;
// The kinetic energy an impact gains, J: a plastic impact only loses it; the rounding of K.
constexpr double kImpactEnergy = 1e-9;
// The hip's advance against the plan's, m: the last phase brings it to rest at its planned x.
constexpr double kHipAdvance = 1e-6;
// Back to standing, the hip's height (m) and every velocity (m/s, rad/s): the rest phases end at
// rest, tracked to 9e-12 in the run.
constexpr double kStanding = 1e-3;
// Conservation in flight (relative energy; m/s, kg m²/s, m, N s): a hundred times the
// integrator's default tolerances (1e-10); the jump's flight keeps its momenta to 5e-9.
constexpr double kFlightDrift = 1e-8;
// The stance foot's mean normal force in single support against its load, relative: the CoM
// accelerates over part of a step (the hip's pendulum), so the average over single supports
// only is not the load exactly; 0.3 % for the walk.
constexpr double kMeanLoadFraction = 0.02;
// The shortest flight time a flight may take, as a fraction of its phase's planned duration. A
// flight begins at the feet's lift-off and ends at a touchdown, events the plan does not time:
// the jump's flight is planned as the 2 v/g of a take-off and a landing at one height, and its
// tucked feet reach down later, 4-24 % (take-off at 1.4-1.0 m/s, Table II); the run's flights
// land on their planned paths, on time to 1e-10. One ending a fifth early did not fly its plan.
constexpr double kFlightTimeShortest = 0.8;
// The CoM's mean speed over the running strides against the plan's, relative: each stance ends
// at its lift-off event about 2 ms before its planned end, so the strides run 0.8-0.9 % fast
// (1.2 to 1.8 m/s, Table II).
constexpr double kRunSpeedFraction = 0.03;

std::string at(double t, const char* what = "") {
  char buf[96];
  std::snprintf(buf, sizeof buf, "t = %.3f s%s", t, what);
  return buf;
}

// Tracks the worst value and where it occurred (time and a suffix, formatted only by where():
// formatting at every sample was a fifth of a walk's checked run); a NaN is the worst of all
// (its check fails).
struct Worst {
  double value = 0.0;
  double t = 0.0;
  const char* what = nullptr;  // nullptr: nothing added yet
  void add(double v, double at_t, const char* at_what = "") {
    if (std::isnan(value)) return;
    if (std::isnan(v) || v > value || !what) {
      value = v;
      t = at_t;
      what = at_what;
    }
  }
  std::string where() const { return what ? at(t, what) : ""; }
};

// C of id ID appended to OUT, not applicable when REASON is not empty.
void add(std::vector<Check>& out, const char* id, Check c, const std::string& reason = "") {
  c.id = id;
  out.push_back(reason.empty() ? c : not_applicable(c, reason));
}

}  // namespace

Check not_applicable(Check c, const std::string& reason) {
  c.value = std::numeric_limits<double>::quiet_NaN();
  c.detail = "not applicable: " + reason;
  c.applicable = false;
  return c;
}

void torso_checks(const ScenarioRun& run, const model::Robot& robot, std::vector<Check>& out) {
  const Scenario& s = run.scenario;
  Worst gap, k, l;
  for (const TorsoSample& x : run.torso) {
    const model::Vector3 exact =
        torso_closed_form(s.torso, robot.gravity, s.torso_q0, s.torso_nu0, x.t);
    gap.add(x.e_p, x.t);
    k.add((x.q_k.head<2>() - exact.head<2>()).norm(), x.t);
    l.add((x.q_l.head<2>() - exact.head<2>()).norm(), x.t);
  }
  add(out, "kirchhoff_lagrange_gap",
      {"Kirchhoff-Lagrange position gap (Fig. 5)", gap.value, kTorsoGap, false, "m", gap.where()});
  add(out, "kirchhoff_closed_form",
      {"Kirchhoff vs closed form", k.value, kTorsoGap, false, "m", k.where()});
  add(out, "lagrange_closed_form",
      {"Lagrange vs closed form", l.value, kTorsoGap, false, "m", l.where()});
}

void flight_checks(const ScenarioRun& run, const model::Robot& robot, std::vector<Check>& out) {
  const auto& v = run.sim.samples;
  const std::vector<PushLoads> loads =
      push_loads(run.scenario.settings.pushes, robot, v.data(), v.size());
  Worst dE, dvx, dL, dy;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Sample& x = v[i];
    const FlightDrift d =
        flight_drift(v.front().e, x.e, x.t - v.front().t, robot.gravity, loads[i]);
    dE.add(d.energy, x.t);
    dvx.add(d.com_velocity_x, x.t);
    dL.add(d.angular_momentum, x.t);
    dy.add(d.com_height, x.t);
  }
  const std::string none = v.empty() ? "the run has no sample" : "";
  add(out, "flight_energy_drift",
      {"energy drift, relative", dE.value, kFlightDrift, false, "", dE.where()}, none);
  add(out, "flight_com_velocity_drift",
      {"horizontal CoM velocity drift", dvx.value, kFlightDrift, false, "m/s", dvx.where()}, none);
  add(out, "flight_angular_momentum_drift",
      {"angular momentum about the CoM drift", dL.value, kFlightDrift, false, "kg m^2/s",
       dL.where()},
      none);
  add(out, "flight_com_height",
      {"CoM height off its parabola", dy.value, kFlightDrift, false, "m", dy.where()}, none);
}

namespace {

// How far a toe wrench (f_x, f_y, n) (Σ0, n about the toe) is from the ground's cone: the pull
// −f_n, the friction excess |f_t| − μ f_n and the centre of pressure's moment off the sole.
struct ConeViolation {
  double pull, friction, cop;
};
ConeViolation cone_violation(const model::Ground& ground, const model::Vector3& F,
                             const model::Vector2& heel, const model::Vector2& toe, double mu) {
  const auto [surface, s_lo, s_hi] = ground.support(heel, toe);
  const double ft = surface.tangent().dot(F.head<2>()), fn = surface.normal().dot(F.head<2>());
  return {-fn, std::abs(ft) - mu * fn, std::max(F(2) - s_hi * fn, s_lo * fn - F(2))};
}

// Why the run does not cover the whole plan, "" when it does: the checks of the plan's outcome
// (hip advance, steps, flight, back to standing) apply to nothing less. A scenario's duration
// may cut it short.
std::string cut_short(const ScenarioRun& run) {
  const double length = control::plan_length(*run.plan);
  if (!control::cuts_plan(run.scenario.duration, length)) return "";
  return "the scenario's duration (" + format_number(run.scenario.duration) +
         " s) ends the run before the plan's end (" + format_number(length) + " s)";
}

// Every impact of a plan that lands: plastic (|J_c q̇⁺| = 0, no energy gained) and unilateral,
// each held foot's impulse pushing (Λ_y ≥ 0), inside the friction cone and with its centre of
// pressure on the foot; the impulse tolerance is the weight acting for kImpulseTime.
void impact_checks(const ScenarioRun& run, double W, double mu, std::vector<Check>& out) {
  bool lands = false;
  for (const control::GaitPhase& ph : run.plan->phases)
    lands = lands || ph.end == control::PhaseEnd::touchdown;
  Worst residual, gained, pull, fric, cop;
  int impacts = 0;
  for (const Transition& t : run.sim.transitions) {
    if (!t.impact) continue;
    ++impacts;
    residual.add(t.residual, t.t);
    gained.add(t.kinetic_after - t.kinetic_before, t.t);
    for (int j = 0; j < model::kNlegs; ++j) {
      if (!model::contacts_of(t.to).held(j)) continue;
      const ConeViolation v =
          cone_violation(run.plan->ground, t.impulse.segment<3>(3 * j), t.heel[j], t.toe[j], mu);
      const char* foot = j == 0 ? ", foot 1" : ", foot 2";
      pull.add(v.pull, t.t, foot);
      fric.add(v.friction, t.t, foot);
      cop.add(v.cop, t.t, foot);
    }
  }
  // Cut before its first touchdown: not applicable; no impact where the plan lands: the checks
  // fail (NaN) and say so.
  const std::string cut = impacts ? "" : cut_short(run);
  const std::string reason = !lands        ? "the plan has no touchdown"
                             : cut.empty() ? ""
                                           : cut + ", before its first touchdown";
  const double none = std::numeric_limits<double>::quiet_NaN();
  const std::string missing = "no touchdown happened";
  const auto value = [&](const Worst& w) { return impacts ? w.value : none; };
  const auto where = [&](const Worst& w) { return impacts ? w.where() : missing; };
  const double tol = kImpulseTime * W;
  add(out, "impact_residual",
      {"impact |J_c qd+|, max", value(residual), kImpactResidual, false, "m/s", where(residual)},
      reason);
  add(out, "impact_energy_gained",
      {"impact kinetic energy gained, max", value(gained), kImpactEnergy, false, "J",
       where(gained)},
      reason);
  add(out, "impact_pull",
      {"impact normal impulse pulling a foot, worst", impacts ? std::max(0.0, pull.value) : none,
       tol, false, "N s", where(pull)},
      reason);
  add(out, "impact_friction",
      {"impact friction |Lx| - mu Ly, worst", value(fric), tol, false, "N s", where(fric)}, reason);
  add(out, "impact_centre_of_pressure",
      {"impact centre of pressure off the foot, worst moment", value(cop), tol, false, "N m s",
       where(cop)},
      reason);
}

// The plan's phases all ended as planned (each by its kind of end, inside its window); a run
// cut short by the scenario's duration owes only the phases due to end before the cut.
void plan_check(const ScenarioRun& run, std::vector<Check>& out) {
  const control::GaitPlan& plan = *run.plan;
  const bool cut = control::cuts_plan(run.scenario.duration, control::plan_length(plan));
  int owed = 0;
  double planned_end = 0.0;
  for (const control::GaitPhase& ph : plan.phases) {
    planned_end += ph.duration;
    const bool event =
        ph.end == control::PhaseEnd::touchdown || ph.end == control::PhaseEnd::liftoff;
    const double due = planned_end + (event ? control::phase_window(ph) : 0.0);
    if (!cut || due <= run.sim.end_time) ++owed;
  }
  add(out, "phases_ended",
      {"planned phases ended as planned", double(run.sim.phases_ended), double(owed), true,
       "phases", std::to_string(run.sim.phases_ended) + " of " + std::to_string(owed)});
}

}  // namespace

void gait_checks(const ScenarioRun& run, const model::Robot& robot, std::vector<Check>& out) {
  const auto& v = run.sim.samples;
  const control::GaitPlan& plan = *run.plan;
  const double W = robot.weight(), mu = plan.mu;
  Worst neg, fric, cop, drift, track;
  double fy_sum = 0, push_fy_sum = 0;  // over single supports: the stance force's and the pushes'
  int fy_n = 0;
  for (const Sample& x : v) {
    const model::Contacts held = model::contacts_of(x.phase);
    for (int j = 0; j < model::kNlegs; ++j) {
      if (!held.held(j)) continue;
      const ConeViolation c =
          cone_violation(plan.ground, x.F_c.segment<3>(3 * j), x.ankle[j], x.toe[j], mu);
      const char* foot = j == 0 ? ", foot 1" : ", foot 2";
      neg.add(c.pull, x.t, foot);
      fric.add(c.friction, x.t, foot);
      cop.add(c.cop, x.t, foot);
      if (held.count() == 1) {
        fy_sum += x.F_c(3 * j + 1);
        push_fy_sum += push_force(run.scenario.settings.pushes, x.t).y();
        ++fy_n;
      }
    }
    drift.add(x.drift, x.t);
    track.add(x.e_track, x.t);
  }
  add(out, "normal_force",
      {"negative normal force, worst", std::max(0.0, neg.value), kForceFraction * W, false, "N",
       neg.where()});
  add(out, "friction_cone",
      {"friction cone |fx| - mu fy, worst", fric.value, kForceFraction * W, false, "N",
       fric.where()});
  add(out, "centre_of_pressure",
      {"centre of pressure off the foot, worst moment", cop.value, kForceFraction * W, false, "N m",
       cop.where()});
  add(out, "toe_drift",
      {"stance toe drift, max", drift.value, kToeDrift, false, "m", drift.where()});
  add(out, "tracking", {"tracking error, max", track.value, kTracking, false, "m", track.where()});
  plan_check(run, out);
  // In single support the stance foot carries its load, the weight less the stated pushes'
  // upward force, on average only where no flight follows (over a stride with flight it carries
  // weight × stride / stance).
  bool flights = false;
  for (const control::GaitPhase& ph : plan.phases)
    flights = flights || ph.phase == model::Phase::flight;
  const double load = W - push_fy_sum / fy_n;
  add(out, "mean_normal_force",
      {"mean single-support normal force / (weight - push fy) - 1",
       std::abs(fy_sum / fy_n / load - 1.0), kMeanLoadFraction, false, "",
       "mean " + format_number(fy_sum / fy_n) + " N, load " + format_number(load) + " N" +
           (push_fy_sum != 0 ? " (weight " + format_number(W) + " N less the pushes' mean fy " +
                                   format_number(push_fy_sum / fy_n) + " N)"
                             : "")},
      flights ? "the plan has flights: a stance foot carries more than the weight on average"
      : !fy_n ? "the run has no single support"
              : cut_short(run));

  impact_checks(run, W, mu, out);
  const double adv = v.empty() ? 0.0 : v.back().q(0) - v.front().q(0);
  add(out, "hip_advance",
      {"hip advance - planned", std::abs(adv - plan.hip_advance), kHipAdvance, false, "m",
       "advanced " + format_number(adv) + " m"},
      plan.hip_advance <= 0 ? "the plan sets no forward travel of the hip"
      : v.empty()           ? "the run has no sample"
                            : cut_short(run));
}

namespace {

// Walk: single supports alternate legs, one per step (the first from the start).
void alternating_steps(const ScenarioRun& run, std::vector<Check>& out) {
  int steps = 0;
  model::Phase last = model::Phase::flight;
  bool alternate = true;
  const auto single = [&](model::Phase p) {
    if (p != model::Phase::single1 && p != model::Phase::single2) return;
    alternate = alternate && p != last;
    last = p;
    ++steps;
  };
  if (!run.sim.samples.empty()) single(run.sim.samples.front().phase);
  for (const Transition& t : run.sim.transitions) single(t.to);
  add(out, "alternating_steps",
      {"alternating single supports", alternate ? double(steps) : 0.0,
       double(run.scenario.walk.steps), true, "steps", ""},
      cut_short(run));
}

// Jump, run: each flight's time against its phase's planned duration, the shortest at least
// kFlightTimeShortest of it; a plan whose flights never began has a shortest of none (0).
void flight_times(const ScenarioRun& run, std::vector<Check>& out) {
  const control::GaitPlan& plan = *run.plan;
  double shortest = std::numeric_limits<double>::infinity(), t_up = 0, time = 0, planned = 0;
  const Transition* up = nullptr;
  for (const Transition& t : run.sim.transitions) {
    if (t.to == model::Phase::flight && t.plan_index >= 0) up = &t;
    if (t.from != model::Phase::flight || !up) continue;
    const double T = plan.phases[up->plan_index].duration;
    if ((t.t - up->t) / T < shortest) {
      shortest = (t.t - up->t) / T;
      t_up = up->t;
      time = t.t - up->t;
      planned = T;
    }
    up = nullptr;
  }
  const bool flew = std::isfinite(shortest);
  const std::string detail = flew ? "flight " + format_number(time) + " s, plan " +
                                        format_number(planned) + " s (" +
                                        at(t_up, ", its lift-off") + ")"
                                  : "no flight";
  add(out, "flight_time",
      {"flight time / planned, shortest", flew ? shortest : 0.0, kFlightTimeShortest, true, "",
       detail},
      cut_short(run));
}

// Calls FN(samples, count, loads) for each flight's samples (consecutive), with the stated pushes'
// loads from its first sample to each (push_loads.hpp).
template <class Fn>
void for_each_flight(const ScenarioRun& run, const model::Robot& robot, Fn fn) {
  const auto& v = run.sim.samples;
  for (std::size_t i = 0; i < v.size();) {
    if (v[i].phase != model::Phase::flight) {
      ++i;
      continue;
    }
    std::size_t n = 1;
    while (i + n < v.size() && v[i + n].phase == model::Phase::flight) ++n;
    fn(&v[i], n, push_loads(run.scenario.settings.pushes, robot, &v[i], n));
    i += n;
  }
}

// In each flight the linear momentum follows gravity and the pushes' impulse, and L about the CoM
// changes by the pushes' moment only (from the flight's first sample).
void flight_momentum(const ScenarioRun& run, const model::Robot& robot, std::vector<Check>& out) {
  Worst dp, dL;
  bool flew = false;
  const double M = robot.total_mass();
  for_each_flight(run, robot, [&](const Sample* f, std::size_t n, const auto& loads) {
    flew = true;
    for (std::size_t i = 0; i < n; ++i) {
      const Sample& x = f[i];
      const double t = x.t - f->t;
      const model::Vector2 p = f->e.linear_momentum + t * model::Vector2(0, -M * robot.gravity) +
                               M * loads[i].com_velocity;
      dp.add((x.e.linear_momentum - p).norm(), x.t);
      dL.add(std::abs(x.e.angular_momentum - f->e.angular_momentum - loads[i].angular_momentum),
             x.t);
    }
  });
  // No flight sample: nothing to measure (a whole plan without flight fails its flight time).
  const std::string no_flight = flew ? "" : "the run has no flight sample";
  add(out, "flight_linear_momentum",
      {"flight: linear momentum off gravity's and the pushes' line", dp.value, kFlightDrift, false,
       "N s", dp.where()},
      no_flight);
  add(out, "flight_angular_momentum",
      {"flight: angular momentum about the CoM drift", dL.value, kFlightDrift, false, "kg m^2/s",
       dL.where()},
      no_flight);
}

// Run: the strides (a single support, then a flight) alternate legs, none is a double support
// before the last landing, and the CoM's mean speed from the start to the touchdown that ends the
// last running stride is the plan's (kRunSpeedFraction).
void run_strides(const ScenarioRun& run, std::vector<Check>& out) {
  const control::GaitPlan& plan = *run.plan;
  int strides = 0, doubles = 0;
  bool alternate = true;
  model::Phase last = model::Phase::flight;
  double running_end = -1;
  for (const Transition& t : run.sim.transitions) {
    if (t.to == model::Phase::flight) {
      alternate = alternate && t.from != last;
      last = t.from;
      ++strides;
    } else if (t.from == model::Phase::flight && strides == plan.running_strides) {
      running_end = t.t;
    }
    doubles += t.to == model::Phase::double_support && strides < plan.strides;
  }
  const std::string cut = cut_short(run);
  add(out, "alternating_strides",
      {"strides alternating single support and flight", alternate ? double(strides) : 0.0,
       double(plan.strides), true, "strides", alternate ? "" : "two strides on the same leg"},
      cut);
  add(out, "early_double_supports",
      {"double supports before the last landing", double(doubles), 0.0, false, "", ""});
  // The CoM's advance from the first sample to the last one at or before running_end.
  const auto& v = run.sim.samples;
  const auto end = std::upper_bound(v.begin(), v.end(), running_end,
                                    [](double t, const Sample& x) { return t < x.t; });
  double speed = 0.0;
  if (end != v.begin() && std::prev(end)->t > 0)
    speed = (std::prev(end)->e.com.x() - v.front().e.com.x()) / (std::prev(end)->t - v.front().t);
  char range[64];
  std::snprintf(range, sizeof range, " ± %g %%", 100 * kRunSpeedFraction);
  add(out, "running_speed",
      {"mean CoM speed over the running strides / planned - 1",
       std::abs(speed / plan.running_speed - 1), kRunSpeedFraction, false, "",
       "mean speed " + format_number(speed) + " m/s, plan " + format_number(plan.running_speed) +
           " m/s" + range +
           (running_end < 0 ? ", the running strides did not end"
                            : " (" + at(running_end, ", their end") + ")")},
      cut);
}

// In each flight the CoM on the parabola of the flight's first sample, displaced by the pushes.
void flight_parabola(const ScenarioRun& run, const model::Robot& robot, std::vector<Check>& out) {
  Worst off;
  for_each_flight(run, robot, [&](const Sample* f, std::size_t n, const auto& loads) {
    for (std::size_t i = 0; i < n; ++i)
      off.add(flight_drift(f->e, f[i].e, f[i].t - f->t, robot.gravity, loads[i]).com_position,
              f[i].t);
  });
  add(out, "flight_parabola",
      {"flight: CoM off its parabola", off.value, kFlightDrift, false, "m", off.where()},
      off.what ? "" : "the run has no flight sample");
}

// The plan's end: the hip at its standing height above the ground under the feet, at rest.
void back_to_standing(const ScenarioRun& run, std::vector<Check>& out) {
  const auto& v = run.sim.samples;
  const double stand_height = run.plan->stand_height;
  double off = 0.0;
  if (!v.empty()) {
    const Sample& end = v.back();
    const double ground_y =
        0.5 * (run.plan->ground.height(end.toe[0].x()) + run.plan->ground.height(end.toe[1].x()));
    off = std::max(std::abs(end.q(1) - ground_y - stand_height), end.qd.cwiseAbs().maxCoeff());
  }
  add(out, "back_to_standing",
      {"back to standing: hip height and velocity error", off, kStanding, false, "",
       v.empty() ? "" : at(v.back().t)},
      stand_height <= 0 ? "the plan sets no standing height at its end"
      : v.empty()       ? "the run has no sample"
                        : cut_short(run));
}

}  // namespace

void walk_checks(const ScenarioRun& run, const model::Robot& robot, std::vector<Check>& out) {
  gait_checks(run, robot, out);
  alternating_steps(run, out);
}

void jump_checks(const ScenarioRun& run, const model::Robot& robot, std::vector<Check>& out) {
  gait_checks(run, robot, out);
  flight_times(run, out);
  flight_momentum(run, robot, out);
  back_to_standing(run, out);
}

void run_checks(const ScenarioRun& run, const model::Robot& robot, std::vector<Check>& out) {
  gait_checks(run, robot, out);
  run_strides(run, out);
  flight_times(run, out);
  flight_parabola(run, robot, out);
  flight_momentum(run, robot, out);
  back_to_standing(run, out);
}

void phase_checks(const ScenarioRun& run, const model::Robot& robot, std::vector<Check>& out) {
  gait_checks(run, robot, out);
  flight_momentum(run, robot, out);
  back_to_standing(run, out);
}

namespace {

std::string with_unit(double x, const std::string& unit) {
  return unit.empty() ? format_number(x) : format_number(x) + " " + unit;
}

}  // namespace

std::string format_number(double x) {
  if (std::isnan(x)) return "NaN";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[32];
  const double a = std::abs(x);
  std::snprintf(buf, sizeof buf, a != 0 && (a < 1e-3 || a >= 1e5) ? "%.3e" : "%.4g", x);
  return buf;
}

std::string value_text(const Check& c) {
  return with_unit(c.value, c.unit);
}

std::string condition_text(const Check& c) {
  return std::string(c.at_least ? "≥ " : "≤ ") + with_unit(c.threshold, c.unit);
}

std::string failure_message(const Check& c) {
  if (c.pass()) return "";
  std::string out =
      with_unit(c.value, c.unit) + (c.at_least ? " < " : " > ") + with_unit(c.threshold, c.unit);
  if (std::isnan(c.value)) out = "value is NaN (threshold " + condition_text(c) + ")";
  if (!c.detail.empty()) out += " (" + c.detail + ")";
  return out;
}

const Check* find_check(const std::vector<Check>& checks, const std::string& id) {
  const auto it = std::ranges::find(checks, id, &Check::id);
  return it == checks.end() ? nullptr : &*it;
}

double check_margin(const Check& c) {
  if (!c.applicable) return std::numeric_limits<double>::quiet_NaN();
  return c.at_least ? c.value - c.threshold : c.threshold - c.value;
}

std::vector<Check> physics_checks(const ScenarioRun& run, const model::Robot& robot) {
  std::vector<Check> out;
  // The simulator stops at the first sign of divergence (a state not finite, drift, saturation,
  // a singular contact system, its budget of steps spent): the run then fails, whatever its
  // samples up to there show.
  const KindInfo& kind = kind_info(run.scenario.kind);
  add(out, "run_completed",
      {"run completed", run.sim.failure.empty() ? 1.0 : 0.0, 1.0, true, "", run.sim.failure});
  kind.checks(run, robot, out);
  return out;
}

}  // namespace biped9::sim
