#include "sim/flight_drift.hpp"

#include <cmath>

namespace biped9::sim {

FlightDrift flight_drift(const model::Energetics& e0, const model::Energetics& e, double t,
                         double gravity, const PushLoads& loads) {
  const double E0 = e0.kinetic + e0.potential, scale = e0.kinetic + std::abs(e0.potential);
  const model::Vector2 path =
      e0.com + t * e0.com_velocity + model::Vector2(0, -0.5 * gravity * t * t) + loads.com_position;
  return {std::abs(e.kinetic + e.potential - E0 - loads.energy) / scale,
          std::abs(e.com_velocity.x() - e0.com_velocity.x() - loads.com_velocity.x()),
          std::abs(e.angular_momentum - e0.angular_momentum - loads.angular_momentum),
          std::abs(e.com.y() - path.y()), (e.com - path).norm()};
}

}  // namespace biped9::sim
