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

namespace {

// Calls row(line) for each data row of the run's CSV (no newline).
template <class F>
void for_each_row(const ScenarioRun& run, F&& row) {
  std::string line;
  const auto num = [&](double x) {
    line += ',';
    io::append_number(line, x);
  };
  if (kind_info(run.scenario.kind).simulation == Simulation::torso) {
    for (const TorsoSample& s : run.torso) {
      line.clear();
      io::append_number(line, s.t);
      for (int i = 0; i < 3; ++i) num(s.q_k(i));
      for (int i = 0; i < 3; ++i) num(s.q_l(i));
      num(s.e_p);
      row(line);
    }
    return;
  }
  for (const Sample& s : run.sim.samples) {
    line.clear();
    io::append_number(line, s.t);
    line += ',';
    line += phase_name(s.phase);
    for (int i = 0; i < model::kNq; ++i) num(s.q(i));
    for (int i = 0; i < model::kNq; ++i) num(s.qd(i));
    for (int i = 0; i < 6; ++i) num(s.tau(i));
    for (int i = 0; i < model::kNc; ++i) num(s.F_c(i));
    for (double x : {s.e.com.x(), s.e.com.y(), s.e.com_velocity.x(), s.e.com_velocity.y(),
                     s.e.kinetic, s.e.potential, s.e.angular_momentum, s.hip_ref(0), s.hip_ref(1),
                     s.hip_ref(2), s.e_track, s.drift})
      num(x);
    for (int j = 0; j < 2; ++j) num(s.ankle[j].x()), num(s.ankle[j].y());
    for (int j = 0; j < 2; ++j) num(s.toe[j].x()), num(s.toe[j].y());
    num(s.push.x());
    num(s.push.y());
    row(line);
  }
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
    std::snprintf(buf, sizeof buf, "t = %.6f s: %s -> %s, %s", t.t, phase_name(t.from),
                  phase_name(t.to), t.cause.c_str());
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
