// libFuzzer target: sim::load_scenario_text on arbitrary bytes, then the gait plan of a gait
// scenario for the Table II robot. A scenario (and plan) or an InputError are the only
// acceptable answers.
#include <cstddef>
#include <cstdint>
#include <string>

#include "io/input_error.hpp"
#include "sim/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const biped9::model::Robot robot = biped9::model::Robot::table2();
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const biped9::sim::Scenario s = biped9::sim::load_scenario_text(text, "fuzz.json");
    using biped9::sim::ScenarioKind;
    if (s.kind == ScenarioKind::step || s.kind == ScenarioKind::walk ||
        s.kind == ScenarioKind::jump)
      biped9::sim::plan_of(s, robot);
  } catch (const biped9::InputError&) {
  }
  return 0;
}
