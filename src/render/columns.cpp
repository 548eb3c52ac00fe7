// Column names to quantities: an exact table for the unnumbered columns, prefixes followed by
// a leg or joint digit for the numbered ones.
#include "render/columns.hpp"

#include <array>
#include <cctype>
#include <utility>

namespace biped9::render {

std::optional<ColumnInfo> column_info(const std::string& column) {
  static const std::array<std::pair<const char*, ColumnInfo>, 7> kNamed = {{
      {"t", {"time", "s"}},
      {"x", {"position", "m"}},
      {"y", {"position", "m"}},
      {"psi", {"angle", "rad"}},
      {"xd", {"velocity", "m/s"}},
      {"yd", {"velocity", "m/s"}},
      {"psid", {"angular velocity", "rad/s"}},
  }};
  static const std::array<std::pair<const char*, ColumnInfo>, 6> kNumbered = {{
      {"q", {"angle", "rad"}},
      {"qd", {"angular velocity", "rad/s"}},
      {"tau", {"torque", "N·m"}},
      {"fx", {"force", "N"}},
      {"fy", {"force", "N"}},
      {"n", {"moment", "N·m"}},
  }};
  std::string base = column;
  if (base.size() > 2 && base[base.size() - 2] == '_' && (base.back() == 'k' || base.back() == 'l'))
    base.resize(base.size() - 2);
  for (const auto& [name, info] : kNamed)
    if (base == name) return info;
  if (base.size() >= 2 && std::isdigit(static_cast<unsigned char>(base.back()))) {
    const std::string prefix = base.substr(0, base.size() - 1);
    for (const auto& [name, info] : kNumbered)
      if (prefix == name) return info;
  }
  return std::nullopt;
}

}  // namespace biped9::render
