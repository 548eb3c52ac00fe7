// The flight's conserved quantities against their closed forms at constructed states.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/flight_drift.hpp"

namespace biped9::sim {
namespace {

model::Energetics state(double kinetic, double potential, model::Vector2 com,
                        model::Vector2 com_velocity, double angular_momentum) {
  return {kinetic, potential, com, com_velocity, model::Vector2::Zero(), angular_momentum};
}

TEST(FlightDrift, NoDriftAtTheStartAndOnTheParabola) {
  const model::Energetics e0 = state(3.0, -1.0, {0.5, 2.0}, {1.0, 4.0}, 0.25);
  const FlightDrift at0 = flight_drift(e0, e0, 0.0, 9.81);
  EXPECT_EQ(at0.energy, 0.0);
  EXPECT_EQ(at0.com_velocity_x, 0.0);
  EXPECT_EQ(at0.angular_momentum, 0.0);
  EXPECT_EQ(at0.com_height, 0.0);
  EXPECT_EQ(at0.com_position, 0.0);
  // Half a second later on the parabola 2 + 4 t − 9.81 t² / 2 = 2.77375 m, energy kept.
  const model::Energetics e = state(2.0, 0.0, {1.0, 2.77375}, {1.0, -0.905}, 0.25);
  const FlightDrift d = flight_drift(e0, e, 0.5, 9.81);
  EXPECT_EQ(d.energy, 0.0);
  EXPECT_EQ(d.com_velocity_x, 0.0);
  EXPECT_EQ(d.angular_momentum, 0.0);
  EXPECT_NEAR(d.com_height, 0.0, 4.5e-16);  // a few ulp of 2.77
  EXPECT_NEAR(d.com_position, 0.0, 4.5e-16);
}

TEST(FlightDrift, EachQuantityMeasuresItsOwnDeparture) {
  const model::Energetics e0 = state(3.0, -1.0, {0.5, 2.0}, {1.0, 4.0}, 0.25);
  // E0 = 2 J, scale K0 + |V0| = 4 J: E = 2.5 J is 0.125 off; ċ_x 0.75 m/s off, L 0.5 off,
  // c_y 0.25 m above the parabola's 2.77375 m and c_x 0.3 m ahead of its 1 m.
  const model::Energetics e = state(3.5, -1.0, {1.3, 3.02375}, {1.75, -0.905}, -0.25);
  const FlightDrift d = flight_drift(e0, e, 0.5, 9.81);
  EXPECT_EQ(d.energy, 0.125);
  EXPECT_EQ(d.com_velocity_x, 0.75);
  EXPECT_EQ(d.angular_momentum, 0.5);
  EXPECT_NEAR(d.com_height, 0.25, 1e-15);
  EXPECT_NEAR(d.com_position, std::hypot(0.3, 0.25), 1e-15);
}

}  // namespace
}  // namespace biped9::sim
