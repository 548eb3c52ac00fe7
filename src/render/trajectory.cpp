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
    const std::optional<Phase> phase = model::parse_phase(text[i]);
    if (!phase)
      table.fail(i, sim::kPhaseColumn.name,
                 "'" + text[i] + "' is not flight, single1, single2 or double");
    out.push_back(*phase);
  }
  return out;
}

// One row of the trajectory's columns.
struct Trajectory::Row {
  double t = 0;
  model::VectorQ q = model::VectorQ::Zero();
  std::optional<Phase> phase;
  std::optional<std::array<Wrench, 2>> wrench;
  std::optional<model::Vector2> push;
};

void Trajectory::hold(const Row& row) {
  t_.push_back(row.t);
  q_.push_back(row.q);
  if (row.phase) phase_.push_back(*row.phase);
  if (row.wrench) wrench_.push_back(*row.wrench);
  if (row.push) push_.push_back(*row.push);
}

void Trajectory::see(const Row& row) {
  has_push_ = has_push_ || (row.push && (row.push->x() != 0 || row.push->y() != 0));
  if (!row.phase) return;
  for (int leg = 0; leg < 2; ++leg) {
    if (!in_contact(*row.phase, leg)) {
      open_[leg] = 0;
    } else if (open_[leg] > 0) {
      stances_[open_[leg] - 1].t_end = row.t;
    } else {
      stances_.push_back(Stance{leg, row.t, row.t, row.q});
      open_[leg] = stances_.size();
    }
  }
}

namespace {

// The reader's positions of a trajectory's columns (the optional ones when all are there).
struct ColumnIndex {
  std::size_t t = 0;
  std::array<std::size_t, model::kNq> q{};
  std::optional<std::size_t> phase;
  std::optional<std::array<std::size_t, 6>> wrench;
  std::optional<std::array<std::size_t, 2>> push;
};

ColumnIndex column_index(const io::CsvReader& r, const std::string& suffix) {
  ColumnIndex c;
  c.t = r.index(sim::kTimeColumn.name);
  for (int k = 0; k < model::kNq; ++k) c.q[k] = r.index(sim::kQColumns[k].name + suffix);
  if (r.has(sim::kPhaseColumn.name)) c.phase = r.index(sim::kPhaseColumn.name);
  if (std::all_of(sim::kWrenchColumns.begin(), sim::kWrenchColumns.end(),
                  [&](const sim::CsvColumn& w) { return r.has(w.name + suffix); })) {
    c.wrench.emplace();
    for (int k = 0; k < 6; ++k) (*c.wrench)[k] = r.index(sim::kWrenchColumns[k].name + suffix);
  }
  if (r.has("push_fx" + suffix) && r.has("push_fy" + suffix))
    c.push = {r.index("push_fx" + suffix), r.index("push_fy" + suffix)};
  return c;
}

std::optional<Phase> phase_of(const io::CsvReader& r, std::size_t k) {
  const std::string text(r.cell(k));
  const std::optional<Phase> phase = model::parse_phase(text);
  if (!phase) r.fail(k, "'" + text + "' is not flight, single1, single2 or double");
  return phase;
}

// Which frame times fall between consecutive rows: frame k at origin + k / fps, as
// render_animation computes it.
class FrameClock {
 public:
  explicit FrameClock(const std::optional<FrameTimes>& frames) : frames_(frames) {}
  // Whether a frame time lies in [t0, t1) (always, without frames); t0 and t1 increase from
  // call to call. The first call's t0 is the origin unless the frames give one.
  bool between(double t0, double t1) {
    if (!frames_) return true;
    if (!started_) {
      origin_ = frames_->t_origin.value_or(t0);
      started_ = true;
    }
    while (time() < t0) ++k_;
    bool any = false;
    for (; time() < t1; ++k_) any = true;
    return any;
  }

 private:
  double time() const { return origin_ + static_cast<double>(k_) / frames_->fps; }
  std::optional<FrameTimes> frames_;
  double origin_ = 0;
  bool started_ = false;
  std::size_t k_ = 0;
};

}  // namespace

Trajectory Trajectory::read(const std::string& file, const std::string& suffix,
                            const std::optional<FrameTimes>& frames) {
  io::CsvReader reader(file);
  return from_reader(reader, suffix, frames);
}

Trajectory Trajectory::parse(const std::string& text, const std::string& name,
                             const std::string& suffix, const std::optional<FrameTimes>& frames) {
  io::CsvReader reader(text, name);
  return from_reader(reader, suffix, frames);
}

Trajectory Trajectory::from_reader(io::CsvReader& reader, const std::string& suffix,
                                   const std::optional<FrameTimes>& frames) {
  const ColumnIndex c = column_index(reader, suffix);
  Trajectory out;
  FrameClock clock(frames);
  Row row, previous;
  std::string previous_t;  // its cell, for the message of rows out of order
  std::size_t previous_line = 0;
  bool any = false, previous_held = false;
  while (reader.next()) {
    row.t = reader.number(c.t);
    if (any && !(row.t > previous.t))
      reader.fail(c.t, std::string(reader.cell(c.t)) + " is not greater than " + previous_t +
                           " on line " + std::to_string(previous_line) + " (rows out of order)");
    for (int k = 0; k < model::kNq; ++k) row.q(k) = reader.number(c.q[k]);
    if (c.phase) row.phase = phase_of(reader, *c.phase);
    if (c.wrench) {
      row.wrench.emplace();
      for (int k = 0; k < 6; ++k)
        (*row.wrench)[k / 3].*kWrenchFields[k % 3] = reader.number((*c.wrench)[k]);
    }
    if (c.push) row.push = model::Vector2(reader.number((*c.push)[0]), reader.number((*c.push)[1]));
    out.see(row);
    // The first row, and both rows around a frame time.
    const bool held = !any || clock.between(previous.t, row.t);
    if (held && any && !previous_held) out.hold(previous);
    if (held) out.hold(row);
    previous = row;
    previous_held = held;
    previous_t = reader.cell(c.t);
    previous_line = reader.line();
    any = true;
  }
  if (!previous_held) out.hold(previous);  // the last
  return out;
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
  for (std::size_t i = 0; i < out.t_.size(); ++i) {
    Row row{out.t_[i], out.q_[i], std::nullopt, std::nullopt, std::nullopt};
    if (!out.phase_.empty()) row.phase = out.phase_[i];
    if (!out.push_.empty()) row.push = out.push_[i];
    out.see(row);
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

}  // namespace biped9::render
