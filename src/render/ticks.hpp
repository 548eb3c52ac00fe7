// Axis ticks and their labels for plots and the ground scale.
#pragma once

#include <string>
#include <vector>

namespace biped9::render {

// A closed interval of an axis, in data units.
struct AxisRange {
  double min = 0, max = 1;
};

// Evenly spaced "nice" ticks (step 1, 2 or 5 × 10^k, multiples of the step) inside `range`,
// about `target` of them (at least 2 when the range allows).
struct LinearTicks {
  double step = 1;
  std::vector<double> values;
};
LinearTicks linear_ticks(const AxisRange& range, int target);

// Decades 10^k inside a positive `range` (every m-th decade when there are more than
// `target`) and, when every decade has its tick, the 2..9 · 10^k between them.
struct LogTicks {
  std::vector<double> major;
  std::vector<double> minor;
};
LogTicks log_ticks(const AxisRange& range, int target);

// `value` with the decimals that `step` needs ("0.02", "−1.5", "10"), a real minus sign,
// never "−0"; beyond 10^±5 as a power of ten ("2×10⁶") with as many digits as the step needs
// ("1.0000001×10⁶" for a step of 0.1), so that ticks one step apart differ.
std::string format_tick(double value, double step);
// 10^k as "10⁻³", "10⁰", "10²".
std::string format_power_of_ten(int exponent);
// `value` with `decimals` fixed decimals and a real minus sign ("−0.125").
std::string format_fixed(double value, int decimals);

}  // namespace biped9::render
