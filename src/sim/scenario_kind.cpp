#include "sim/scenario_kind.hpp"

#include <numbers>
#include <stdexcept>

#include "io/json_fields.hpp"
#include "sim/builtin_files.hpp"
#include "sim/checks.hpp"
#include "sim/gait_file.hpp"
#include "sim/scenario.hpp"

namespace biped9::sim {
namespace {

std::vector<GaitField> no_fields(Scenario&) {
  return {};
}
std::vector<CountField> no_counts(Scenario&) {
  return {};
}

// torso: Sec. IV-A's torso (Table I), its initial pose q0 and twist ν0 (in Σ_v).
void read_torso(const io::JsonFields& f, Scenario& s) {
  s.torso.mass = f.has("mass") ? f.positive("mass") : s.torso.mass;
  s.torso.inertia = f.has("inertia") ? f.positive("inertia") : s.torso.inertia;
  if (f.has("com")) s.torso.r_cv = f.vector("com", 2);
  if (f.has("q0")) s.torso_q0 = f.vector("q0", 3);
  if (f.has("nu0")) s.torso_nu0 = f.vector("nu0", 3);
}

// flight: the initial state.
void read_flight(const io::JsonFields& f, Scenario& s) {
  if (f.has("q0")) s.q0 = f.vector("q0", model::kNq);
  if (f.has("qd0")) s.qd0 = f.vector("qd0", model::kNq);
}

std::vector<GaitField> step_fields(Scenario& s) {
  return {{"step_length", &s.step.step_length, false},
          {"hip_height", &s.step.hip_height, false},
          {"step_time", &s.step.duration, false},
          {"clearance", &s.step.clearance, true},
          {"touchdown_speed", &s.step.touchdown_speed, false},
          {"mu", &s.step.mu, true}};
}
std::vector<GaitField> walk_fields(Scenario& s) {
  return {{"step_length", &s.walk.step_length, false},
          {"hip_height", &s.walk.hip_height, false},
          {"single_support", &s.walk.single_support, false},
          {"double_support", &s.walk.double_support, false},
          {"stop", &s.walk.stop, false},
          {"settle", &s.walk.settle, true},
          {"clearance", &s.walk.clearance, true},
          {"touchdown_speed", &s.walk.touchdown_speed, false},
          {"mu", &s.walk.mu, true}};
}
std::vector<CountField> walk_counts(Scenario& s) {
  return {{"steps", &s.walk.steps, 1, 1000}};
}
std::vector<GaitField> jump_fields(Scenario& s) {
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
}

std::vector<GaitField> run_fields(Scenario& s) {
  return {{"speed", &s.run.speed, false},
          {"stop_speed", &s.run.stop_speed, false},
          {"hip_height", &s.run.hip_height, false},
          {"stance_time", &s.run.stance_time, false},
          {"flight_time", &s.run.flight_time, false},
          {"tuck", &s.run.tuck, true},
          {"stop", &s.run.stop, false},
          {"settle", &s.run.settle, true},
          {"clearance", &s.run.clearance, true},
          {"touchdown_speed", &s.run.touchdown_speed, false},
          {"mu", &s.run.mu, true}};
}
std::vector<CountField> run_counts(Scenario& s) {
  return {{"strides", &s.run.strides, 1, 1000}, {"stop_strides", &s.run.stop_strides, 1, 1000}};
}

// gait: the file's phases (gait_file.hpp) and what its checks compare with.
std::vector<GaitField> gait_kind_fields(Scenario& s) {
  return {{"mu", &s.gait.mu, true},
          {"hip_advance", &s.gait.hip_advance, true},
          {"stand_height", &s.gait.stand_height, true}};
}

control::GaitSpec step_spec(const Scenario& s, const model::Robot&, const std::string& where) {
  return control::step_phases(s.step, where);
}
control::GaitSpec walk_spec(const Scenario& s, const model::Robot& robot,
                            const std::string& where) {
  return control::walk_phases(robot, s.walk, where, s.ground);
}
control::GaitSpec jump_spec(const Scenario& s, const model::Robot& robot,
                            const std::string& where) {
  return control::jump_phases(robot, s.jump, where, s.ground);
}
control::GaitSpec run_spec(const Scenario& s, const model::Robot& robot, const std::string& where) {
  return control::run_phases(robot, s.run, where, s.ground);
}
control::GaitSpec gait_spec(const Scenario& s, const model::Robot&, const std::string&) {
  return s.gait;
}

// torso and torso-offset: Table I with Σ_v at the CoM, or 0.21 m below it.
void torso_setup(Scenario& s, double com_y) {
  s.duration = 5.0;
  s.torso = model::Torso::table1(model::Vector2(0.0, com_y));
  s.settings.integrator = {Method::dopri5, 1e-2, 1e-13, 1e-13};
}

}  // namespace

const std::vector<KindInfo>& scenario_kinds() {
  static const std::vector<KindInfo> kinds = {
      {ScenarioKind::torso, "torso", Simulation::torso, Figures::torso, false, no_fields, no_counts,
       read_torso, nullptr, torso_checks},
      {ScenarioKind::flight, "flight", Simulation::flight, Figures::flight, true, no_fields,
       no_counts, read_flight, nullptr, flight_checks},
      {ScenarioKind::step, "step", Simulation::plan, Figures::gait, true, step_fields, no_counts,
       nullptr, step_spec, gait_checks},
      {ScenarioKind::walk, "walk", Simulation::plan, Figures::gait, true, walk_fields, walk_counts,
       nullptr, walk_spec, walk_checks},
      {ScenarioKind::jump, "jump", Simulation::plan, Figures::gait, true, jump_fields, no_counts,
       nullptr, jump_spec, jump_checks},
      {ScenarioKind::run, "run", Simulation::plan, Figures::gait, true, run_fields, run_counts,
       nullptr, run_spec, run_checks},
      {ScenarioKind::gait, "gait", Simulation::plan, Figures::gait, true, gait_kind_fields,
       no_counts, read_gait_phases, gait_spec, phase_checks},
  };
  return kinds;
}

const KindInfo& kind_info(ScenarioKind kind) {
  for (const KindInfo& k : scenario_kinds())
    if (k.kind == kind) return k;
  throw std::logic_error("a scenario kind missing from the table");
}

const KindInfo* find_kind(const std::string& name) {
  for (const KindInfo& k : scenario_kinds())
    if (name == k.name) return &k;
  return nullptr;
}

namespace {

bool among(const KindInfo& k, Kinds which) {
  return which == Kinds::all ||
         (which == Kinds::gaits ? k.gait() : k.simulation != Simulation::torso);
}

}  // namespace

std::string kind_names(Kinds which) {
  std::string out;
  for (const KindInfo& k : scenario_kinds())
    if (among(k, which)) out += (out.empty() ? "" : ", ") + std::string(k.name);
  return out;
}

std::string builtin_names(Kinds which) {
  std::string out;
  for (const BuiltinScenario& b : builtin_table())
    if (among(kind_info(b.kind), which)) out += (out.empty() ? "" : ", ") + std::string(b.name);
  return out;
}

const char* builtin_file_text(const std::string& name) {
  for (const BuiltinFile& f : kBuiltinFiles)
    if (name == f.name) return f.text;
  return nullptr;
}

const std::vector<BuiltinScenario>& builtin_table() {
  static const std::vector<BuiltinScenario> table = {
      {"torso", ScenarioKind::torso, [](Scenario& s) { torso_setup(s, 0.0); }},
      {"torso-offset", ScenarioKind::torso, [](Scenario& s) { torso_setup(s, 0.21); }},
      {"flight", ScenarioKind::flight,
       [](Scenario& s) {
         s.duration = 1.0;
         s.settings.integrator = {Method::dopri5, 1e-2, 1e-12, 1e-12};
       }},
      {"step", ScenarioKind::step, nullptr},
      {"walk", ScenarioKind::walk, nullptr},
      {"jump", ScenarioKind::jump, nullptr},
      {"run", ScenarioKind::run, nullptr},
      {"slope", ScenarioKind::walk, nullptr, true},
      {"stairs", ScenarioKind::walk, nullptr, true},
  };
  return table;
}

}  // namespace biped9::sim
