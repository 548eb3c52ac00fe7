// What the robot readers' fuzzers accept: a robot that satisfies what the readers promise
// (positive lengths, masses, inertias and gravity, com_fraction in [0, 1], a finite torso
// centre), or an InputError; anything else aborts, which libFuzzer reports as a crash.
#pragma once

#include <cmath>
#include <cstdlib>

#include "io/input_error.hpp"
#include "model/robot.hpp"

namespace biped9::fuzz {

inline bool takeable(const model::Robot& robot) {
  bool ok = robot.gravity > 0.0 && robot.torso.length > 0.0 && robot.torso.mass > 0.0 &&
            robot.torso.inertia > 0.0 && robot.torso.r_cv.allFinite();
  for (const auto& leg : robot.legs)
    for (const auto& link : leg)
      ok = ok && link.length > 0.0 && link.mass > 0.0 && link.inertia > 0.0 &&
           link.com_fraction >= 0.0 && link.com_fraction <= 1.0 && std::isfinite(link.length);
  return ok;
}

template <class Read>
void expect_robot_or_input_error(const Read& read) {
  try {
    if (!takeable(read())) std::abort();
  } catch (const InputError&) {
  }
}

}  // namespace biped9::fuzz
