#include "sim/run.hpp"

#include <cstdio>
#include <sstream>

#include "io/cancelled.hpp"
#include "io/csv.hpp"
#include "sim/csv_schema.hpp"

namespace biped9::sim {

ScenarioRun run_scenario(const Scenario& s, const model::Robot& robot) {
  ScenarioRun run;
  run.scenario = s;
  switch (kind_info(s.kind).simulation) {
    case Simulation::torso: {
      TorsoRun torso = simulate_torso(s.torso, robot.gravity, s.torso_q0, s.torso_nu0, s.duration,
                                      s.settings.integrator, s.settings.output_dt);
      run.torso = std::move(torso.samples);
      run.sim.failure = std::move(torso.failure);
      run.sim.end_time = run.torso.empty() ? 0.0 : run.torso.back().t;
      break;
    }
    case Simulation::flight:
      run.sim = Simulator(robot, s.settings).run_flight(s.q0, s.qd0, s.duration);
      break;
    case Simulation::plan:
      run.plan = plan_of(s, robot);
      run.sim = Simulator(robot, s.settings).run_plan(*run.plan, s.duration);
  }
  return run;
}

std::vector<std::string> csv_columns(const ScenarioRun& run) {
  return kind_info(run.scenario.kind).simulation == Simulation::torso ? torso_columns()
                                                                      : run_columns();
}

void for_each_csv_row(const ScenarioRun& run, const CsvRowVisitor& row) {
  std::vector<double> v;
  if (kind_info(run.scenario.kind).simulation == Simulation::torso) {
    for (const TorsoSample& s : run.torso) {
      v = {s.t, s.q_k(0), s.q_k(1), s.q_k(2), s.q_l(0), s.q_l(1), s.q_l(2), s.e_p};
      row(v, nullptr);
    }
    return;
  }
  for (const Sample& s : run.sim.samples) {
    v.assign({s.t});
    v.insert(v.end(), s.q.begin(), s.q.end());
    v.insert(v.end(), s.qd.begin(), s.qd.end());
    v.insert(v.end(), s.tau.begin(), s.tau.end());
    v.insert(v.end(), s.F_c.begin(), s.F_c.end());
    v.insert(v.end(), {s.e.com.x(), s.e.com.y(), s.e.com_velocity.x(), s.e.com_velocity.y(),
                       s.e.kinetic, s.e.potential, s.e.angular_momentum, s.hip_ref(0), s.hip_ref(1),
                       s.hip_ref(2), s.e_track, s.drift});
    for (int j = 0; j < 2; ++j) v.insert(v.end(), {s.ankle[j].x(), s.ankle[j].y()});
    for (int j = 0; j < 2; ++j) v.insert(v.end(), {s.toe[j].x(), s.toe[j].y()});
    v.insert(v.end(), {s.push.x(), s.push.y()});
    row(v, model::phase_name(s.phase));
  }
}

namespace {

// Calls row(line) for each data row of the run's CSV (no newline).
template <class F>
void for_each_row(const ScenarioRun& run, F&& row) {
  std::string line;
  for_each_csv_row(run, [&](std::span<const double> values, const char* phase) {
    line.clear();
    io::append_number(line, values[0]);
    if (phase) line += std::string(",") + phase;
    for (double x : values.subspan(1)) {
      line += ',';
      io::append_number(line, x);
    }
    row(line);
  });
}

}  // namespace

std::string csv_text(const ScenarioRun& run) {
  std::ostringstream out;
  write_csv(run, out);
  return out.str();
}

void write_csv(const ScenarioRun& run, const std::string& path, const std::atomic<bool>* cancel) {
  io::CsvWriter w(path, csv_columns(run));
  for_each_row(run, [&](const std::string& line) {
    stop_if_cancelled(cancel);
    w.write_line(line);
  });
  w.commit();
}

void write_csv(const ScenarioRun& run, std::ostream& out, const std::atomic<bool>* cancel) {
  const auto cols = csv_columns(run);
  for (std::size_t i = 0; i < cols.size(); ++i) out << (i ? "," : "") << cols[i];
  out << '\n';
  for_each_row(run, [&](const std::string& line) {
    stop_if_cancelled(cancel);
    out << line << '\n';
  });
  out.flush();
}

std::string transition_log(const SimResult& result) {
  std::string out;
  char buf[256];
  for (const Transition& t : result.transitions) {
    std::snprintf(buf, sizeof buf, "t = %.6f s: %s -> %s, %s", t.t, model::phase_name(t.from),
                  model::phase_name(t.to), t.cause.c_str());
    out += buf;
    if (t.impact) {
      std::snprintf(buf, sizeof buf,
                    " (impact: K %.4f -> %.4f J, |J_c qd+| = %.1e m/s, normal impulses %.4g, "
                    "%.4g N s)",
                    t.kinetic_before, t.kinetic_after, t.residual, t.impulse(1), t.impulse(4));
      out += buf;
    }
    out += '\n';
  }
  return out;
}

}  // namespace biped9::sim
