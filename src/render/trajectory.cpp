// Sampling a trajectory between its rows: for t_i ≤ t ≤ t_{i+1}, with s = (t − t_i) /
// (t_{i+1} − t_i), every number is (1 − s) v_i + s v_{i+1}; the phase is the row i's (a
// phase holds from its first row until the next phase's first row).
#include "render/trajectory.hpp"

#include <algorithm>

#include "io/input_error.hpp"
#include "sim/csv_schema.hpp"

namespace biped9::render {
namespace {

constexpr std::array<double Wrench::*, 3> kWrenchFields = {&Wrench::fx, &Wrench::fy, &Wrench::n};

}  // namespace

std::vector<Phase> read_phases(const io::CsvTable& table) {
  std::vector<Phase> out;
  const std::vector<std::string> text = table.text(sim::kPhaseColumn.name);
  for (std::size_t i = 0; i < text.size(); ++i) {
    const std::optional<Phase> phase = sim::parse_phase(text[i]);
    if (!phase)
      table.fail(i, sim::kPhaseColumn.name,
                 "'" + text[i] + "' is not flight, single1, single2 or double");
    out.push_back(*phase);
  }
  return out;
}

Trajectory Trajectory::read(const std::string& file, const std::string& suffix) {
  return from_table(io::CsvTable::read(file), suffix);
}

Trajectory Trajectory::from_table(const io::CsvTable& table, const std::string& suffix) {
  Trajectory out;
  out.t_ = table.increasing(sim::kTimeColumn.name);

  out.q_.resize(table.rows());
  for (int k = 0; k < model::kNq; ++k) {
    const std::vector<double> column = table.numbers(sim::kQColumns[k].name + suffix);
    for (std::size_t i = 0; i < column.size(); ++i) out.q_[i](k) = column[i];
  }

  if (table.has(sim::kPhaseColumn.name)) out.phase_ = read_phases(table);

  if (std::all_of(sim::kWrenchColumns.begin(), sim::kWrenchColumns.end(),
                  [&](const sim::CsvColumn& c) { return table.has(c.name + suffix); })) {
    out.wrench_.resize(table.rows());
    for (int k = 0; k < 6; ++k) {
      const std::vector<double> column = table.numbers(sim::kWrenchColumns[k].name + suffix);
      for (std::size_t i = 0; i < column.size(); ++i) {
        out.wrench_[i][k / 3].*kWrenchFields[k % 3] = column[i];
      }
    }
  }

  if (table.has("push_fx" + suffix) && table.has("push_fy" + suffix)) {
    const std::vector<double> fx = table.numbers("push_fx" + suffix);
    const std::vector<double> fy = table.numbers("push_fy" + suffix);
    for (std::size_t i = 0; i < fx.size(); ++i) out.push_.emplace_back(fx[i], fy[i]);
  }
  return out;
}

TrajectoryPoint Trajectory::at(double t) const {
  // Row i with t_i ≤ t < t_{i+1} (the last row at or after the end).
  const double clamped = std::clamp(t, t_begin(), t_end());
  const auto after = std::upper_bound(t_.begin(), t_.end(), clamped);
  const std::size_t i = static_cast<std::size_t>(after - t_.begin()) - 1;
  const std::size_t j = std::min(i + 1, t_.size() - 1);
  const double s = j == i ? 0.0 : (clamped - t_[i]) / (t_[j] - t_[i]);

  TrajectoryPoint out;
  out.t = clamped;
  out.q = (1 - s) * q_[i] + s * q_[j];
  if (!phase_.empty()) out.phase = phase_[i];
  if (!wrench_.empty()) {
    std::array<Wrench, 2> w;
    for (int leg = 0; leg < 2; ++leg) {
      const Wrench &a = wrench_[i][leg], &b = wrench_[j][leg];
      w[leg] = {(1 - s) * a.fx + s * b.fx, (1 - s) * a.fy + s * b.fy, (1 - s) * a.n + s * b.n};
    }
    out.wrench = w;
  }
  if (!push_.empty()) out.push = push_[i];
  return out;
}

bool Trajectory::has_push() const {
  return std::any_of(push_.begin(), push_.end(),
                     [](const model::Vector2& f) { return f.x() != 0 || f.y() != 0; });
}

std::vector<Stance> Trajectory::stances() const {
  std::vector<Stance> out;
  std::array<std::size_t, 2> open = {0, 0};  // 1 + index in `out` of each leg's stance, 0: none
  for (std::size_t i = 0; i < phase_.size(); ++i)
    for (int leg = 0; leg < 2; ++leg) {
      if (!in_contact(phase_[i], leg)) {
        open[leg] = 0;
      } else if (open[leg] > 0) {
        out[open[leg] - 1].t_end = t_[i];
      } else {
        out.push_back(Stance{leg, t_[i], t_[i], q_[i]});
        open[leg] = out.size();
      }
    }
  return out;
}

}  // namespace biped9::render
