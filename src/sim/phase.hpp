// The contact phases of (46) and their names in CSV files and logs.
#pragma once

#include <string>

#include "model/dynamics.hpp"

namespace biped9::sim {

enum class Phase { flight, single1, single2, double_support };

const char* phase_name(Phase phase);  // "flight", "single1", "single2", "double"
model::Contacts contacts_of(Phase phase);
Phase phase_of(model::Contacts contacts);
inline Phase single_on(int leg) {
  return leg == 0 ? Phase::single1 : Phase::single2;
}

}  // namespace biped9::sim
