// What the columns of biped9's CSV files hold, for axis labels.
#pragma once

#include <optional>
#include <string>

namespace biped9::render {

struct ColumnInfo {
  std::string quantity;  // "angle"
  std::string unit;      // "rad"
};

// The simulator's columns: t (time, s); x, y (position, m); psi, q1..q6 (angle, rad); xd, yd
// (velocity, m/s); psid, qd1..qd6 (angular velocity, rad/s); tau1..tau6 (torque, N·m); fx1,
// fy1, fx2, fy2 (force, N); n1, n2 (moment, N·m). The torso scenarios' x_k, psi_l, …: those of
// the name before the suffix _k or _l. Nothing for any other column.
std::optional<ColumnInfo> column_info(const std::string& column);

}  // namespace biped9::render
