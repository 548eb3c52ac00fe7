// What the ragdoll tests share: Table II's robot and a comparison's metric by name.
#pragma once

#include <stdexcept>
#include <string>

#include "model/robot.hpp"
#include "ragdoll/compare.hpp"

namespace biped9::test {

inline const model::Robot kRobot = model::Robot::table2();

inline const ragdoll::Metric& metric(const ragdoll::Comparison& c, const std::string& name) {
  for (const ragdoll::Metric& m : c.metrics)
    if (m.name == name) return m;
  throw std::runtime_error("no metric " + name);
}

}  // namespace biped9::test
