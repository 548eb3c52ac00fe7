#include "sim/scenario.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <sstream>

#include "io/input_error.hpp"
#include "io/json_fields.hpp"
#include "sim/robot_file.hpp"

namespace biped9::sim {

using io::JsonFields;

namespace {

Scenario builtin(const std::string& name) {
  Scenario s;
  s.name = name;
  s.q0 << 0.0, 2.0, 0.1, 0.3, -0.6, 0.2, -0.4, -0.3, 0.1;
  s.qd0 << 0.5, 4.9, 0.3, 1.0, -1.0, 0.5, -1.0, 0.5, 0.3;
  s.torso_q0 << 20.0, 20.0, std::numbers::pi / 4;
  s.torso_nu0 << 0.2, 2.0, 0.001;
  if (name == "torso" || name == "torso-offset") {
    s.kind = ScenarioKind::torso;
    s.duration = 5.0;
    s.torso = model::Torso::table1(model::Vector2(0.0, name == "torso" ? 0.0 : 0.21));
    s.settings.integrator = {Method::dopri5, 1e-2, 1e-13, 1e-13};
  } else if (name == "flight") {
    s.kind = ScenarioKind::flight;
    s.duration = 1.0;
    s.settings.integrator = {Method::dopri5, 1e-2, 1e-12, 1e-12};
  } else if (name == "step") {
    s.kind = ScenarioKind::step;
  } else if (name == "walk") {
    s.kind = ScenarioKind::walk;
  } else if (name == "jump") {
    s.kind = ScenarioKind::jump;
  } else {
    throw InputError(name +
                     ": is neither a built-in scenario (torso, torso-offset, flight, step, walk, "
                     "jump) nor a readable file");
  }
  return s;
}

ScenarioKind kind_of(const JsonFields& f) {
  const std::string k = f.text("kind");
  if (k == "torso") return ScenarioKind::torso;
  if (k == "flight") return ScenarioKind::flight;
  if (k == "step") return ScenarioKind::step;
  if (k == "walk") return ScenarioKind::walk;
  if (k == "jump") return ScenarioKind::jump;
  f.fail("kind", "must be one of torso, flight, step, walk, jump (got '" + k + "')");
}

const char* kind_name(ScenarioKind k) {
  switch (k) {
    case ScenarioKind::torso:
      return "torso";
    case ScenarioKind::flight:
      return "flight";
    case ScenarioKind::step:
      return "step";
    case ScenarioKind::walk:
      return "walk";
    case ScenarioKind::jump:
      return "jump";
  }
  return "?";
}

}  // namespace

std::vector<GaitField> gait_fields(Scenario& s) {
  switch (s.kind) {
    case ScenarioKind::step:
      return {{"step_length", &s.step.step_length, false},
              {"hip_height", &s.step.hip_height, false},
              {"step_time", &s.step.duration, false},
              {"clearance", &s.step.clearance, true},
              {"touchdown_speed", &s.step.touchdown_speed, false},
              {"mu", &s.step.mu, true}};
    case ScenarioKind::walk:
      return {{"step_length", &s.walk.step_length, false},
              {"hip_height", &s.walk.hip_height, false},
              {"single_support", &s.walk.single_support, false},
              {"double_support", &s.walk.double_support, false},
              {"stop", &s.walk.stop, false},
              {"settle", &s.walk.settle, true},
              {"clearance", &s.walk.clearance, true},
              {"touchdown_speed", &s.walk.touchdown_speed, false},
              {"mu", &s.walk.mu, true}};
    case ScenarioKind::jump:
      return {{"stand_height", &s.jump.stand_height, false},
              {"crouch_height", &s.jump.crouch_height, false},
              {"takeoff_height", &s.jump.takeoff_height, false},
              {"takeoff_speed", &s.jump.takeoff_speed, false},
              {"crouch_time", &s.jump.crouch_time, false},
              {"push_time", &s.jump.push_time, false},
              {"tuck", &s.jump.tuck, true},
              {"tuck_time", &s.jump.tuck_time, false},
              {"land_time", &s.jump.land_time, false},
              {"settle", &s.jump.settle, true},
              {"mu", &s.jump.mu, true}};
    default:
      return {};
  }
}

namespace {

void read_params(const JsonFields& f, const std::vector<GaitField>& params) {
  for (const GaitField& p : params)
    if (f.has(p.key)) *p.value = p.zero_ok ? f.non_negative(p.key) : f.positive(p.key);
}

double positive_at_most(const JsonFields& f, const char* key, double max) {
  const double x = f.positive(key);
  if (x > max)
    f.fail(key, "must be at most " + nlohmann::json(max).dump() + " (got " +
                    nlohmann::json(x).dump() + ")");
  return x;
}

void read_integrator(const JsonFields& f, SimSettings& s) {
  if (!f.has("integrator")) return;
  const JsonFields i = f.child("integrator");
  const std::string m = i.text_or("method", s.integrator.method == Method::rk4 ? "rk4" : "dopri5");
  if (m != "rk4" && m != "dopri5") i.fail("method", "must be rk4 or dopri5 (got '" + m + "')");
  s.integrator.method = m == "rk4" ? Method::rk4 : Method::dopri5;
  s.integrator.dt = i.has("dt") ? i.in_range("dt", kMinStepDt, 1.0) : s.integrator.dt;
  s.integrator.abs_tol =
      i.has("abs_tol") ? i.in_range("abs_tol", kMinTolerance, 1.0) : s.integrator.abs_tol;
  s.integrator.rel_tol =
      i.has("rel_tol") ? i.in_range("rel_tol", kMinTolerance, 1.0) : s.integrator.rel_tol;
  i.reject_unknown();
}

// The ground of a gait scenario; the other kinds have none.
void read_ground(const JsonFields& f, Scenario& s) {
  if (gait_fields(s).empty()) f.fail("ground", "applies only to gait scenarios (step, walk, jump)");
  const std::vector<model::Vector2> points = f.points("ground");
  if (const std::string why = ground_problem(points); !why.empty()) f.fail("ground", why);
  s.ground = Ground(points);
}

// "pushes": [{"t", "duration", "force": [fx, fy]}], each within the longest run.
std::vector<Push> read_pushes(const JsonFields& f) {
  std::vector<Push> out;
  if (!f.has("pushes")) return out;
  const std::size_t n = f.array("pushes", kMaxPushes).size();
  for (std::size_t i = 0; i < n; ++i) {
    const JsonFields p = f.element("pushes", i);
    Push push;
    push.t = p.in_range("t", 0.0, kMaxDuration);
    push.duration = positive_at_most(p, "duration", kMaxDuration);
    push.force = p.vector("force", 2);
    p.reject_unknown();
    out.push_back(push);
  }
  return out;
}

}  // namespace

std::string name_problem(const std::string& name) {
  if (name.empty()) return "must not be empty";
  if (name.size() > kMaxNameLength)
    return "must be at most " + std::to_string(kMaxNameLength) + " characters (got " +
           std::to_string(name.size()) + "): it names output files";
  for (const char c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '_' && c != '-')
      return "must hold only letters, digits, '.', '_' and '-', characters safe in a file name "
             "(got '" +
             std::string(1, c) + "')";
  if (name.front() == '.') return "must not start with '.' (it names output files: a hidden one)";
  return "";
}

const std::vector<std::string>& builtin_scenarios() {
  static const std::vector<std::string> names = {"torso", "torso-offset", "flight",
                                                 "step",  "walk",         "jump"};
  return names;
}

Scenario find_scenario(const std::string& name_or_file) {
  for (const auto& n : builtin_scenarios())
    if (n == name_or_file) return builtin(n);
  if (std::filesystem::is_regular_file(name_or_file)) return load_scenario(name_or_file);
  return builtin(name_or_file);  // throws with the list of names
}

namespace {

Scenario scenario_of(const nlohmann::json& j, const std::string& file) {
  const JsonFields f(j, file, "");
  const ScenarioKind kind = kind_of(f);
  Scenario s = builtin(kind == ScenarioKind::torso ? "torso" : kind_name(kind));
  s.name = f.text_or("name", std::filesystem::path(file).stem().string());
  if (f.has("name"))
    if (const std::string why = name_problem(s.name); !why.empty()) f.fail("name", why);
  s.source = file;
  if (f.has("duration")) s.duration = positive_at_most(f, "duration", kMaxDuration);
  if (f.has("output_dt")) s.settings.output_dt = f.in_range("output_dt", kMinOutputDt, 1.0);
  if (f.has("baumgarte")) s.settings.baumgarte = positive_at_most(f, "baumgarte", kMaxBaumgarte);
  read_integrator(f, s.settings);
  if (f.has("ground")) read_ground(f, s);
  switch (kind) {
    case ScenarioKind::torso: {
      s.torso.mass = f.has("mass") ? f.positive("mass") : s.torso.mass;
      s.torso.inertia = f.has("inertia") ? f.positive("inertia") : s.torso.inertia;
      if (f.has("com")) s.torso.r_cv = f.vector("com", 2);
      if (f.has("q0")) s.torso_q0 = f.vector("q0", 3);
      if (f.has("nu0")) s.torso_nu0 = f.vector("nu0", 3);
      break;
    }
    case ScenarioKind::flight:
      if (f.has("q0")) s.q0 = f.vector("q0", model::kNq);
      if (f.has("qd0")) s.qd0 = f.vector("qd0", model::kNq);
      break;
    case ScenarioKind::step:
    case ScenarioKind::walk:
    case ScenarioKind::jump:
      if (kind == ScenarioKind::walk && f.has("steps")) s.walk.steps = f.count("steps", 1, 1000);
      read_params(f, gait_fields(s));
      s.settings.pushes = read_pushes(f);
      break;
  }
  f.reject_unknown();
  return s;
}

}  // namespace

Scenario load_scenario(const std::string& file) {
  return scenario_of(JsonFields::parse_file(file), file);
}

Scenario load_scenario_text(const std::string& text, const std::string& name) {
  return scenario_of(JsonFields::parse_text(text, name), name);
}

namespace {

GaitPlan plan_kind(const Scenario& s, const model::Robot& robot, const std::string& where) {
  switch (s.kind) {
    case ScenarioKind::step:
      return plan_step(robot, s.step, where, s.ground);
    case ScenarioKind::walk:
      return plan_walk(robot, s.walk, where, s.ground);
    case ScenarioKind::jump:
      return plan_jump(robot, s.jump, where, s.ground);
    default:
      throw InputError(where + ": not a gait scenario");
  }
}

std::string number(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

// The fields of an unreachable plan that make it so: of the scenario's fields and the robot's
// that differ from their defaults, those that alone, set back to the default, make the plan
// reachable; if none does alone, all of them together.
std::string unreachable_because(const Scenario& s, const model::Robot& robot,
                                const std::string& where) {
  struct Changed {
    std::string name, value, base;
    double* field;
    double default_value;
  };
  Scenario trial = s, base = builtin(kind_name(s.kind));
  model::Robot robot_trial = robot, table2 = model::Robot::table2();
  std::vector<Changed> changed;
  const std::vector<GaitField> p = gait_fields(trial), p0 = gait_fields(base);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (*p[i].value != *p0[i].value)
      changed.push_back(
          {p[i].key, number(*p[i].value), number(*p0[i].value), p[i].value, *p0[i].value});
  const auto r = robot_fields(robot_trial), r0 = robot_fields(table2);
  for (std::size_t i = 0; i < r.size(); ++i)
    if (*r[i].second != *r0[i].second)
      changed.push_back({"the robot's " + r[i].first, number(*r[i].second),
                         "Table II's " + number(*r0[i].second), r[i].second, *r0[i].second});
  const auto reachable = [&] {
    try {
      plan_kind(trial, robot_trial, where);
      return true;
    } catch (const std::runtime_error&) {
      return false;
    }
  };
  std::string alone, together;
  // The ground profile, against the flat floor.
  if (!s.ground.points().empty()) {
    trial.ground = Ground();
    if (reachable()) alone = "ground (reachable on the flat floor)";
    trial.ground = s.ground;
    together = "ground";
  }
  for (Changed& c : changed) {
    const double value = *c.field;
    *c.field = c.default_value;
    if (reachable())
      alone += (alone.empty() ? "" : "; ") + c.name + " = " + c.value + " (reachable with " +
               c.base + ")";
    *c.field = value;
    together += (together.empty() ? "" : ", ") + c.name + " = " + c.value;
  }
  if (!alone.empty()) return alone;
  if (!together.empty()) return together + " (together; no one of them alone)";
  return "the default plan";
}

// The plan, its duration not checked; an unreachable one refused with the fields to blame.
GaitPlan gait_plan(const Scenario& s, const model::Robot& robot, const std::string& where) {
  try {
    return plan_kind(s, robot, where);
  } catch (const UnreachablePlan& e) {
    throw InputError(where + ": " + unreachable_because(s, robot, where) +
                     ": the plan is unreachable: " + e.what());
  }
}

double length_of(const GaitPlan& plan) {
  double length = 0.0;
  for (const GaitPhase& ph : plan.phases) length += ph.duration;
  return length;
}

}  // namespace

GaitPlan plan_of(const Scenario& s, const model::Robot& robot) {
  const std::string& where = s.source.empty() ? s.name : s.source;
  GaitPlan plan = gait_plan(s, robot, where);
  const double length = length_of(plan);
  char text[128];
  if (s.duration == 0.0 && length > kMaxDuration) {
    std::snprintf(text, sizeof text,
                  ": the plan lasts %g s, more than %g s (set a shorter duration)", length,
                  kMaxDuration);
    throw InputError(where + text);
  }
  if (longer_than_plan(s.duration, length)) {
    std::snprintf(text, sizeof text, ": duration: %g s is longer than the plan (%g s)", s.duration,
                  length);
    throw InputError(where + text);
  }
  return plan;
}

double plan_length(const Scenario& s, const model::Robot& robot) {
  return length_of(gait_plan(s, robot, s.source.empty() ? s.name : s.source));
}

}  // namespace biped9::sim
