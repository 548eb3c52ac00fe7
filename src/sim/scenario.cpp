#include "sim/scenario.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <numbers>
#include <sstream>

#include "io/input_error.hpp"
#include "io/json_fields.hpp"
#include "sim/robot_file.hpp"

namespace biped9::sim {

using io::JsonFields;

namespace {

Scenario scenario_of(const nlohmann::json& j, const std::string& file);

// What every scenario starts from (the flight's and the torso's initial states).
Scenario common_defaults(const std::string& name) {
  Scenario s;
  s.name = name;
  s.q0 << 0.0, 2.0, 0.1, 0.3, -0.6, 0.2, -0.4, -0.3, 0.1;
  s.qd0 << 0.5, 4.9, 0.3, 1.0, -1.0, 0.5, -1.0, 0.5, 0.3;
  s.torso_q0 << 20.0, 20.0, std::numbers::pi / 4;
  s.torso_nu0 << 0.2, 2.0, 0.001;
  return s;
}

Scenario builtin(const std::string& name) {
  Scenario s = common_defaults(name);
  for (const BuiltinScenario& b : builtin_table())
    if (name == b.name && b.from_file) {
      s = scenario_of(JsonFields::parse_text(builtin_file_text(name), name), name);
      s.source = "";
      return s;
    } else if (name == b.name) {
      s.kind = b.kind;
      if (b.setup) b.setup(s);
      return s;
    }
  throw InputError(name + ": is neither a built-in scenario (" + builtin_names() +
                   ") nor a readable file");
}

// The defaults of KIND: its built-in of the same name, else (gait) the common ones.
Scenario kind_defaults(const KindInfo& kind) {
  for (const BuiltinScenario& b : builtin_table())
    if (kind.name == std::string(b.name)) return builtin(b.name);
  Scenario s = common_defaults(kind.name);
  s.kind = kind.kind;
  return s;
}

const KindInfo& kind_of(const JsonFields& f) {
  const std::string k = f.text("kind");
  if (const KindInfo* kind = find_kind(k)) return *kind;
  f.fail("kind", "must be one of " + kind_names() + " (got '" + k + "')");
}

}  // namespace

std::vector<GaitField> gait_fields(Scenario& s) {
  return kind_info(s.kind).fields(s);
}

control::GaitSpec gait_phases(const Scenario& s, const model::Robot& robot) {
  const KindInfo& kind = kind_info(s.kind);
  const std::string& where = s.source.empty() ? s.name : s.source;
  if (!kind.phases) throw InputError(where + ": not a gait scenario");
  return kind.phases(s, robot, where);
}

namespace {

void read_params(const JsonFields& f, const std::vector<GaitField>& params) {
  for (const GaitField& p : params)
    if (f.has(p.key)) *p.value = p.zero_ok ? f.non_negative(p.key) : f.positive(p.key);
}

// Above 0 and at most MAX, one message for either end (as the options' ranges read).
double positive_at_most(const JsonFields& f, const char* key, double max) {
  const double x = f.number(key);
  if (!(x > 0.0 && x <= max))
    f.fail(key, "must be above 0 and at most " + nlohmann::json(max).dump() + " (got " +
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
  if (i.has("max_steps")) s.integrator.max_steps = i.count("max_steps", 1, kMaxSteps);
  i.reject_unknown();
}

// The ground of a gait scenario; the other kinds have none.
void read_ground(const JsonFields& f, Scenario& s) {
  if (!kind_info(s.kind).gait())
    f.fail("ground", "applies only to gait scenarios (" + kind_names(Kinds::gaits) + ")");
  const std::vector<model::Vector2> points = f.points("ground");
  if (const std::string why = model::ground_problem(points); !why.empty()) f.fail("ground", why);
  s.ground = model::Ground(points);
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
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const BuiltinScenario& b : builtin_table()) out.push_back(b.name);
    return out;
  }();
  return names;
}

Scenario find_scenario(const std::string& name_or_file) {
  for (const auto& n : builtin_scenarios())
    if (n == name_or_file) return builtin(n);
  if (std::filesystem::is_regular_file(name_or_file)) return load_scenario(name_or_file);
  return builtin(name_or_file);  // throws with the list of names
}

namespace {

// The pendulums' balance of a walk or a gait file (gait_phases.hpp: Balance), "balance".
void read_balance(const JsonFields& f, Scenario& s) {
  control::Balance* balance = s.kind == ScenarioKind::walk   ? &s.walk.balance
                              : s.kind == ScenarioKind::gait ? &s.gait.balance
                                                             : nullptr;
  if (balance == nullptr || !f.has("balance")) return;
  const std::string name = f.text("balance");
  const std::optional<control::Balance> parsed = control::parse_balance(name);
  if (!parsed) f.fail("balance", "\"" + name + "\": expected one of playback, capture_point");
  *balance = *parsed;
}

Scenario scenario_of(const nlohmann::json& j, const std::string& file) {
  const JsonFields f(j, file, "");
  const KindInfo& kind = kind_of(f);
  Scenario s = kind_defaults(kind);
  s.name = f.text_or("name", std::filesystem::path(file).stem().string());
  if (f.has("name"))
    if (const std::string why = name_problem(s.name); !why.empty()) f.fail("name", why);
  s.source = file;
  if (f.has("duration")) s.duration = positive_at_most(f, "duration", kMaxDuration);
  if (f.has("output_dt")) s.settings.output_dt = f.in_range("output_dt", kMinOutputDt, 1.0);
  if (f.has("baumgarte")) s.settings.baumgarte = positive_at_most(f, "baumgarte", kMaxBaumgarte);
  read_integrator(f, s.settings);
  if (f.has("ground")) read_ground(f, s);
  if (kind.read) kind.read(f, s);
  for (const CountField& c : kind.counts(s))
    if (f.has(c.key)) *c.value = f.count(c.key, c.min, c.max);
  read_params(f, gait_fields(s));
  if (kind.gait()) s.settings.pushes = read_pushes(f);
  read_balance(f, s);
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

control::GaitPlan plan_kind(const Scenario& s, const model::Robot& robot,
                            const std::string& where) {
  return control::compile_gait(robot, gait_phases(s, robot), s.ground, where);
}

std::string number(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

// A field whose value makes the plan unreachable while its default does not: the end of the
// reachable range from the default towards the value, by bisection to kReachResolution of the
// span, printed to 4 significant digits rounded towards the default (so that, the plan being
// reachable on one side of a single threshold, the printed value is reachable).
constexpr double kReachResolution = 1e-3;
std::string reach_limit(double* field, double value, double base,
                        const std::function<bool()>& reachable) {
  double lo = base, hi = value;
  while (std::abs(hi - lo) > kReachResolution * std::abs(value - base)) {
    *field = 0.5 * (lo + hi);
    (reachable() ? lo : hi) = *field;
  }
  *field = value;
  if (lo == 0.0) return value > base ? "at most 0" : "at least 0";
  const double scale = std::pow(10.0, std::floor(std::log10(std::abs(lo))) - 3);
  const double shown =
      value > base ? std::floor(lo / scale) * scale : std::ceil(lo / scale) * scale;
  return std::string(value > base ? "at most " : "at least ") + number(shown);
}

// The fields of an unreachable plan that make it so: of the scenario's fields and the robot's
// that differ from their defaults, those that alone, set back to the default, make the plan
// reachable (with the value the legs reach at most, or at least); if none does alone, all of
// them together.
std::string unreachable_because(const Scenario& s, const model::Robot& robot,
                                const std::string& where) {
  struct Changed {
    std::string name, value, base;
    double* field;
    double default_value;
  };
  Scenario trial = s, base = builtin(kind_info(s.kind).name);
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
    trial.ground = model::Ground();
    if (reachable()) alone = "ground (reachable on the flat floor)";
    trial.ground = s.ground;
    together = "ground";
  }
  for (Changed& c : changed) {
    const double value = *c.field;
    *c.field = c.default_value;
    if (reachable())
      alone += (alone.empty() ? "" : "; ") + c.name + " = " + c.value + " (" +
               reach_limit(c.field, value, c.default_value, reachable) + "; reachable with " +
               c.base + ")";
    *c.field = value;
    together += (together.empty() ? "" : ", ") + c.name + " = " + c.value;
  }
  if (!alone.empty()) return alone;
  if (!together.empty()) return together + " (together; no one of them alone)";
  return "the default plan";
}

// A gait file's field out of reach: the phase's (and its support), by what the leg cannot reach
// (on the way to the swing's end: swing_to, or swing_via before a flight; its start:
// swing_from, or its toe).
std::string unreachable_field(const control::GaitSpec& spec, const control::UnreachablePlan& e) {
  if (e.phase < 0) return "phases:";
  const control::PhaseSpec& p = spec.phases[std::size_t(e.phase)];
  const char* field = nullptr;
  switch (e.part) {
    case control::ReachPart::none:
      break;
    case control::ReachPart::hip_height:
      field = "hip_height";
      break;
    case control::ReachPart::held_foot:
      field = "toes";
      break;
    case control::ReachPart::swing_start:
      field = p.swing_from ? "swing_from" : "toes";
      break;
    case control::ReachPart::swing_end:
      field = p.swing_via ? "swing_via" : "swing_to";
      break;
  }
  return "phases[" + std::to_string(e.phase) + "]" + (field ? std::string(".") + field : "") +
         ": (" + control::support_name(p.support) + ")";
}

// The plan, its duration not checked; an unreachable one refused with the fields to blame.
control::GaitPlan gait_plan(const Scenario& s, const model::Robot& robot,
                            const std::string& where) {
  try {
    return plan_kind(s, robot, where);
  } catch (const control::UnreachablePlan& e) {
    // A gait file's phases are its fields: the phase's field out of reach is to blame.
    const std::string blame = s.kind != ScenarioKind::gait
                                  ? unreachable_because(s, robot, where) + ":"
                                  : unreachable_field(s.gait, e);
    throw InputError(where + ": " + blame + " the plan is unreachable: " + e.what());
  }
}

}  // namespace

control::GaitPlan plan_of(const Scenario& s, const model::Robot& robot) {
  const std::string& where = s.source.empty() ? s.name : s.source;
  control::GaitPlan plan = gait_plan(s, robot, where);
  const double length = control::plan_length(plan);
  char text[128];
  if (s.duration == 0.0 && longer_than_plan(length, kMaxDuration)) {
    std::snprintf(text, sizeof text,
                  ": the plan lasts %.12g s, more than %g s (set a shorter duration)", length,
                  kMaxDuration);
    throw InputError(where + text);
  }
  if (longer_than_plan(s.duration, length)) {
    std::snprintf(text, sizeof text, ": duration: %.12g s is longer than the plan (%.12g s)",
                  s.duration, length);
    throw InputError(where + text);
  }
  return plan;
}

double plan_length(const Scenario& s, const model::Robot& robot) {
  return control::plan_length(gait_plan(s, robot, s.source.empty() ? s.name : s.source));
}

}  // namespace biped9::sim
