// Contact forces of held feet (docs/CONVENTIONS.md "Contact") in the frame (t, n) of the ground
// surface the sole lies on (ground.hpp, Ground::support): f_n = n · f ≥ 0, |t · f| ≤ μ f_n, and
// the centre of pressure toe + s t on the supported part [s_lo, s_hi] of the sole, n ∈ [s_lo f_n,
// s_hi f_n] (the linear form, defined as f_n → 0; on flat ground s_lo = x_ankle − x_toe, s_hi = 0).
// Flight: E, ċ_x, L about the CoM constant and the CoM on its parabola. Torso: Kirchhoff against
// Lagrange and both against the closed form.
#include "sim/checks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <limits>

#include "sim/flight_drift.hpp"
#include "sim/impact.hpp"

namespace biped9::sim {
namespace {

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
      {"Kirchhoff-Lagrange position gap (Fig. 5)", gap.value, 1e-9, false, "m", gap.where()});
  add(out, "kirchhoff_closed_form",
      {"Kirchhoff vs closed form", k.value, 1e-9, false, "m", k.where()});
  add(out, "lagrange_closed_form",
      {"Lagrange vs closed form", l.value, 1e-9, false, "m", l.where()});
}

void flight_checks(const ScenarioRun& run, const model::Robot& robot, std::vector<Check>& out) {
  const auto& v = run.sim.samples;
  Worst dE, dvx, dL, dy;
  for (const Sample& x : v) {
    const FlightDrift d = flight_drift(v.front().e, x.e, x.t - v.front().t, robot.gravity);
    dE.add(d.energy, x.t);
    dvx.add(d.com_velocity_x, x.t);
    dL.add(d.angular_momentum, x.t);
    dy.add(d.com_height, x.t);
  }
  const std::string none = v.empty() ? "the run has no sample" : "";
  add(out, "flight_energy_drift", {"energy drift, relative", dE.value, 1e-8, false, "", dE.where()},
      none);
  add(out, "flight_com_velocity_drift",
      {"horizontal CoM velocity drift", dvx.value, 1e-8, false, "m/s", dvx.where()}, none);
  add(out, "flight_angular_momentum_drift",
      {"angular momentum about the CoM drift", dL.value, 1e-8, false, "kg m^2/s", dL.where()},
      none);
  add(out, "flight_com_height",
      {"CoM height off its parabola", dy.value, 1e-8, false, "m", dy.where()}, none);
}

namespace {

// How far a toe wrench (f_x, f_y, n) (Σ0, n about the toe) is from the ground's cone: the pull
// −f_n, the friction excess |f_t| − μ f_n and the centre of pressure's moment off the sole.
struct ConeViolation {
  double pull, friction, cop;
};
ConeViolation cone_violation(const Ground& ground, const model::Vector3& F,
                             const model::Vector2& heel, const model::Vector2& toe, double mu) {
  const auto [surface, s_lo, s_hi] = ground.support(heel, toe);
  const double ft = surface.tangent().dot(F.head<2>()), fn = surface.normal().dot(F.head<2>());
  return {-fn, std::abs(ft) - mu * fn, std::max(F(2) - s_hi * fn, s_lo * fn - F(2))};
}

// Why the run does not cover the whole plan, "" when it does: the checks of the plan's outcome
// (hip advance, steps, flight, back to standing) apply to nothing less. A scenario's duration
// may cut it short.
std::string cut_short(const ScenarioRun& run) {
  const double length = plan_length(*run.plan);
  if (!cuts_plan(run.scenario.duration, length)) return "";
  return "the scenario's duration (" + format_number(run.scenario.duration) +
         " s) ends the run before the plan's end (" + format_number(length) + " s)";
}

// Every impact of a plan that lands: plastic (|J_c q̇⁺| = 0, no energy gained) and unilateral,
// each held foot's impulse pushing (Λ_y ≥ 0), inside the friction cone and with its centre of
// pressure on the foot; the impulse tolerance is the weight acting for kImpulseTime.
void impact_checks(const ScenarioRun& run, double W, double mu, std::vector<Check>& out) {
  bool lands = false;
  for (const GaitPhase& ph : run.plan->phases) lands = lands || ph.end == PhaseEnd::touchdown;
  Worst residual, gained, pull, fric, cop;
  int impacts = 0;
  for (const Transition& t : run.sim.transitions) {
    if (!t.impact) continue;
    ++impacts;
    residual.add(t.residual, t.t);
    gained.add(t.kinetic_after - t.kinetic_before, t.t);
    for (int j = 0; j < model::kNlegs; ++j) {
      if (!contacts_of(t.to).held(j)) continue;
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
      {"impact |J_c qd+|, max", value(residual), 1e-10, false, "m/s", where(residual)}, reason);
  add(out, "impact_energy_gained",
      {"impact kinetic energy gained, max", value(gained), 1e-9, false, "J", where(gained)},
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
  const GaitPlan& plan = *run.plan;
  const bool cut = cuts_plan(run.scenario.duration, plan_length(plan));
  int owed = 0;
  double planned_end = 0.0;
  for (const GaitPhase& ph : plan.phases) {
    planned_end += ph.duration;
    const bool event = ph.end == PhaseEnd::touchdown || ph.end == PhaseEnd::liftoff;
    const double due = planned_end + (event ? phase_window(ph) : 0.0);
    if (!cut || due <= run.sim.end_time) ++owed;
  }
  add(out, "phases_ended",
      {"planned phases ended as planned", double(run.sim.phases_ended), double(owed), true,
       "phases", std::to_string(run.sim.phases_ended) + " of " + std::to_string(owed)});
}

}  // namespace

void gait_checks(const ScenarioRun& run, const model::Robot& robot, std::vector<Check>& out) {
  const auto& v = run.sim.samples;
  const GaitPlan& plan = *run.plan;
  const double W = robot.weight(), mu = plan.mu;
  Worst neg, fric, cop, drift, track;
  double fy_sum = 0;
  int fy_n = 0;
  for (const Sample& x : v) {
    const model::Contacts held = contacts_of(x.phase);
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
        ++fy_n;
      }
    }
    drift.add(x.drift, x.t);
    track.add(x.e_track, x.t);
  }
  add(out, "normal_force",
      {"negative normal force, worst", std::max(0.0, neg.value), 1e-6 * W, false, "N",
       neg.where()});
  add(out, "friction_cone",
      {"friction cone |fx| - mu fy, worst", fric.value, 1e-6 * W, false, "N", fric.where()});
  add(out, "centre_of_pressure",
      {"centre of pressure off the foot, worst moment", cop.value, 1e-6 * W, false, "N m",
       cop.where()});
  add(out, "toe_drift", {"stance toe drift, max", drift.value, 1e-6, false, "m", drift.where()});
  add(out, "tracking", {"tracking error, max", track.value, 1e-3, false, "m", track.where()});
  plan_check(run, out);
  // In single support the stance foot carries the weight on average only where no flight
  // follows (over a stride with flight it carries weight × stride / stance).
  bool flights = false;
  for (const GaitPhase& ph : plan.phases) flights = flights || ph.phase == Phase::flight;
  add(out, "mean_normal_force",
      {"mean single-support normal force / weight - 1", std::abs(fy_sum / fy_n / W - 1.0), 0.02,
       false, "", "mean " + format_number(fy_sum / fy_n) + " N"},
      flights ? "the plan has flights: a stance foot carries more than the weight on average"
      : !fy_n ? "the run has no single support"
              : cut_short(run));

  impact_checks(run, W, mu, out);
  const double adv = v.empty() ? 0.0 : v.back().q(0) - v.front().q(0);
  add(out, "hip_advance",
      {"hip advance - planned", std::abs(adv - plan.hip_advance), 1e-6, false, "m",
       "advanced " + format_number(adv) + " m"},
      plan.hip_advance <= 0 ? "the plan sets no forward travel of the hip"
      : v.empty()           ? "the run has no sample"
                            : cut_short(run));
}

namespace {

// Walk: single supports alternate legs, one per step (the first from the start).
void alternating_steps(const ScenarioRun& run, std::vector<Check>& out) {
  int steps = 0;
  Phase last = Phase::flight;
  bool alternate = true;
  const auto single = [&](Phase p) {
    if (p != Phase::single1 && p != Phase::single2) return;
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

// Jump: a flight of at least 0.1 s.
void flight_time(const ScenarioRun& run, std::vector<Check>& out) {
  double t_up = -1, t_down = -1;
  for (const Transition& t : run.sim.transitions) {
    if (t.to == Phase::flight) t_up = t.t;
    if (t.from == Phase::flight) t_down = t.t;
  }
  add(out, "flight_time",
      {"flight time", t_down > t_up && t_up >= 0 ? t_down - t_up : 0.0, 0.1, true, "s", ""},
      cut_short(run));
}

// In each flight the linear momentum follows gravity and L stays constant (from the flight's
// first sample).
void flight_momentum(const ScenarioRun& run, const model::Robot& robot, std::vector<Check>& out) {
  const auto& v = run.sim.samples;
  Worst dp, dL;
  const Sample* first = nullptr;
  bool flew = false;
  const double M = robot.total_mass();
  for (const Sample& x : v) {
    if (x.phase != Phase::flight) {
      first = nullptr;
      continue;
    }
    if (!first) first = &x;
    flew = true;
    const double t = x.t - first->t;
    const model::Vector2 p = first->e.linear_momentum + t * model::Vector2(0, -M * robot.gravity);
    dp.add((x.e.linear_momentum - p).norm(), x.t);
    dL.add(std::abs(x.e.angular_momentum - first->e.angular_momentum), x.t);
  }
  // No flight sample: nothing to measure (a whole plan without flight fails its flight time).
  const std::string no_flight = flew ? "" : "the run has no flight sample";
  add(out, "flight_linear_momentum",
      {"flight: linear momentum off gravity's line", dp.value, 1e-8, false, "N s", dp.where()},
      no_flight);
  add(out, "flight_angular_momentum",
      {"flight: angular momentum about the CoM drift", dL.value, 1e-8, false, "kg m^2/s",
       dL.where()},
      no_flight);
}

// What makes a run: flights of at least kRunMinFlight and, over the running strides, a mean hip
// speed of at least kRunMinSpeed.
constexpr double kRunMinFlight = 0.06, kRunMinSpeed = 1.5;  // s, m/s

// Run: the strides (a single support, then a flight) alternate legs, none is a double support
// before the last landing, the shortest flight, and the hip's mean speed from the start to the
// touchdown that ends the last running stride.
void run_strides(const ScenarioRun& run, std::vector<Check>& out) {
  const GaitPlan& plan = *run.plan;
  int strides = 0, doubles = 0;
  bool alternate = true;
  Phase last = Phase::flight;
  double t_up = -1, shortest = std::numeric_limits<double>::infinity(), running_end = -1;
  for (const Transition& t : run.sim.transitions) {
    if (t.to == Phase::flight) {
      alternate = alternate && t.from != last;
      last = t.from;
      ++strides;
      t_up = t.t;
    } else if (t.from == Phase::flight && t_up >= 0) {
      shortest = std::min(shortest, t.t - t_up);
      if (strides == plan.running_strides) running_end = t.t;
    }
    doubles += t.to == Phase::double_support && strides < plan.strides;
  }
  const std::string cut = cut_short(run);
  add(out, "alternating_strides",
      {"strides alternating single support and flight", alternate ? double(strides) : 0.0,
       double(plan.strides), true, "strides", alternate ? "" : "two strides on the same leg"},
      cut);
  add(out, "early_double_supports",
      {"double supports before the last landing", double(doubles), 0.0, false, "", ""});
  add(out, "shortest_flight",
      {"shortest flight", strides ? shortest : 0.0, kRunMinFlight, true, "s", ""}, cut);
  // The hip's advance from the first sample to the last one at or before running_end.
  const auto& v = run.sim.samples;
  const auto end = std::upper_bound(v.begin(), v.end(), running_end,
                                    [](double t, const Sample& x) { return t < x.t; });
  double speed = 0.0;
  if (end != v.begin() && std::prev(end)->t > 0)
    speed = (std::prev(end)->q(0) - v.front().q(0)) / (std::prev(end)->t - v.front().t);
  add(out, "running_speed",
      {"mean hip speed over the running strides", speed, kRunMinSpeed, true, "m/s",
       running_end < 0 ? "the running strides did not end" : at(running_end, ", their end")},
      cut);
}

// In each flight the CoM on the parabola of the flight's first sample.
void flight_parabola(const ScenarioRun& run, const model::Robot& robot, std::vector<Check>& out) {
  Worst off;
  const Sample* first = nullptr;
  for (const Sample& x : run.sim.samples) {
    if (x.phase != Phase::flight) {
      first = nullptr;
      continue;
    }
    if (!first) first = &x;
    off.add(flight_drift(first->e, x.e, x.t - first->t, robot.gravity).com_position, x.t);
  }
  add(out, "flight_parabola",
      {"flight: CoM off its parabola", off.value, 1e-8, false, "m", off.where()},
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
      {"back to standing: hip height and velocity error", off, 1e-3, false, "",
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
  flight_time(run, out);
  flight_momentum(run, robot, out);
  back_to_standing(run, out);
}

void run_checks(const ScenarioRun& run, const model::Robot& robot, std::vector<Check>& out) {
  gait_checks(run, robot, out);
  run_strides(run, out);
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
