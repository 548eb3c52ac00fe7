#include "sweep/spec.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <random>

#include "io/input_error.hpp"
#include "io/json_fields.hpp"
#include "sim/robot_file.hpp"
#include "sim/scenario.hpp"

namespace biped9::sweep {

using io::JsonFields;

namespace {

namespace fs = std::filesystem;

constexpr std::size_t kMaxValues = 100'000;  // values of one grid field
constexpr std::size_t kMaxFields = 64;

std::string resolve(const std::string& dir, const std::string& path) {
  return fs::path(path).is_absolute() || dir.empty() ? path : (fs::path(dir) / path).string();
}

// The base scenario: a built-in by name (of those simulate and report take, a built-in that is
// not a file being its kind's defaults), a scenario file (added to INPUTS), or the object itself;
// checked by the scenario loader.
nlohmann::json base_scenario(const JsonFields& f, const nlohmann::json& j, const std::string& file,
                             const std::string& dir, const std::string& sweep_name,
                             std::vector<std::string>& inputs) {
  nlohmann::json s;
  std::string where = file + ": scenario";
  if (j.contains("scenario") && j.at("scenario").is_object()) {
    f.child("scenario");
    s = j.at("scenario");
  } else {
    const std::string given = f.text("scenario");
    const auto& table = sim::builtin_table();
    const auto builtin =
        std::ranges::find_if(table, [&](const sim::BuiltinScenario& b) { return given == b.name; });
    const std::string names = sim::builtin_names(sim::Kinds::with_robot);
    if (builtin != table.end()) {
      if (sim::kind_info(builtin->kind).simulation == sim::Simulation::torso)
        f.fail("scenario",
               "a torso scenario has no robot to vary: sweeps take " + names + " or a file of one");
      s = builtin->from_file ? JsonFields::parse_text(sim::builtin_file_text(given), given)
                             : nlohmann::json{{"kind", sim::kind_info(builtin->kind).name}};
    } else {
      where = resolve(dir, given);
      if (!fs::is_regular_file(where))
        f.fail("scenario", "'" + given + "' is neither a built-in scenario (" + names +
                               ") nor a readable file");
      s = JsonFields::parse_file(where);
      inputs.push_back(where);
    }
  }
  if (!s.contains("name")) s["name"] = sweep_name;
  const sim::Scenario loaded = sim::load_scenario_text(s.dump(), where);
  if (sim::kind_info(loaded.kind).simulation == sim::Simulation::torso)
    f.fail("scenario", "a torso scenario has no robot to vary: sweeps take " +
                           sim::kind_names(sim::Kinds::with_robot));
  return s;
}

// A varied field's base value.
struct BaseValue {
  double value;
  bool whole;             // a whole number of the scenario (CountField)
  std::string pointer{};  // a push's, ground point's or phase's number: where in the scenario
};

// "[K]" at AT of TEXT: K, AT moved past it; npos when TEXT has no whole number in brackets there.
std::size_t index_at(const std::string& text, std::size_t& at) {
  const std::size_t close = text.find(']', at);
  if (at >= text.size() || text[at] != '[' || close == std::string::npos || close == at + 1)
    return std::string::npos;
  const std::string digits = text.substr(at + 1, close - at - 1);
  if (digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 9)
    return std::string::npos;
  at = close + 1;
  return std::stoul(digits);
}

// The numbers of ITEM (an object) a path may name, as "KEY" or "KEY[i]" after PREFIX.
std::string numbers_of(const nlohmann::json& item, const std::string& prefix) {
  std::string out;
  for (auto it = item.begin(); it != item.end(); ++it) {
    if (it->is_number()) out += (out.empty() ? "" : ", ") + prefix + it.key();
    if (it->is_array() && !it->empty() && it->front().is_number())
      out += (out.empty() ? "" : ", ") + prefix + it.key() + "[0.." +
             std::to_string(it->size() - 1) + "]";
  }
  return out.empty() ? "none" : out;
}

// The element of the base scenario's array LIST ("pushes", "ground", "phases") at the index
// after AT in KEY; fails naming PATH when the base has no such element.
const nlohmann::json& element_of(const JsonFields& vary, const std::string& path,
                                 const nlohmann::json& scenario, const std::string& list,
                                 const std::string& key, std::size_t& at) {
  const std::size_t k = index_at(key, at);
  if (k == std::string::npos) vary.fail(path, "'" + list + "' takes an index: " + list + "[K]");
  const nlohmann::json* a = scenario.contains(list) ? &scenario.at(list) : nullptr;
  const std::size_t n = a && a->is_array() ? a->size() : 0;
  if (k >= n)
    vary.fail(
        path,
        n ? "the base scenario has no " + list + "[" + std::to_string(k) + "] (its " + list + ": " +
                list + "[0] to " + list + "[" + std::to_string(n - 1) + "])"
          : "the base scenario has no " + list + " (give them in the scenario the sweep varies)");
  return a->at(k);
}

// The base scenario's object as a JSON pointer names: a push's t, duration, force[i]
// (pushes[K].…), a ground point's coordinate (ground[K][0] x, [1] y) or a gait file's phase
// field (phases[K].FIELD or FIELD[i], a number the base phase gives). Fails naming PATH.
nlohmann::json::json_pointer listed_field(const JsonFields& vary, const std::string& path,
                                          const nlohmann::json& scenario, const std::string& list) {
  const std::string key = path.substr(9);
  std::size_t at = list.size();
  const nlohmann::json& item = element_of(vary, path, scenario, list, key, at);
  const std::string where = key.substr(0, at);
  nlohmann::json::json_pointer pointer("/" + list + "/" +
                                       key.substr(list.size() + 1, at - list.size() - 2));
  const nlohmann::json* x = &item;
  if (list == "ground") {
    const std::size_t i = index_at(key, at);
    if (i > 1 || at != key.size())
      vary.fail(path,
                "not a ground point's number (" + where + "[0] its x, " + where + "[1] its y)");
    return pointer / i;
  }
  const std::string fields = numbers_of(item, where + ".");
  const std::size_t dot = at < key.size() && key[at] == '.' ? at + 1 : std::string::npos;
  const std::size_t end = dot == std::string::npos ? dot : key.find('[', dot);
  const std::string name = dot == std::string::npos ? "" : key.substr(dot, end - dot);
  if (!name.empty() && item.is_object() && item.contains(name)) {
    x = &item.at(name);
    pointer /= name;
    at = end == std::string::npos ? key.size() : end;
    if (x->is_array()) {
      const std::size_t i = index_at(key, at);
      if (i < x->size()) {
        x = &x->at(i);
        pointer /= i;
      }
    }
  }
  if (!x->is_number() || at != key.size())
    vary.fail(path, "not a number of " + where + " (its numbers: " + fields + ")");
  return pointer;
}

// The list a structured path names ("pushes", "ground", "phases"), empty for a plain key.
std::string listed_list(const std::string& path) {
  for (const char* list : {"pushes", "ground", "phases"})
    if (path.substr(9).starts_with(std::string(list) + "[")) return list;
  return "";
}

// The base value of a varied field; fails naming it when it is neither a scenario field of the
// base's kind (a key, or a push's, ground point's or phase's number) nor a robot field.
BaseValue base_value(const JsonFields& vary, const std::string& path,
                     const nlohmann::json& scenario, const model::Robot& robot,
                     const std::string& where) {
  if (path.starts_with("scenario.") && !listed_list(path).empty()) {
    const auto pointer = listed_field(vary, path, scenario, listed_list(path));
    return {scenario.at(pointer).get<double>(), false, pointer.to_string()};
  }
  if (path.starts_with("scenario.")) {
    const std::string key = path.substr(9);
    sim::Scenario s = sim::load_scenario_text(scenario.dump(), where);
    std::string keys;
    for (const sim::CountField& c : sim::kind_info(s.kind).counts(s)) {
      if (key == c.key) return {double(*c.value), true};
      keys += (keys.empty() ? "" : ", ") + std::string(c.key);
    }
    for (const sim::GaitField& g : sim::gait_fields(s)) {
      if (key == g.key) return {*g.value, false};
      keys += (keys.empty() ? "" : ", ") + std::string(g.key);
    }
    if (sim::kind_info(s.kind).gait()) keys += ", pushes[K].…, ground[K][i]";
    if (s.kind == sim::ScenarioKind::gait) keys += ", phases[K].…";
    vary.fail(path, "not a field that a sweep varies in this scenario (" +
                        (keys.empty() ? std::string("none") : keys) + ")");
  }
  if (path.starts_with("robot.")) {
    model::Robot r = robot;
    for (const auto& [name, value] : sim::robot_fields(r))
      if (path.substr(6) == name) return {*value, false};
    vary.fail(path,
              "not a robot field (gravity, torso.mass, torso.com[1], leg1.shank.mass, … as "
              "in a robot file)");
  }
  vary.fail(path, "must start with 'scenario.' or 'robot.'");
}

std::string number_text(double x) {
  return nlohmann::json(x).dump();
}

// {"values": [x, …]}: the grid as given, each a finite number.
void read_values(const JsonFields& spec, const nlohmann::json& a, VariedField& v) {
  if (!a.is_array() || a.empty() || a.size() > kMaxValues)
    spec.fail("values", "must be an array of 1 to " + std::to_string(kMaxValues) + " numbers");
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!a[i].is_number() || !std::isfinite(a[i].get<double>()))
      spec.fail("values[" + std::to_string(i) + "]", "must be a finite number");
    v.grid.push_back(a[i].get<double>());
  }
  v.draw = Draw::values;
}

// {"linspace": [a, b, n]}: n points from a to b, both ends exact (one point: a).
void read_linspace(const JsonFields& spec, VariedField& v) {
  const Eigen::VectorXd x = spec.vector("linspace", 3);
  if (!(x(2) >= 1 && x(2) <= double(kMaxValues) && x(2) == std::floor(x(2))))
    spec.fail("linspace", "the count (third number) must be a whole number from 1 to " +
                              std::to_string(kMaxValues) + " (got " + number_text(x(2)) + ")");
  const auto n = std::size_t(x(2));
  for (std::size_t k = 0; k < n; ++k)
    v.grid.push_back(n == 1       ? x(0)
                     : k + 1 == n ? x(1)
                                  : x(0) + (x(1) - x(0)) * double(k) / double(n - 1));
  if (!std::ranges::all_of(v.grid, [](double p) { return std::isfinite(p); }))
    spec.fail("linspace",
              "the points a + (b - a) k / (n - 1) are not all finite numbers (a and "
              "b too far apart)");
  v.draw = Draw::linspace;
}

// A uniform or scale draw at U in [0, 1): monotonic in U, so that its extremes are at U = 0 and
// U = 1 - 2^-53.
double spread(const VariedField& v, double u) {
  const double x = v.a + (v.b - v.a) * u;
  return v.draw == Draw::scale ? v.base * x : x;
}

// {"uniform" | "normal" | "scale": [a, b]}: a random draw's two parameters, checked, and every
// draw a finite number (Box–Muller's radius is at most 8.6 standard deviations).
void read_draw(const JsonFields& spec, const std::string& kind, VariedField& v) {
  const Eigen::VectorXd x = spec.vector(kind, 2);
  v.a = x(0);
  v.b = x(1);
  const auto finite_spread = [&] {
    return std::isfinite(spread(v, 0.0)) && std::isfinite(spread(v, 1.0 - 0x1p-53));
  };
  if (kind == "uniform") {
    if (v.a > v.b) spec.fail("uniform", "the lower bound must not exceed the upper one");
    v.draw = Draw::uniform;
    if (!finite_spread())
      spec.fail("uniform",
                "the draws a + (b - a) u are not all finite numbers (a and b too far "
                "apart)");
  } else if (kind == "normal") {
    if (v.b < 0) spec.fail("normal", "the standard deviation must not be negative");
    v.draw = Draw::normal;
    if (!std::isfinite(std::abs(v.a) + 9.0 * v.b))
      spec.fail("normal",
                "the draws are not all finite numbers (mean or standard deviation too "
                "large)");
  } else {
    if (v.a > v.b) spec.fail("scale", "the lower factor must not exceed the upper one");
    v.draw = Draw::scale;
    if (!finite_spread())
      spec.fail("scale", "the draws base (lo + (hi - lo) u) are not all finite numbers (base " +
                             number_text(v.base) + ")");
  }
}

VariedField varied_field(const JsonFields& vary, const nlohmann::json& spec_json,
                         const std::string& path, const BaseValue& base) {
  const JsonFields spec = vary.child(path);
  if (spec_json.size() != 1)
    vary.fail(path, "must hold exactly one of values, linspace, uniform, normal, scale");
  VariedField v;
  v.path = path;
  v.base = base.value;
  v.whole = base.whole;
  v.pointer = base.pointer;
  const std::string kind = spec_json.begin().key();
  if (kind == "values")
    read_values(spec, spec_json.at("values"), v);
  else if (kind == "linspace")
    read_linspace(spec, v);
  else if (kind == "uniform" || kind == "normal" || kind == "scale")
    read_draw(spec, kind, v);
  else
    spec.fail(kind, "unknown key (give one of values, linspace, uniform, normal, scale)");
  // A whole number takes its values from a grid; a draw would be a fraction.
  if (v.whole && !v.on_grid())
    spec.fail(kind, "'" + path.substr(9) +
                        "' is a whole number: vary it by values or linspace, not a random draw");
  return v;
}

std::uint64_t read_seed(const JsonFields& f, const nlohmann::json& j) {
  if (!f.has("seed")) return 0;
  f.number("seed");
  const nlohmann::json& s = j.at("seed");
  if (!s.is_number_unsigned()) f.fail("seed", "must be a whole number from 0 to 2^64 - 1");
  return s.get<std::uint64_t>();
}

Sweep sweep_of(const nlohmann::json& j, const std::string& file, const std::string& dir) {
  const JsonFields f(j, file, "");
  Sweep s;
  s.file = file;
  s.definition = j;
  s.name = f.text("name");
  if (const std::string why = sim::name_problem(s.name); !why.empty()) f.fail("name", why);
  s.inputs = {file};
  s.scenario = base_scenario(f, j, file, dir, s.name, s.inputs);
  s.robot = model::Robot::table2();
  if (f.has("robot")) {
    const std::string given = f.text("robot");
    s.inputs.push_back(resolve(dir, given));
    if (given.empty() || !fs::is_regular_file(s.inputs.back()))
      f.fail("robot", given.empty() ? "is empty, not a file name"
                                    : "'" + given + "' is not a readable file");
    s.robot = sim::load_robot(s.inputs.back());
  }
  const JsonFields vary = f.child("vary");
  const nlohmann::json& vary_json = j.at("vary");
  if (vary_json.empty() || vary_json.size() > kMaxFields)
    f.fail("vary", "must name 1 to " + std::to_string(kMaxFields) + " fields");
  bool random = false;
  for (auto it = vary_json.begin(); it != vary_json.end(); ++it) {
    const BaseValue base = base_value(vary, it.key(), s.scenario, s.robot, file + ": scenario");
    s.fields.push_back(varied_field(vary, it.value(), it.key(), base));
    random = random || !s.fields.back().on_grid();
  }
  if (f.has("samples")) {
    s.samples = std::size_t(f.count("samples", 1, int(kMaxVariants)));
    if (!random && s.samples > 1)
      f.fail("samples", "must be 1 when no field is drawn at random (uniform, normal, scale)");
  }
  s.seed = read_seed(f, j);
  double total = double(s.samples);
  for (const VariedField& v : s.fields)
    if (v.on_grid()) total *= double(v.grid.size());
  char count[64];
  std::snprintf(count, sizeof count, "%.0f", total);
  if (total > double(kMaxVariants))
    f.fail("vary", "the grid times samples makes " + std::string(count) + " variants, more than " +
                       std::to_string(kMaxVariants));
  f.reject_unknown();
  return s;
}

// u in [0, 1) from the top 53 bits of one draw.
double unit(std::mt19937_64& e) {
  return double(e() >> 11) * 0x1.0p-53;
}

double draw(const VariedField& v, std::mt19937_64& e) {
  switch (v.draw) {
    case Draw::uniform:
    case Draw::scale:
      return spread(v, unit(e));
    case Draw::normal: {
      const double u1 = unit(e), u2 = unit(e);
      return v.a +
             v.b * std::sqrt(-2.0 * std::log(1.0 - u1)) * std::cos(2.0 * std::numbers::pi * u2);
    }
    default:
      return 0.0;
  }
}

// A whole number's whole value is written as an integer; a fraction stays one, for the scenario
// loader to refuse by name.
void set_scenario_field(nlohmann::json& scenario, const VariedField& f, double value) {
  if (!f.pointer.empty()) {
    scenario[nlohmann::json::json_pointer(f.pointer)] = value;
    return;
  }
  const std::string key = f.path.substr(9);
  if (f.whole && value == std::floor(value) && std::abs(value) < 0x1p53)
    scenario[key] = static_cast<long long>(value);
  else
    scenario[key] = value;
}

}  // namespace

std::size_t Sweep::grid_points() const {
  std::size_t n = 1;
  for (const VariedField& v : fields)
    if (v.on_grid()) n *= v.grid.size();
  return n;
}

Sweep load_sweep(const std::string& file) {
  return sweep_of(JsonFields::parse_file(file), file, fs::path(file).parent_path().string());
}

Sweep load_sweep_text(const std::string& text, const std::string& name, const std::string& dir) {
  return sweep_of(JsonFields::parse_text(text, name), name, dir);
}

Variant make_variant(const Sweep& sweep, std::size_t id) {
  Variant v;
  v.id = id;
  const std::uint64_t id64 = id;
  std::seed_seq seq{std::uint32_t(sweep.seed), std::uint32_t(sweep.seed >> 32), std::uint32_t(id64),
                    std::uint32_t(id64 >> 32)};
  std::mt19937_64 engine(seq);
  std::size_t g = id / sweep.samples;
  std::vector<double> grid_values(sweep.fields.size());
  for (std::size_t i = sweep.fields.size(); i-- > 0;) {
    const VariedField& f = sweep.fields[i];
    if (!f.on_grid()) continue;
    grid_values[i] = f.grid[g % f.grid.size()];
    g /= f.grid.size();
  }
  v.scenario = sweep.scenario;
  model::Robot robot = sweep.robot;
  const auto robot_fields = sim::robot_fields(robot);
  for (std::size_t i = 0; i < sweep.fields.size(); ++i) {
    const VariedField& f = sweep.fields[i];
    const double x = f.on_grid() ? grid_values[i] : draw(f, engine);
    v.values.push_back(x);
    if (f.path.starts_with("scenario.")) set_scenario_field(v.scenario, f, x);
    for (const auto& [name, value] : robot_fields)
      if (f.path == "robot." + name) *value = x;
  }
  v.robot = sim::robot_to_json(robot);
  return v;
}

}  // namespace biped9::sweep
