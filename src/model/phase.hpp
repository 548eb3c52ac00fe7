// The contact phases of (46) and their names in CSV files and logs.
#pragma once

#include <optional>
#include <string>

#include "model/dynamics.hpp"

namespace biped9::model {

enum class Phase { flight, single1, single2, double_support };

const char* phase_name(Phase phase);  // "flight", "single1", "single2", "double"
std::optional<Phase> parse_phase(const std::string& name);  // phase_name's inverse, or nullopt
// For people: "flight", "single support, leg 1", "single support, leg 2", "double support".
const char* phase_label(Phase phase);
model::Contacts contacts_of(Phase phase);
Phase phase_of(model::Contacts contacts);
inline Phase single_on(int leg) {
  return leg == 0 ? Phase::single1 : Phase::single2;
}
inline bool single(Phase p) {
  return p == Phase::single1 || p == Phase::single2;
}
// The leg a single support stands on (0 or 1).
inline int stance_leg(Phase p) {
  return p == Phase::single1 ? 0 : 1;
}
// Whether leg (0 or 1) touches the ground in `phase`.
inline bool in_contact(Phase phase, int leg) {
  const model::Contacts c = contacts_of(phase);
  return leg == 0 ? c.foot1 : c.foot2;
}

}  // namespace biped9::model
