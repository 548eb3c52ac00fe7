// The columns of biped9's CSV files, one table for every writer (sim::write_csv, biped9
// compare, the report's Box2D side), every reader (render::Trajectory) and the axis labels of
// biped9 plot. A file's header is groups of these in a fixed order (docs/simulator.md,
// "biped9 compare", "biped9 report"); biped9 compare's ragdoll columns carry the suffix _b2d.
#pragma once

#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "model/robot.hpp"

namespace biped9::sim {

struct CsvColumn {
  const char* name;      // "q1"
  const char* quantity;  // "angle"
  const char* unit;      // "rad"; empty for text (the phase)
};

inline constexpr CsvColumn kTimeColumn = {"t", "time", "s"};
inline constexpr CsvColumn kPhaseColumn = {"phase", "contact phase", ""};
// q = (x, y, psi, q1..q6), in the order of docs/CONVENTIONS.md.
inline constexpr std::array<CsvColumn, model::kNq> kQColumns = {{
    {"x", "position", "m"},
    {"y", "position", "m"},
    {"psi", "angle", "rad"},
    {"q1", "angle", "rad"},
    {"q2", "angle", "rad"},
    {"q3", "angle", "rad"},
    {"q4", "angle", "rad"},
    {"q5", "angle", "rad"},
    {"q6", "angle", "rad"},
}};
inline constexpr std::array<CsvColumn, model::kNq> kQdColumns = {{
    {"xd", "velocity", "m/s"},
    {"yd", "velocity", "m/s"},
    {"psid", "angular velocity", "rad/s"},
    {"qd1", "angular velocity", "rad/s"},
    {"qd2", "angular velocity", "rad/s"},
    {"qd3", "angular velocity", "rad/s"},
    {"qd4", "angular velocity", "rad/s"},
    {"qd5", "angular velocity", "rad/s"},
    {"qd6", "angular velocity", "rad/s"},
}};
inline constexpr std::array<CsvColumn, 6> kTauColumns = {{
    {"tau1", "torque", "N·m"},
    {"tau2", "torque", "N·m"},
    {"tau3", "torque", "N·m"},
    {"tau4", "torque", "N·m"},
    {"tau5", "torque", "N·m"},
    {"tau6", "torque", "N·m"},
}};
// The toe wrenches F_c = (fx1, fy1, n1, fx2, fy2, n2) in Σ0 (docs/CONVENTIONS.md "Contact").
inline constexpr std::array<CsvColumn, model::kNc> kWrenchColumns = {{
    {"fx1", "force", "N"},
    {"fy1", "force", "N"},
    {"n1", "moment", "N·m"},
    {"fx2", "force", "N"},
    {"fy2", "force", "N"},
    {"n2", "moment", "N·m"},
}};
inline constexpr std::array<CsvColumn, 2> kComColumns = {{
    {"com_x", "position", "m"},
    {"com_y", "position", "m"},
}};
// A run's diagnostics after the wrenches: CoM velocity, energies, angular momentum about the
// CoM, the controller's torso references and tracking error, the held toes' drift.
inline constexpr std::array<CsvColumn, 10> kDiagnosticColumns = {{
    {"com_xd", "velocity", "m/s"},
    {"com_yd", "velocity", "m/s"},
    {"kinetic", "energy", "J"},
    {"potential", "energy", "J"},
    {"L_com", "angular momentum", "kg·m²/s"},
    {"x_ref", "position", "m"},
    {"y_ref", "position", "m"},
    {"psi_ref", "angle", "rad"},
    {"e_track", "distance", "m"},
    {"drift", "distance", "m"},
}};
inline constexpr std::array<CsvColumn, 8> kFootColumns = {{
    {"ankle1_x", "position", "m"},
    {"ankle1_y", "position", "m"},
    {"ankle2_x", "position", "m"},
    {"ankle2_y", "position", "m"},
    {"toe1_x", "position", "m"},
    {"toe1_y", "position", "m"},
    {"toe2_x", "position", "m"},
    {"toe2_y", "position", "m"},
}};
inline constexpr std::array<CsvColumn, 2> kPushColumns = {{
    {"push_fx", "force", "N"},
    {"push_fy", "force", "N"},
}};
// The torso scenarios: the pose by Kirchhoff's (_k) and Lagrange's (_l) equations and the
// paper's e_p (Fig. 5).
inline constexpr std::array<CsvColumn, 7> kTorsoColumns = {{
    {"x_k", "position", "m"},
    {"y_k", "position", "m"},
    {"psi_k", "angle", "rad"},
    {"x_l", "position", "m"},
    {"y_l", "position", "m"},
    {"psi_l", "angle", "rad"},
    {"e_p", "distance", "m"},
}};
// The report's Box2D side after the ragdoll's CoM: the model-to-ragdoll CoM distance, the
// largest joint-angle difference and the ragdoll's held-toe drift.
inline constexpr std::array<CsvColumn, 3> kRagdollErrorColumns = {{
    {"com_error", "distance", "m"},
    {"angle_error", "angle", "rad"},
    {"drift", "distance", "m"},
}};

// biped9 compare's last column: 1 when a transition of the interval ending at the row is
// applied at the row's time, after the ragdoll's last step (its wrench metrics skip the row).
inline constexpr CsvColumn kWrenchBeforeSwitchColumn = {"wrench_before_switch", "flag", ""};

// The suffix of biped9 compare's ragdoll columns ("x_b2d").
inline constexpr std::string_view kBox2dSuffix = "_b2d";

// Appends the names of GROUP, each followed by SUFFIX, to COLUMNS.
void append_names(std::vector<std::string>& columns, std::span<const CsvColumn> group,
                  std::string_view suffix = "");

// The header of a simulated run: t, phase, q, q̇, τ, the wrenches, the CoM, the diagnostics,
// the feet and the push.
std::vector<std::string> run_columns();
// The header of a torso scenario's run: t, then the torso columns.
std::vector<std::string> torso_columns();
// The header of biped9 compare's CSV: t, q, q_b2d, the CoM and com_*_b2d, the wrenches and
// their _b2d, phase, drift_b2d, wrench_before_switch.
std::vector<std::string> compare_columns();
// The header of biped9 compare --engine mujoco's CSV: t, phase, then the residual of each row
// of the equations of motion in MuJoCo's terms, x_residual..q6_residual (N, N·m).
std::vector<std::string> mujoco_residual_columns();
// The header of the report's Box2D side (the ragdoll's run in the run's format): t, phase, q,
// the wrenches, the CoM, then com_error, angle_error, drift.
std::vector<std::string> ragdoll_columns();

// The column named NAME, or NAME without the suffix _b2d; nothing for another name.
std::optional<CsvColumn> find_column(std::string_view name);

}  // namespace biped9::sim
