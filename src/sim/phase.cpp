#include "sim/phase.hpp"

namespace biped9::sim {

const char* phase_name(Phase phase) {
  switch (phase) {
    case Phase::flight:
      return "flight";
    case Phase::single1:
      return "single1";
    case Phase::single2:
      return "single2";
    case Phase::double_support:
      return "double";
  }
  return "?";
}

model::Contacts contacts_of(Phase phase) {
  return {phase == Phase::single1 || phase == Phase::double_support,
          phase == Phase::single2 || phase == Phase::double_support};
}

Phase phase_of(model::Contacts c) {
  if (c.foot1 && c.foot2) return Phase::double_support;
  if (c.foot1) return Phase::single1;
  if (c.foot2) return Phase::single2;
  return Phase::flight;
}

}  // namespace biped9::sim
