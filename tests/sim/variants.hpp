// Random variants of a gait scenario and of Table II, for the generated tests: every draw
// comes from the caller's generator, so a seed fixes the whole population.
#pragma once

#include <cmath>
#include <map>
#include <random>
#include <string>

#include "model/robot.hpp"
#include "sim/gait_file.hpp"
#include "sim/robot_file.hpp"
#include "sim/scenario.hpp"

namespace biped9::test {

enum class Spread {
  wide,  // gait fields from a quarter to four times the default (log-uniform), zero sometimes
         // where allowed, steps 1 to 1000; robot masses, lengths, inertias within ±30 %
  near,  // every gait field and the robot within ±20 %, steps 1 to 20
};

struct Variant {
  sim::Scenario scenario;
  model::Robot robot;
  std::string label;      // "walk variant 12"
  std::string file_text;  // a gait file's variant: its text (scenario.source names it), loaded
                          // with the run; empty: the scenario as it is
};

// Every number of a gait file's phases (durations, toes, heights, travels, targets, speeds),
// drawn as make_variant draws a gait field: FACTOR(x) for each.
template <class Factor>
void vary_numbers(nlohmann::ordered_json& j, Factor factor) {
  if (j.is_number()) j = factor(j.get<double>());
  if (j.is_array() || j.is_object())
    for (auto& x : j) vary_numbers(x, factor);
}

// A variant of the gait file that `biped9 simulate --scenario BASE --print-phases` writes: every
// number of its phases varied, read back from its text with the run (so the reader's ranges and
// the compiler's rules meet it); a foothold (a toe x in toes or swing_to) is drawn once for all
// the phases that name it, so that the phases still agree on where the feet stand.
inline Variant make_phase_variant(const std::string& base, Spread spread, int index,
                                  std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  nlohmann::ordered_json file =
      sim::gait_file_json(sim::find_scenario(base), model::Robot::table2());
  const auto factor = [&](double x) {
    if (spread == Spread::near) return x * (1.0 + 0.2 * (2.0 * unit(rng) - 1.0));
    if (unit(rng) < 0.1) return 0.0;
    return x * std::exp(std::log(4.0) * (2.0 * unit(rng) - 1.0));
  };
  std::map<double, double> footholds;
  const auto foothold = [&](double x) {
    if (!footholds.contains(x)) footholds[x] = factor(x);
    return footholds[x];
  };
  for (auto& phase : file["phases"])
    for (auto& [key, value] : phase.items()) {
      if (key == "toes" || key == "swing_to")
        vary_numbers(value, foothold);
      else
        vary_numbers(value, factor);
    }
  Variant v{sim::Scenario{}, model::Robot::table2(),
            "gait-" + base + " variant " + std::to_string(index), ""};
  v.scenario.source = "gait-" + base + "-variant-" + std::to_string(index) + ".json";
  v.file_text = file.dump();
  return v;
}

inline Variant make_variant(const std::string& kind, Spread spread, int index,
                            std::mt19937_64& rng) {
  if (kind.starts_with("gait-")) return make_phase_variant(kind.substr(5), spread, index, rng);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto factor = [&](double spread_) { return 1.0 + spread_ * (2.0 * unit(rng) - 1.0); };
  Variant v{sim::find_scenario(kind), model::Robot::table2(),
            kind + " variant " + std::to_string(index), ""};
  v.scenario.source = kind + "-variant-" + std::to_string(index) + ".json";
  v.scenario.name = kind + "-variant-" + std::to_string(index);
  for (const sim::GaitField& f : sim::gait_fields(v.scenario)) {
    if (spread == Spread::near) {
      *f.value *= factor(0.2);
    } else if (f.zero_ok && unit(rng) < 0.1) {
      *f.value = 0.0;
    } else {
      *f.value *= std::exp(std::log(4.0) * (2.0 * unit(rng) - 1.0));
    }
  }
  if (v.scenario.kind == sim::ScenarioKind::walk) {
    const double top = spread == Spread::near ? 20.0 : 1000.0;
    v.scenario.walk.steps = int(std::floor(std::exp(std::log(top + 1.0) * unit(rng))));
    v.scenario.walk.steps = std::clamp(v.scenario.walk.steps, 1, int(top));
  }
  const double robot_spread = spread == Spread::near ? 0.2 : 0.3;
  for (auto& [path, value] : sim::robot_fields(v.robot)) {
    const bool scaled =
        path.ends_with(".length") || path.ends_with(".mass") || path.ends_with(".inertia");
    if (scaled) *value *= factor(robot_spread);
  }
  return v;
}

}  // namespace biped9::test
