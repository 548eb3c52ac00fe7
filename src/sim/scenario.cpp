#include "sim/scenario.hpp"

#include <cmath>
#include <filesystem>
#include <numbers>

#include "sim/input_error.hpp"
#include "sim/json_fields.hpp"

namespace biped9::sim {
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
    throw InputError("--scenario: '" + name +
                     "' is neither a built-in scenario (torso, "
                     "torso-offset, flight, step, walk, jump) nor a readable file");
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

void read_double(const JsonFields& f, const char* key, double& x) {
  x = f.number_or(key, x);
}

void read_integrator(const JsonFields& f, SimSettings& s) {
  if (!f.has("integrator")) return;
  const JsonFields i = f.child("integrator");
  const std::string m = i.text_or("method", s.integrator.method == Method::rk4 ? "rk4" : "dopri5");
  if (m != "rk4" && m != "dopri5") i.fail("method", "must be rk4 or dopri5 (got '" + m + "')");
  s.integrator.method = m == "rk4" ? Method::rk4 : Method::dopri5;
  s.integrator.dt = i.has("dt") ? i.positive("dt") : s.integrator.dt;
  s.integrator.abs_tol = i.has("abs_tol") ? i.positive("abs_tol") : s.integrator.abs_tol;
  s.integrator.rel_tol = i.has("rel_tol") ? i.positive("rel_tol") : s.integrator.rel_tol;
  i.reject_unknown();
}

}  // namespace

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
  if (f.has("duration")) s.duration = f.positive("duration");
  if (f.has("output_dt")) s.settings.output_dt = f.positive("output_dt");
  if (f.has("baumgarte")) s.settings.baumgarte = f.positive("baumgarte");
  read_integrator(f, s.settings);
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
      for (auto [key, x] : {std::pair{"step_length", &s.step.step_length},
                            {"hip_height", &s.step.hip_height},
                            {"step_time", &s.step.duration},
                            {"clearance", &s.step.clearance},
                            {"touchdown_speed", &s.step.touchdown_speed},
                            {"mu", &s.step.mu}})
        read_double(f, key, *x);
      break;
    case ScenarioKind::walk:
      if (f.has("steps")) s.walk.steps = f.count("steps", 1, 1000);
      for (auto [key, x] : {std::pair{"step_length", &s.walk.step_length},
                            {"hip_height", &s.walk.hip_height},
                            {"single_support", &s.walk.single_support},
                            {"double_support", &s.walk.double_support},
                            {"stop", &s.walk.stop},
                            {"settle", &s.walk.settle},
                            {"clearance", &s.walk.clearance},
                            {"touchdown_speed", &s.walk.touchdown_speed},
                            {"mu", &s.walk.mu}})
        read_double(f, key, *x);
      break;
    case ScenarioKind::jump:
      for (auto [key, x] : {std::pair{"stand_height", &s.jump.stand_height},
                            {"crouch_height", &s.jump.crouch_height},
                            {"takeoff_height", &s.jump.takeoff_height},
                            {"takeoff_speed", &s.jump.takeoff_speed},
                            {"crouch_time", &s.jump.crouch_time},
                            {"push_time", &s.jump.push_time},
                            {"tuck", &s.jump.tuck},
                            {"tuck_time", &s.jump.tuck_time},
                            {"land_time", &s.jump.land_time},
                            {"settle", &s.jump.settle},
                            {"mu", &s.jump.mu}})
        read_double(f, key, *x);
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

GaitPlan plan_of(const Scenario& s, const model::Robot& robot) {
  switch (s.kind) {
    case ScenarioKind::step:
      return plan_step(robot, s.step, s.name);
    case ScenarioKind::walk:
      return plan_walk(robot, s.walk, s.name);
    case ScenarioKind::jump:
      return plan_jump(robot, s.jump, s.name);
    default:
      throw InputError(s.name + ": not a gait scenario");
  }
}

}  // namespace biped9::sim
