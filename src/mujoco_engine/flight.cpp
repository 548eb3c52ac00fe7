// MuJoCo's RK4 calls mj_forward at each of its four stages with d->time at the stage's time,
// and mjcb_control inside it before the forces are summed: the callback sets qfrc_applied from
// the flight's torques there. mjcb_control is one global pointer: it reads the flight being
// integrated on this thread (thread_local), and adds nothing when there is none. A push edge
// or a break of the torques inside a flight cuts it into pieces, each integrated in equal steps,
// a push's force constant over each.
#include "mujoco_engine/flight.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <mutex>

#include "control/controller.hpp"
#include "model/terms.hpp"

namespace biped9::mujoco_engine {
namespace {

struct Integration {
  const Torques* torques;
  model::Vector2 push;  // N, on the torso's CoM over the current piece
  int torso_body;
};
thread_local const Integration* current = nullptr;

void apply_forces(const mjModel* m, mjData* d) {
  mju_zero(d->qfrc_applied, m->nv);
  if (!current) return;
  const Eigen::Map<const model::VectorQ> q(d->qpos), qd(d->qvel);
  const model::Vector6 tau = (*current->torques)(d->time, q, qd);
  for (int i = 0; i < 6; ++i) d->qfrc_applied[3 + i] = tau(i);
  if (current->push.isZero()) return;
  const mjtNum force[3] = {current->push.x(), current->push.y(), 0.0}, torque[3] = {0, 0, 0};
  mj_applyFT(m, d, force, torque, d->xipos + 3 * current->torso_body, current->torso_body,
             d->qfrc_applied);
}

void install_callback() {
  static std::once_flag once;
  std::call_once(once, [] { mjcb_control = apply_forces; });
}

// The pieces of [t0, t1] between the pushes' edges and the torques' breaks.
std::vector<double> piece_ends(const Flight& f, const std::vector<sim::Push>& pushes,
                               const std::vector<double>& breaks) {
  std::vector<double> ends;
  for (const std::vector<double>& cuts : {sim::push_edges(pushes), breaks})
    for (const double t : cuts)
      if (t > f.t0 && t < f.t1) ends.push_back(t);
  ends.push_back(f.t1);
  std::sort(ends.begin(), ends.end());
  ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
  return ends;
}

// The controller of a plan, entered as the run entered it.
struct Replayed {
  Replayed(const model::Robot& r, const control::GaitPlan& plan)
      : robot(r), controller(robot, plan) {}
  model::Robot robot;
  control::GaitController controller;
  model::Data data;
};

}  // namespace

std::vector<Flight> flights_of(const sim::SimResult& run, bool whole_run) {
  std::vector<Flight> out;
  if (whole_run) {
    if (run.samples.size() < 2) return out;
    const sim::Sample &a = run.samples.front(), &b = run.samples.back();
    out.push_back({a.t, b.t, a.q, a.qd, b.q, b.qd, -1});
    return out;
  }
  for (std::size_t i = 0; i + 1 < run.transitions.size(); ++i) {
    const sim::Transition &up = run.transitions[i], &down = run.transitions[i + 1];
    if (up.to == model::Phase::flight && down.from == model::Phase::flight)
      out.push_back({up.t, down.t, up.q, up.qd_plus, down.q, down.qd_minus, up.plan_index});
  }
  return out;
}

FlightTorques flight_torques(const model::Robot& robot, const control::GaitPlan* plan,
                             const sim::SimResult& run, const Flight& flight) {
  if (!plan || flight.plan_index < 0)
    return {[](double, const model::VectorQ&, const model::VectorQ&) -> model::Vector6 {
              return model::Vector6::Zero();
            },
            {}};
  auto r = std::make_shared<Replayed>(robot, *plan);
  model::compute_terms(r->robot, plan->q0, plan->qd0, r->data);
  r->controller.enter(0, 0.0, r->data);
  for (const sim::Transition& tr : run.transitions) {
    if (tr.t > flight.t0 || tr.plan_index < 0) continue;
    model::compute_terms(r->robot, tr.q, tr.qd_plus, r->data);
    r->controller.enter(std::size_t(tr.plan_index), tr.t, r->data);
  }
  const double tuck_end = r->controller.entered_at() + r->controller.phase().tuck_time;
  return {[r](double t, const model::VectorQ& q, const model::VectorQ& qd) {
            model::compute_terms(r->robot, q, qd, r->data);
            return r->controller.control(t, r->data, model::VectorC::Zero()).tau;
          },
          {tuck_end}};
}

FlightEnd integrate_flight(MujocoRobot& robot, const Flight& flight, const FlightTorques& torques,
                           const std::vector<sim::Push>& pushes, double max_step) {
  install_callback();
  mjModel* m = robot.model();
  mjData* d = robot.data();
  m->opt.integrator = mjINT_RK4;
  mj_resetData(m, d);
  for (int i = 0; i < model::kNq; ++i) {
    d->qpos[i] = flight.q0(i);
    d->qvel[i] = flight.qd0(i);
  }
  FlightEnd out;
  double t = flight.t0;
  for (const double end : piece_ends(flight, pushes, torques.breaks)) {
    const Integration integration{&torques.law, sim::push_force(pushes, 0.5 * (t + end)),
                                  robot.torso_body()};
    current = &integration;
    const long n = std::max(1L, long(std::ceil((end - t) / max_step)));
    m->opt.timestep = (end - t) / double(n);
    d->time = t;
    for (long k = 0; k < n; ++k) mj_step(m, d);
    out.steps += n;
    t = end;
  }
  current = nullptr;
  out.q = Eigen::Map<const model::VectorQ>(d->qpos);
  out.qd = Eigen::Map<const model::VectorQ>(d->qvel);
  return out;
}

}  // namespace biped9::mujoco_engine
