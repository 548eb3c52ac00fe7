// What a flight conserves, measured against its first sample: with no contact and no torque
// from outside, the total energy E = K + V, the CoM's horizontal velocity ċ_x and the angular
// momentum about the CoM L stay constant, and the CoM follows the parabola
// c(t) = c(0) + ċ(0) t − g t² ĵ / 2; pushes (push_loads.hpp) add their work to E, their impulse
// to M ċ, their moment about the CoM to L and their displacement to c. The flight checks
// (sim/checks) and the report's drift plot measure these same numbers.
#pragma once

#include "model/energy.hpp"
#include "sim/push_loads.hpp"

namespace biped9::sim {

struct FlightDrift {
  double energy;            // |E − E0 − W| / (K0 + |V0|), relative (no unit)
  double com_velocity_x;    // |ċ_x − ċ_x(0) − J_x / M|, m/s
  double angular_momentum;  // |L − L0 − A|, kg·m²/s
  double com_height;        // |c_y − parabola_y − D_y / M|, m
  double com_position;      // ‖c − parabola − D / M‖, m
};

// The drift at E, t seconds after the flight's first sample E0; gravity g in m/s²; LOADS the
// pushes' from E0 to E (none: the unforced flight).
FlightDrift flight_drift(const model::Energetics& e0, const model::Energetics& e, double t,
                         double gravity, const PushLoads& loads = {});

}  // namespace biped9::sim
