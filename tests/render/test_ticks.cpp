// Axis ticks: steps of 1, 2 or 5 × 10^k at exact multiples, decades on log axes, and labels
// with the step's decimals, a real minus sign and powers of ten.
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "render/ticks.hpp"

namespace biped9 {
namespace {

TEST(Ticks, LinearStepIsNiceAndTicksAreItsMultiples) {
  const render::LinearTicks unit = render::linear_ticks({0, 1}, 5);
  EXPECT_EQ(unit.step, 0.2);
  ASSERT_EQ(unit.values.size(), 6u);
  for (int k = 0; k < 6; ++k) EXPECT_EQ(unit.values[k], k * 0.2);

  // Raw step 15.9 / 6 = 2.65 → 5: the multiples of 5 in [−3.7, 12.2].
  const render::LinearTicks wide = render::linear_ticks({-3.7, 12.2}, 6);
  EXPECT_EQ(wide.step, 5.0);
  EXPECT_EQ(wide.values, (std::vector<double>{0, 5, 10}));

  // Raw step 1e-3 / 4 = 2.5e-4 → 5e-4.
  const render::LinearTicks small = render::linear_ticks({1.0, 1.001}, 4);
  EXPECT_DOUBLE_EQ(small.step, 5e-4);
  EXPECT_EQ(small.values.size(), 3u);
}

TEST(Ticks, LogTicksAreDecadesWithMinorsBetween) {
  const render::LogTicks t = render::log_ticks({2e-4, 3e3}, 8);
  ASSERT_EQ(t.major.size(), 7u);  // 10^-3 … 10^3
  EXPECT_DOUBLE_EQ(t.major.front(), 1e-3);
  EXPECT_DOUBLE_EQ(t.major.back(), 1e3);
  // 2..9 × 10^-4 (8), six full decades (48), 2 and 3 × 10^3 (2).
  ASSERT_EQ(t.minor.size(), 58u);
  EXPECT_DOUBLE_EQ(t.minor.front(), 2e-4);
  EXPECT_DOUBLE_EQ(t.minor.back(), 3e3);

  // 13 decades for a target of 5: every third, and no minor ticks.
  const render::LogTicks sparse = render::log_ticks({1e-12, 1}, 5);
  EXPECT_EQ(sparse.major.size(), 5u);  // 10^-12, -9, -6, -3, 0
  EXPECT_DOUBLE_EQ(sparse.major[1], 1e-9);
  EXPECT_TRUE(sparse.minor.empty());
}

TEST(Ticks, LabelsCarryTheStepsDecimalsAndARealMinus) {
  EXPECT_EQ(render::format_tick(-1.5, 0.5), "\u22121.5");
  EXPECT_EQ(render::format_tick(-0.0, 0.5), "0.0");
  EXPECT_EQ(render::format_tick(-1e-17, 0.2), "0.0");  // rounding noise is not "−0.0"
  EXPECT_EQ(render::format_tick(0.04, 0.02), "0.04");
  EXPECT_EQ(render::format_tick(300, 100), "300");
  EXPECT_EQ(render::format_tick(2.5e6, 5e5), "2.5\u00d710\u2076");
  EXPECT_EQ(render::format_power_of_ten(-3), "10\u207b\u00b3");
  EXPECT_EQ(render::format_power_of_ten(0), "10\u2070");
  EXPECT_EQ(render::format_power_of_ten(12), "10\u00b9\u00b2");
  EXPECT_EQ(render::format_fixed(-0.1254, 3), "\u22120.125");
}

// A narrow range far from zero (t from 10⁶ to 10⁶ + 10⁻⁷ s, say): every tick its own label, the
// mantissa carrying the step's digits.
TEST(Ticks, NarrowRangesAtLargeOffsetsHaveDistinctLabels) {
  EXPECT_EQ(render::format_tick(1e6, 2e-8), "1.00000000000000\u00d710\u2076");
  EXPECT_EQ(render::format_tick(1e6 + 2e-8, 2e-8), "1.00000000000002\u00d710\u2076");
  EXPECT_EQ(render::format_tick(-3e9 + 0.5, 0.5), "\u22122.9999999995\u00d710\u2079");
  for (const auto& [offset, span] : std::vector<std::pair<double, double>>{
           {1e6, 1e-7}, {1e6, 1e-3}, {1e6, 5}, {-1e6, 1e-6}, {1e9, 1e-4}, {1e12, 0.1}, {3e15, 8}}) {
    for (const int target : {2, 5, 9}) {
      const render::LinearTicks t = render::linear_ticks({offset, offset + span}, target);
      ASSERT_GE(t.values.size(), 2u) << offset << " + " << span;
      std::vector<std::string> labels;
      for (const double v : t.values) labels.push_back(render::format_tick(v, t.step));
      for (std::size_t i = 1; i < labels.size(); ++i)
        EXPECT_NE(labels[i - 1], labels[i]) << offset << " + " << span << ", target " << target;
    }
  }
}

}  // namespace
}  // namespace biped9
