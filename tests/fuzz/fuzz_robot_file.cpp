// libFuzzer target: sim::load_robot_text on arbitrary bytes. A robot or an InputError are the
// only acceptable answers; a loaded robot must satisfy what the loader promises (positive
// lengths, masses, inertias and gravity, com_fraction in [0, 1], finite torso centre).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "io/input_error.hpp"
#include "sim/robot_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const biped9::model::Robot robot = biped9::sim::load_robot_text(text, "fuzz.json");
    bool ok = robot.gravity > 0.0 && robot.torso.length > 0.0 && robot.torso.mass > 0.0 &&
              robot.torso.inertia > 0.0 && robot.torso.r_cv.allFinite();
    for (const auto& leg : robot.legs)
      for (const auto& link : leg)
        ok = ok && link.length > 0.0 && link.mass > 0.0 && link.inertia > 0.0 &&
             link.com_fraction >= 0.0 && link.com_fraction <= 1.0 && std::isfinite(link.length);
    if (!ok) std::abort();
  } catch (const biped9::InputError&) {
  }
  return 0;
}
