#include "sim/simulator.hpp"

#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

#include <boost/math/tools/roots.hpp>

#include "model/terms.hpp"
#include "sim/hybrid_system.hpp"
#include "sim/impact.hpp"

namespace biped9::sim {
namespace {

std::string at_time(double t) {
  std::ostringstream s;
  s.precision(6);
  s << std::fixed << t;
  return s.str() + " s";
}

double foot_height(const model::Data& d, int leg) {
  return std::min(d.leg[leg].r_joint[2].y(), d.leg[leg].toe.p.y());
}

}  // namespace

Simulator::Simulator(const model::Robot& robot, const SimSettings& settings)
    : robot_(robot), settings_(settings) {}

SimResult Simulator::run_plan(const GaitPlan& plan, double duration) {
  GaitController ctl(robot_, plan);
  double t_end = duration;
  if (t_end <= 0)
    for (const GaitPhase& ph : plan.phases) t_end += ph.duration;
  return run(&ctl, plan.q0, plan.qd0, plan.phases.front().phase, t_end);
}

SimResult Simulator::run_flight(const model::VectorQ& q0, const model::VectorQ& qd0,
                                double duration) {
  return run(nullptr, q0, qd0, Phase::flight, duration);
}

SimResult Simulator::run(GaitController* ctl, const model::VectorQ& q0, const model::VectorQ& qd0,
                         Phase phase0, double t_end) {
  using Eval = HybridSystem::Eval;
  HybridSystem run(robot_, settings_, ctl);
  run.contacts = contacts_of(phase0);
  SimResult result;

  HybridSystem::State x;
  for (int i = 0; i < model::kNq; ++i) {
    x[i] = q0(i);
    x[model::kNq + i] = qd0(i);
  }
  Eval e;
  const auto set_anchors = [&](const model::Data& d, model::Contacts feet) {
    for (int j = 0; j < model::kNlegs; ++j)
      if (feet.held(j)) run.anchor[j] = foot_pose(d, j);
  };
  run.eval(0.0, x, e);
  set_anchors(e.d, run.contacts);
  if (ctl) ctl->enter(0, 0.0, e.d);
  run.eval(0.0, x, e);
  Eval e0 = e;  // the evaluation at the start of the coming step

  Stepper<HybridSystem::kNx> stepper([&run](const HybridSystem::State& s, HybridSystem::State& ds,
                                            double t) { run.rhs(s, ds, t); },
                                     settings_.integrator);
  stepper.reset(0.0, x);
  long next_sample = 0;
  const auto emit_until = [&](double t_hi) {
    for (double ts; (ts = next_sample * settings_.output_dt) <= t_hi + 1e-12 && ts <= t_end + 1e-12;
         ++next_sample) {
      Eval es;
      run.eval(ts, stepper.state_at(ts), es);
      result.samples.push_back(run.sample(ts, es));
    }
  };
  const auto fail = [&](double t, const std::string& why) {
    result.failure = why + " at t = " + at_time(t);
    result.end_time = t;
    return result;
  };

  double t = 0.0, next_progress = 0.1;
  while (t < t_end) {
    // The planned end of the current phase, when the controller decides it.
    double t_stop = t_end;
    const GaitPhase* ph = ctl ? &ctl->phase() : nullptr;
    if (ph) {
      const double planned = ctl->entered_at() + ph->duration;
      if (ph->end == PhaseEnd::release || ph->end == PhaseEnd::time)
        t_stop = std::min(t_stop, planned);
      else if (t > planned + 0.5)
        return fail(t,
                    std::string("phase ") + phase_name(ph->phase) + " overran its plan by 0.5 s");
    }
    const double t0 = t;
    t = stepper.step(t_stop);
    ++result.steps;
    const HybridSystem::State& x1 = stepper.state();
    // Diverged: a coordinate not finite, or finite but far beyond anything physical.
    for (double v : x1)
      if (!(std::abs(v) <= settings_.state_limit)) {
        emit_until(t0);
        if (!std::isfinite(v)) return fail(t, "the state is not finite (diverged)");
        std::ostringstream why;
        why << "the state diverged (a coordinate or velocity beyond " << settings_.state_limit
            << ")";
        return fail(t, why.str());
      }

    // The earliest event inside [t0, t]: a free foot reaching the ground, a held one unloading.
    struct Event {
      bool touchdown;
      int leg;
      double t;
    };
    std::optional<Event> first;
    Eval e1;
    run.eval(t, x1, e1);
    for (int j = 0; j < model::kNlegs && ctl; ++j) {
      const bool held = run.contacts.held(j);
      const double tol = 1e-6 * robot_.weight();
      const auto g = [&, j, held](const Eval& ev) {
        return held ? ev.fd.F_c(3 * j + 1) + tol : foot_height(ev.d, j);
      };
      const double g0 = g(e0), g1 = g(e1);  // lift-off once the force would turn negative
      if (!(g0 > 0 && g1 <= 0)) continue;
      const auto g_at = [&](double tt) {
        Eval ev;
        run.eval(tt, stepper.state_at(tt), ev);
        return g(ev);
      };
      boost::uintmax_t iters = 100;
      const auto [lo, hi] = boost::math::tools::toms748_solve(
          g_at, t0, t, g0, g1, boost::math::tools::eps_tolerance<double>(50), iters);
      const double te = hi;
      (void)lo;
      if (!first || te < first->t) first = Event{!held, j, te};
    }

    if (!first) {
      emit_until(t);
      // Checks at the end of the step.
      for (int j = 0; j < model::kNlegs && ctl; ++j)
        if (!run.contacts.held(j) && foot_height(e1.d, j) < -1e-6)
          return fail(t, "foot " + std::to_string(j + 1) + " went below the ground unnoticed");
      if (e1.drift > settings_.drift_limit)
        return fail(t, "a held toe drifted " + std::to_string(e1.drift) + " m from its anchor");
      if (e1.u.tau.cwiseAbs().maxCoeff() > settings_.torque_limit)
        return fail(t, "the controller saturated (|tau| > " +
                           std::to_string(settings_.torque_limit) + " N m)");
      // A straight knee makes J_c's leg block singular: the contact system has no solution.
      for (int j = 0; j < model::kNlegs && ctl; ++j)
        if (std::abs(std::sin(e1.d.q(model::leg_offset(j) + 1))) < settings_.min_knee_sine)
          return fail(t, "leg " + std::to_string(j + 1) +
                             "'s knee is straight: the contact system is singular");
      if (settings_.progress && t >= next_progress) {
        settings_.progress(t, t_end);
        next_progress = t + 0.1;
      }
      e0 = e1;
      if (!ph || t < t_stop || t >= t_end) continue;
    } else {
      t = first->t;
      emit_until(t);
    }

    // A phase change at t.
    HybridSystem::State xe = first ? stepper.state_at(t) : x1;
    Eval ee;
    run.eval(t, xe, ee);
    // The last phase ends the run: its final row is the state at that instant.
    const bool last = ctl->index() + 1 >= ctl->plan().phases.size();
    if (last && (result.samples.empty() || result.samples.back().t < t - 1e-9))
      result.samples.push_back(run.sample(t, ee));
    Transition tr;
    tr.t = t;
    tr.from = phase_of(run.contacts);
    model::Contacts after = run.contacts;
    PhaseEnd expected;
    if (first && first->touchdown) {
      expected = PhaseEnd::touchdown;
      for (int j = 0; j < model::kNlegs; ++j)
        if (j == first->leg || (!after.held(j) && foot_height(ee.d, j) < 1e-6)) {
          after = j == 0 ? model::Contacts{true, after.foot2} : model::Contacts{after.foot1, true};
          tr.cause += (tr.cause.empty() ? "" : ", ") + std::string("touchdown of foot ") +
                      std::to_string(j + 1);
        }
      // Plastic impact with every foot that is on the ground afterwards.
      const Impact imp = plastic_impact(ee.d, after);
      tr.impact = true;
      tr.impulse = imp.impulse;
      tr.kinetic_before = 0.5 * ee.d.qd.dot(ee.d.H * ee.d.qd);
      tr.kinetic_after = 0.5 * imp.qd_plus.dot(ee.d.H * imp.qd_plus);
      for (int i = 0; i < model::kNq; ++i) xe[model::kNq + i] = imp.qd_plus(i);
      run.eval(t, xe, ee);  // terms at the post-impact velocity (contacts not yet changed)
      for (int j = 0; j < model::kNlegs; ++j)
        if (after.held(j))
          tr.residual =
              std::max(tr.residual, (ee.d.Jc.middleRows<3>(3 * j) * ee.d.qd).cwiseAbs().maxCoeff());
      set_anchors(ee.d, model::Contacts{after.foot1 && !run.contacts.foot1,
                                        after.foot2 && !run.contacts.foot2});
    } else if (first) {
      expected = PhaseEnd::liftoff;
      const double tol = 1e-6 * robot_.weight();
      for (int j = 0; j < model::kNlegs; ++j)
        if (after.held(j) && (j == first->leg || ee.fd.F_c(3 * j + 1) < tol)) {
          after =
              j == 0 ? model::Contacts{false, after.foot2} : model::Contacts{after.foot1, false};
          tr.cause += (tr.cause.empty() ? "" : ", ") + std::string("lift-off of foot ") +
                      std::to_string(j + 1) + " (normal force reached zero)";
        }
    } else {
      expected = ph->end;
      if (ph->end == PhaseEnd::release) {
        after = {after.foot1 && !ph->release.foot1, after.foot2 && !ph->release.foot2};
        tr.cause = "released by the controller";
      } else {
        tr.cause = "end of planned phase";
      }
    }
    tr.to = phase_of(after);

    // The plan must agree; the last phase ends the run.
    if (expected != ph->end)
      return fail(t, std::string("unplanned ") + tr.cause + " in phase " + phase_name(tr.from));
    if (last) {
      if (tr.impact || tr.to != tr.from) result.transitions.push_back(tr);
      result.end_time = t;
      return result;
    }
    tr.plan_index = int(ctl->index()) + 1;
    const Phase next = ctl->plan().phases[ctl->index() + 1].phase;
    if (tr.to != next)
      return fail(t, tr.cause + " left the robot in " + phase_name(tr.to) + ", the plan expects " +
                         phase_name(next));
    result.transitions.push_back(tr);
    run.contacts = after;
    run.eval(t, xe, ee);
    ctl->enter(ctl->index() + 1, t, ee.d);
    stepper.reset(t, xe);
    e0 = ee;
    next_sample = long(std::floor(t / settings_.output_dt + 1e-9)) + 1;
  }
  result.end_time = t;
  return result;
}

}  // namespace biped9::sim
