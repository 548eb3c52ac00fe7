#include "model/phase.hpp"

namespace biped9::model {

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

std::optional<Phase> parse_phase(const std::string& name) {
  for (const Phase p : {Phase::flight, Phase::single1, Phase::single2, Phase::double_support})
    if (name == phase_name(p)) return p;
  return std::nullopt;
}

const char* phase_label(Phase phase) {
  switch (phase) {
    case Phase::flight:
      return "flight";
    case Phase::single1:
      return "single support, leg 1";
    case Phase::single2:
      return "single support, leg 2";
    case Phase::double_support:
      return "double support";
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

}  // namespace biped9::model
