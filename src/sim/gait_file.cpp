// A phase's keys depend on its support; each is read with its range, a key of another support
// is refused by name, and the compiler (gait_phases.cpp) refuses what makes no plan.
#include "sim/gait_file.hpp"

#include <algorithm>

#include "control/gait_build.hpp"
#include "io/json_fields.hpp"
#include "sim/scenario.hpp"

namespace biped9::sim {
namespace {

using io::JsonFields;
using nlohmann::ordered_json;

// A phase lasts at least the integrator's smallest step, s: a shorter one would end inside the
// first step of its own integration.
constexpr double kMinPhaseDuration = kMinStepDt;

// The keys of a phase on each support ("support" and "duration" for all).
std::vector<std::string> keys_of(model::Phase support) {
  switch (support) {
    case model::Phase::single1:
    case model::Phase::single2:
      return {"toes",      "hip_height", "hip_travel",  "com_x",         "com_vx",
              "hip_y",     "hip_vy",     "torso_angle", "swing_to",      "touchdown_speed",
              "clearance", "swing_from", "swing_via",   "swing_velocity"};
    case model::Phase::double_support:
      return {"toes",      "hip_height", "com_x", "com_vx", "rest_x",     "com_rest",
              "rest_time", "rest_y",     "hip_y", "hip_vy", "torso_angle"};
    case model::Phase::flight:
      return {"tuck",     "tuck_time", "tuck_speed",     "lands",
              "swing_to", "clearance", "touchdown_speed"};
  }
  return {};
}

std::array<double, 2> pair_in(const JsonFields& p, const char* key, double max) {
  const Eigen::VectorXd v = p.vector(key, 2);
  for (int k = 0; k < 2; ++k)
    if (std::abs(v(k)) > max)
      p.fail(key, "each value must be within ±" + nlohmann::json(max).dump() + " (got " +
                      nlohmann::json(v(k)).dump() + ")");
  return {v(0), v(1)};
}

std::optional<std::array<double, 2>> optional_pair(const JsonFields& p, const char* key,
                                                   double max) {
  if (!p.has(key)) return std::nullopt;
  return pair_in(p, key, max);
}

std::optional<double> optional_in(const JsonFields& p, const char* key, double lo, double hi) {
  if (!p.has(key)) return std::nullopt;
  return p.in_range(key, lo, hi);
}

// A key that goes only with another: refused without it.
void needs(const JsonFields& p, const char* key, const char* with) {
  if (p.has(key) && !p.has(with))
    p.fail(key, std::string("goes with ") + with + ", which this phase does not set");
}

// At most one of KEYS (the phase's hip x).
void at_most_one(const JsonFields& p, const std::vector<const char*>& keys) {
  const char* first = nullptr;
  for (const char* k : keys)
    if (p.has(k) && first)
      p.fail(k, std::string("not with ") + first + ": one hip x target");
    else if (p.has(k))
      first = k;
}

control::PhaseSpec read_phase(const JsonFields& p) {
  control::PhaseSpec ph;
  const std::string support = p.text("support");
  const std::optional<model::Phase> parsed = control::parse_support(support);
  if (!parsed) p.fail("support", "\"" + support + "\": expected one of leg1, leg2, both, none");
  ph.support = *parsed;
  ph.duration = p.number("duration");
  if (!(ph.duration >= kMinPhaseDuration && ph.duration <= kMaxDuration))
    p.fail("duration", "(" + support + ") must be from " + control::build::fmt(kMinPhaseDuration) +
                           " to " + control::build::fmt(kMaxDuration) + " s (got " +
                           control::build::fmt(ph.duration) + ")");
  // Keys of another support, refused by name.
  const std::vector<std::string> own = keys_of(ph.support);
  for (const model::Phase other : {model::Phase::single1, model::Phase::single2,
                                   model::Phase::double_support, model::Phase::flight})
    for (const std::string& k : keys_of(other))
      if (p.has(k) && std::find(own.begin(), own.end(), k) == own.end())
        p.fail(k, "does not apply to a phase on support " + support);
  at_most_one(p, {"hip_travel", "com_x", "rest_x", "com_rest"});
  needs(p, "com_vx", "com_x");
  needs(p, "hip_vy", "hip_y");
  needs(p, "rest_y", "com_rest");
  if (p.has("rest_time") && !p.has("rest_x")) needs(p, "rest_time", "com_rest");
  if (ph.support != model::Phase::flight) ph.toes = pair_in(p, "toes", kMaxCoordinate);
  if (p.has("hip_height")) ph.hip_height = p.positive("hip_height");
  ph.hip_travel = optional_in(p, "hip_travel", -kMaxCoordinate, kMaxCoordinate);
  ph.com_x = optional_pair(p, "com_x", kMaxCoordinate);
  ph.com_vx = optional_pair(p, "com_vx", kMaxSpeed);
  ph.rest_x = optional_in(p, "rest_x", -kMaxCoordinate, kMaxCoordinate);
  if (p.has("com_rest")) {
    const std::string rest = p.text("com_rest");
    if (rest != "feet" && rest != "capture_point")
      p.fail("com_rest", "\"" + rest + "\": expected one of feet, capture_point");
    ph.com_rest = rest == "feet" ? control::ComRest::feet : control::ComRest::capture_point;
  }
  if (p.has("rest_time")) ph.rest_time = p.positive("rest_time");
  if (p.has("rest_y")) ph.rest_y = p.positive("rest_y");
  ph.hip_y = optional_pair(p, "hip_y", kMaxCoordinate);
  ph.hip_vy = optional_pair(p, "hip_vy", kMaxSpeed);
  ph.torso_angle =
      p.has("torso_angle") ? p.in_range("torso_angle", -kMaxTorsoAngle, kMaxTorsoAngle) : 0.0;
  ph.swing_to = optional_in(p, "swing_to", -kMaxCoordinate, kMaxCoordinate);
  if (p.has("touchdown_speed")) ph.touchdown_speed = p.positive("touchdown_speed");
  if (p.has("clearance")) ph.clearance = p.non_negative("clearance");
  ph.swing_from = optional_pair(p, "swing_from", kMaxCoordinate);
  ph.swing_via = optional_pair(p, "swing_via", kMaxCoordinate);
  ph.swing_velocity = optional_pair(p, "swing_velocity", kMaxSpeed);
  needs(p, "swing_velocity", "swing_via");
  if (p.has("lands")) {
    const std::string lands = p.text("lands");
    const std::optional<model::Phase> feet = control::parse_support(lands);
    if (!feet || *feet == model::Phase::flight)
      p.fail("lands", "\"" + lands + "\": expected one of leg1, leg2, both");
    ph.lands = model::contacts_of(*feet);
  }
  if (p.has("tuck")) ph.tuck = p.non_negative("tuck");
  if (p.has("tuck_time")) ph.tuck_time = p.positive("tuck_time");
  if (p.has("tuck_speed")) ph.tuck_speed = p.in_range("tuck_speed", -kMaxSpeed, kMaxSpeed);
  p.reject_unknown();
  return ph;
}

ordered_json pair_json(const std::array<double, 2>& v) {
  return ordered_json::array({v[0], v[1]});
}

ordered_json phase_json(const control::PhaseSpec& ph) {
  ordered_json j = {{"support", control::support_name(ph.support)}, {"duration", ph.duration}};
  if (ph.support != model::Phase::flight) j["toes"] = pair_json(ph.toes);
  if (ph.hip_height > 0) j["hip_height"] = ph.hip_height;
  if (ph.hip_travel) j["hip_travel"] = *ph.hip_travel;
  if (ph.com_x) j["com_x"] = pair_json(*ph.com_x);
  if (ph.com_vx) j["com_vx"] = pair_json(*ph.com_vx);
  if (ph.rest_x) j["rest_x"] = *ph.rest_x;
  if (ph.com_rest)
    j["com_rest"] = *ph.com_rest == control::ComRest::feet ? "feet" : "capture_point";
  if (ph.rest_x || ph.com_rest) j["rest_time"] = ph.rest_time;
  if (ph.com_rest) j["rest_y"] = ph.rest_y;
  if (ph.hip_y) j["hip_y"] = pair_json(*ph.hip_y);
  if (ph.hip_vy) j["hip_vy"] = pair_json(*ph.hip_vy);
  if (ph.torso_angle != 0) j["torso_angle"] = ph.torso_angle;
  if (ph.swing_from) j["swing_from"] = pair_json(*ph.swing_from);
  if (ph.swing_via) j["swing_via"] = pair_json(*ph.swing_via);
  if (ph.swing_velocity) j["swing_velocity"] = pair_json(*ph.swing_velocity);
  if (ph.lands.count() > 0) j["lands"] = control::support_name(model::phase_of(ph.lands));
  if (ph.swing_to) j["swing_to"] = *ph.swing_to;
  if (ph.swing_to || ph.lands.count() > 0) {
    j["clearance"] = ph.clearance;
    j["touchdown_speed"] = ph.touchdown_speed;
  }
  if (ph.support == model::Phase::flight) {
    j["tuck"] = ph.tuck;
    j["tuck_time"] = ph.tuck_time;
    if (ph.tuck_speed != 0) j["tuck_speed"] = ph.tuck_speed;
  }
  return j;
}

ordered_json settings_json(const SimSettings& s) {
  return {{"method", s.integrator.method == Method::rk4 ? "rk4" : "dopri5"},
          {"dt", s.integrator.dt},
          {"abs_tol", s.integrator.abs_tol},
          {"rel_tol", s.integrator.rel_tol}};
}

}  // namespace

void read_gait_phases(const JsonFields& f, Scenario& s) {
  const std::size_t n = f.array("phases", kMaxPhases).size();
  s.gait.phases.clear();
  for (std::size_t i = 0; i < n; ++i) s.gait.phases.push_back(read_phase(f.element("phases", i)));
}

ordered_json gait_file_json(const Scenario& s, const model::Robot& robot) {
  const control::GaitSpec spec = gait_phases(s, robot);
  ordered_json j = {{"kind", "gait"}, {"name", s.name}};
  if (s.duration > 0) j["duration"] = s.duration;
  j["output_dt"] = s.settings.output_dt;
  j["baumgarte"] = s.settings.baumgarte;
  j["integrator"] = settings_json(s.settings);
  if (!s.ground.points().empty()) {
    ordered_json ground = ordered_json::array();
    for (const model::Vector2& p : s.ground.points()) ground.push_back({p.x(), p.y()});
    j["ground"] = ground;
  }
  if (!s.settings.pushes.empty()) {
    ordered_json pushes = ordered_json::array();
    for (const Push& p : s.settings.pushes)
      pushes.push_back(
          {{"t", p.t}, {"duration", p.duration}, {"force", {p.force.x(), p.force.y()}}});
    j["pushes"] = pushes;
  }
  j["mu"] = spec.mu;
  j["hip_advance"] = spec.hip_advance;
  j["stand_height"] = spec.stand_height;
  j["balance"] = control::balance_name(spec.balance);
  ordered_json phases = ordered_json::array();
  for (const control::PhaseSpec& ph : spec.phases) phases.push_back(phase_json(ph));
  j["phases"] = phases;
  return j;
}

}  // namespace biped9::sim
