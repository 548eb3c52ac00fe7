// The number that follows `prefix` in `text` (strtod's reading), NaN if the prefix is absent:
// a message's numbers asserted as numbers, whatever their formatting.
#pragma once

#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>

namespace biped9::test {

inline double number_after(const std::string& text, const std::string& prefix) {
  const std::size_t at = text.find(prefix);
  if (at == std::string::npos) return std::numeric_limits<double>::quiet_NaN();
  const char* start = text.c_str() + at + prefix.size();
  char* end = nullptr;
  const double x = std::strtod(start, &end);
  return end == start ? std::numeric_limits<double>::quiet_NaN() : x;
}

}  // namespace biped9::test
