// A simulated trajectory as the renderer reads it from a CSV in the simulator's format: time
// t (s), q = (x, y, psi, q1..q6) (m, rad; in the order of docs/CONVENTIONS.md) and, when
// present, the contact phase, the toe wrenches fx1, fy1, n1, fx2, fy2, n2 (N, N·m, Σ0) and the
// pushes' force on the torso's CoM push_fx, push_fy (N, Σ0).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "io/csv.hpp"
#include "model/phase.hpp"
#include "model/robot.hpp"

namespace biped9::render {

using model::Phase;
// The table's phase column; throws InputError naming the file, the line and the text for a
// cell that is not a phase.
std::vector<Phase> read_phases(const io::CsvTable& table);

// The contact wrench at a toe (docs/CONVENTIONS.md "Contact"), Σ0.
struct Wrench {
  double fx = 0, fy = 0;  // N
  double n = 0;           // N·m about the toe
};

// The trajectory at one instant, interpolated between its rows (sim::Sample is a simulator's
// output sample, with more than a frame draws).
struct TrajectoryPoint {
  double t = 0;  // s
  model::VectorQ q = model::VectorQ::Zero();
  std::optional<Phase> phase;                   // absent when the CSV has no phase column
  std::optional<std::array<Wrench, 2>> wrench;  // absent without the force columns
  std::optional<model::Vector2> push;  // on the torso's CoM, N, Σ0; absent without its columns
};

// A run of consecutive rows in which a leg touches the ground.
struct Stance {
  int leg = 0;
  double t_begin = 0, t_end = 0;  // s: first and last row of the run
  model::VectorQ q_begin;         // the pose at touchdown
};

// The frames a trajectory is read for, at t_origin + k / fps (k = 0, 1, …; t_origin the first
// row's t when not given): only the rows that those times fall between are held.
struct FrameTimes {
  double fps = 30;
  std::optional<double> t_origin;
};

class Trajectory {
 public:
  // From a table with at least the columns t and q (fx1, fy1, n1, fx2, fy2, n2 and phase
  // optional); the names of the q and wrench columns end in `suffix` (as "x_b2d", "fy1_b2d"
  // in biped9 compare's CSV). Throws InputError (the table's messages) for a missing column, a
  // t that does not increase, or an unknown phase.
  static Trajectory from_table(const io::CsvTable& table, const std::string& suffix = "");
  // From a file, read as a stream: only the columns above are parsed, and with `frames` only
  // the rows each frame time lies between (t_i ≤ t < t_{i+1}) and the first and last are held,
  // so that at() gives at those times what the whole trajectory gives; stances() and
  // has_push() still see every row.
  static Trajectory read(const std::string& file, const std::string& suffix = "",
                         const std::optional<FrameTimes>& frames = std::nullopt);
  // The same from the CSV's text, named `name` in messages.
  static Trajectory parse(const std::string& text, const std::string& name,
                          const std::string& suffix = "",
                          const std::optional<FrameTimes>& frames = std::nullopt);
  std::size_t rows() const { return t_.size(); }  // the rows held

  double t_begin() const { return t_.front(); }
  double t_end() const { return t_.back(); }

  // The state at time t (clamped to [t_begin, t_end]): q and the wrenches interpolated
  // linearly between the neighbouring rows, the phase and the push those of the row at or
  // before t (a push starts and stops between rows: interpolated, it would ramp).
  TrajectoryPoint at(double t) const;
  // Whether a push acts at some row (a nonzero push).
  bool has_push() const { return has_push_; }
  // The stances of both legs (empty without a phase column), in order of touchdown.
  const std::vector<Stance>& stances() const { return stances_; }

 private:
  struct Row;
  static Trajectory from_reader(io::CsvReader& reader, const std::string& suffix,
                                const std::optional<FrameTimes>& frames);
  void hold(const Row& row);  // appends the row to the vectors
  void see(const Row& row);   // adds the row to the stances and the push flag
  std::vector<double> t_;
  std::vector<model::VectorQ> q_;
  std::vector<Phase> phase_;                   // empty without a phase column
  std::vector<std::array<Wrench, 2>> wrench_;  // empty without the force columns
  std::vector<model::Vector2> push_;           // empty without the push columns
  std::vector<Stance> stances_;
  std::array<std::size_t, 2> open_ = {0, 0};  // 1 + index in stances_ of each leg's, 0: none
  bool has_push_ = false;
};

}  // namespace biped9::render
