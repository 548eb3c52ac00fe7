// Nice ticks (Heckbert, "Nice numbers for graph labels", Graphics Gems, 1990): the raw step
// (max − min) / target is rounded to m · 10^k with m ∈ {1, 2, 5} (the smallest that is ≥ the
// raw step's mantissa, so there are at most about `target` ticks), and the ticks are the
// multiples of the step inside the range, computed as integers times the step so that they
// carry no accumulated rounding. Log axes: ticks at the integer exponents, thinned to every
// m-th decade with m = ⌈decades / target⌉.
#include "render/ticks.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace biped9::render {

LinearTicks linear_ticks(const AxisRange& range, int target) {
  const double span = range.max - range.min;
  const double raw = span / std::max(target, 1);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double mantissa = raw / magnitude;
  LinearTicks out;
  out.step = (mantissa <= 1 ? 1 : mantissa <= 2 ? 2 : mantissa <= 5 ? 5 : 10) * magnitude;
  const double first = std::ceil(range.min / out.step - 1e-9);
  const double last = std::floor(range.max / out.step + 1e-9);
  for (double k = first; k <= last; ++k) out.values.push_back(k * out.step);
  return out;
}

LogTicks log_ticks(const AxisRange& range, int target) {
  const int first = static_cast<int>(std::ceil(std::log10(range.min) - 1e-9));
  const int last = static_cast<int>(std::floor(std::log10(range.max) + 1e-9));
  const int every = std::max(1, static_cast<int>(std::ceil((last - first + 1.0) / target)));
  LogTicks out;
  for (int k = first; k <= last; ++k)
    if ((k - first) % every == 0) out.major.push_back(std::pow(10.0, k));
  if (every == 1)
    for (int k = first - 1; k <= last; ++k)
      for (int m = 2; m <= 9; ++m) {
        const double v = m * std::pow(10.0, k);
        if (v >= range.min && v <= range.max) out.minor.push_back(v);
      }
  return out;
}

std::string format_fixed(double value, int decimals) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, std::fabs(value),
                                    std::chars_format::fixed, decimals);
  const std::string digits(buffer, result.ptr);
  const bool zero = digits.find_first_not_of("0.") == std::string::npos;
  return (value < 0 && !zero ? "\u2212" : "") + digits;
}

std::string format_power_of_ten(int exponent) {
  static const char* const kSuperscripts[] = {"\u2070", "\u00b9", "\u00b2", "\u00b3", "\u2074",
                                              "\u2075", "\u2076", "\u2077", "\u2078", "\u2079"};
  std::string out = "10";
  if (exponent < 0) out += "\u207b";
  for (const char c : std::to_string(std::abs(exponent))) out += kSuperscripts[c - '0'];
  return out;
}

std::string format_tick(double value, double step) {
  const int step_exponent = static_cast<int>(std::floor(std::log10(step) + 1e-9));
  if (value != 0 && (std::fabs(value) >= 1e5 || step_exponent < -5)) {
    // m × 10^k with the mantissa's decimals down to the step's: ticks 2 × 10⁻⁸ apart at 10⁶
    // take 14 ("1.00000000000002×10⁶"), so that no two ticks share a label.
    const int exponent = static_cast<int>(std::floor(std::log10(std::fabs(value)) + 1e-9));
    const double mantissa = value / std::pow(10.0, exponent);
    return format_fixed(mantissa, std::max(0, exponent - step_exponent)) + "\u00d7" +
           format_power_of_ten(exponent);
  }
  return format_fixed(value, std::max(0, -step_exponent));  // 1 decimal for 0.5, 2 for 0.02
}

}  // namespace biped9::render
