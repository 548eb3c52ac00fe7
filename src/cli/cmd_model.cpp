// biped9 model: the terms of (49) at one state, as one JSON object on stdout.
#include <cmath>
#include <iostream>

#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/json_arrays.hpp"
#include "cli/robot_option.hpp"
#include "model/energy.hpp"
#include "model/terms.hpp"

namespace biped9::cli {
namespace {

nlohmann::json list(const auto& v) {
  return json_list<nlohmann::json>(v);
}
nlohmann::json rows(const auto& m) {
  return json_rows<nlohmann::json>(m);
}

// Whether every number in J is finite (nlohmann would print NaN and inf as null).
bool all_finite(const nlohmann::ordered_json& j) {
  if (j.is_number_float()) return std::isfinite(j.get<double>());
  for (const auto& e : j)
    if (!all_finite(e)) return false;
  return true;
}

// Refuses a state whose printed terms are not all finite, naming the option they come from:
// H, g, Jc, the toes, the CoM and the potential energy depend on q alone, the rest on q̇ too.
void require_finite(const nlohmann::ordered_json& out) {
  for (const char* key : {"H", "g", "Jc", "toes", "com", "potential_energy"})
    if (!all_finite(out[key]))
      throw InputError(std::string("--q: ") + key + " is not finite (the values are too large)");
  for (const char* key : {"kinetic_energy", "C_qd", "Jcdot_qd"})
    if (!all_finite(out[key]))
      throw InputError(std::string("--qd: ") + key + " is not finite (the values are too large)");
}

}  // namespace

int run_model(const std::vector<std::string>& args) {
  po::options_description options("options");
  options.add_options()("q", po::value<std::string>()->required()->value_name("x,y,psi,q1,..,q6"),
                        "generalized coordinates (m, rad), 9 comma-separated values")(
      "qd", po::value<std::string>()->default_value("0,0,0,0,0,0,0,0,0")->value_name("9 values"),
      "generalized velocities (m/s, rad/s)");
  add_robot_option(options);
  po::variables_map vm;
  if (!parse_options("model", "--q Q [--qd QD] [--robot FILE]", options, args, vm)) return 0;

  const model::VectorQ q = parse_vector("q", vm["q"].as<std::string>(), model::kNq);
  const model::VectorQ qd = parse_vector("qd", vm["qd"].as<std::string>(), model::kNq);
  const model::Robot robot = robot_from(vm);

  model::Data data;
  model::compute_terms(robot, q, qd, data);
  const model::Energetics e = model::compute_energetics(robot, data);

  nlohmann::ordered_json out;
  out["q"] = list(q);
  out["qd"] = list(qd);
  out["H"] = rows(data.H);
  out["C_qd"] = list(data.C_qd);
  out["g"] = list(data.g);
  out["Jc"] = rows(data.Jc);
  out["Jcdot_qd"] = list(data.Jcdot_qd);
  out["toes"] = {list(data.leg[0].toe.p), list(data.leg[1].toe.p)};
  out["com"] = list(e.com);
  out["kinetic_energy"] = e.kinetic;
  out["potential_energy"] = e.potential;
  require_finite(out);
  std::cout << out.dump(2) << "\n";
  return 0;
}

}  // namespace biped9::cli
