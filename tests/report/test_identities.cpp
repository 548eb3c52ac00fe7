// The model identities of the report at the states of a real flight: each measured near the
// precision the derivatives allow, and a broken state (NaN) failing every identity.
#include <gtest/gtest.h>

#include <cmath>

#include "report/identities.hpp"
#include "sim/run.hpp"
#include "support/number_after.hpp"

namespace biped9::report {
namespace {

const model::Robot kRobot = model::Robot::table2();

std::vector<sim::Sample> flight_samples() {
  sim::Scenario s = sim::find_scenario("flight");
  s.duration = 0.2;
  return sim::run_scenario(s, kRobot).sim.samples;
}

TEST(Identities, HoldAtTheStatesOfAFlight) {
  const std::vector<sim::Check> checks = model_identity_checks(kRobot, flight_samples(), 10);
  ASSERT_EQ(checks.size(), 6u);
  for (const sim::Check& c : checks) {
    EXPECT_TRUE(c.pass()) << c.name << " " << c.value;
    EXPECT_NE(c.detail.find("of 10 sampled states"), std::string::npos) << c.detail;
  }
  EXPECT_LT(checks[0].value, 1e-15);  // symmetric to rounding
  EXPECT_GT(checks[1].value, 1e-5);   // λ_min / λ_max of Table II, well away from singular
  EXPECT_LT(checks[2].value, 1e-14);  // ½ q̇ᵀ H q̇ against the sum over bodies
  EXPECT_LT(checks[3].value, 1e-8);
  EXPECT_LT(checks[4].value, 1e-9);
  EXPECT_LT(checks[5].value, 1e-9);
}

TEST(Identities, AtRestTheSkewIdentityIsExact) {
  // q̇ = 0: Ḣ = 0 and C = 0, nothing to divide; the other identities still hold.
  std::vector<sim::Sample> samples(1, flight_samples().front());
  samples[0].qd.setZero();
  const std::vector<sim::Check> checks = model_identity_checks(kRobot, samples, 10);
  EXPECT_EQ(checks[3].value, 0.0);
  EXPECT_EQ(checks[2].value, 0.0);
  for (const sim::Check& c : checks) EXPECT_TRUE(c.pass()) << c.name;
  EXPECT_NE(checks[0].detail.find("of 1 sampled states"), std::string::npos);
}

TEST(Identities, ANaNStateFailsEveryIdentity) {
  std::vector<sim::Sample> samples = flight_samples();
  samples.back().q(4) = std::nan("");
  for (const sim::Check& c : model_identity_checks(kRobot, samples, 3)) {
    EXPECT_FALSE(c.pass()) << c.name;
    EXPECT_TRUE(std::isnan(c.value)) << c.name;
    EXPECT_EQ(test::number_after(c.detail, "t = "), 0.2) << c.detail;  // the NaN's sample
  }
}

TEST(Identities, NoSamplesNoChecks) {
  EXPECT_TRUE(model_identity_checks(kRobot, {}, 10).empty());
}

}  // namespace
}  // namespace biped9::report
