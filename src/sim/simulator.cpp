// The simulator's loop as named stages (simulator.hpp): advance one integrator step, check it,
// locate the first event in it, and at an event or a planned phase end apply the change (a
// touchdown's impact, a lift-off, a release) and enter the plan's next phase. A step ends at the
// next of the pushes' edges at the latest, and the force over it is that of its interval: the
// right-hand side is smooth inside every step, and the steps need not shrink across a jump.
#include "sim/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

#include <boost/math/tools/roots.hpp>

#include "io/cancelled.hpp"
#include "model/terms.hpp"
#include "sim/checks.hpp"
#include "sim/hybrid_system.hpp"
#include "sim/impact.hpp"

namespace biped9::sim {
namespace {

using Eval = HybridSystem::Eval;
using State = HybridSystem::State;

std::string at_time(double t) {
  std::ostringstream s;
  s.precision(6);
  s << std::fixed << t;
  return s.str() + " s";
}

std::string seconds(double t) {
  std::ostringstream s;
  s << t << " s";
  return s.str();
}

// A point within this of the ground counts as on it, m.
constexpr double kOnGround = 1e-6;
// A free foot whose heel reaches the ground with its toe at most this high above it has landed
// flat, heel first, m: the foot is held as it is (its toe's touchdown, the foot's angle kept),
// as a flat sole's heel and toe meet the ground together. A push in single support tilts the
// landing foot heel-down by about 5e-8 m of toe height per newton (0.8 µm at 15 N); 1 mm over
// a 0.2 m sole is a held angle of 5e-3 rad at most. A heel landing with its toe higher stops
// the run (sole_contact).
constexpr double kFlatLanding = 1e-3;

// The height of a foot's contact point, its toe, above the ground under it.
double toe_height(const model::Ground& g, const model::Data& d, int leg) {
  return g.clearance(d.leg[leg].toe.p);
}

// The normal of the ground surface a foot lies on (Ground::support).
model::Vector2 normal(const model::Ground& g, const model::Data& d, int leg) {
  return g.support(d.leg[leg].r_joint[2], d.leg[leg].toe.p).surface.normal();
}
std::array<model::Vector2, model::kNlegs> normals(const model::Ground& g, const model::Data& d) {
  return {normal(g, d, 0), normal(g, d, 1)};
}

model::Contacts with(model::Contacts c, int leg, bool held) {
  (leg == 0 ? c.foot1 : c.foot2) = held;
  return c;
}

std::string foot(int leg) {
  return "foot " + std::to_string(leg + 1);
}

// The lowest point of a free foot behind its toe, the heel or a corner under the sole.
model::Ground::SolePoint lowest_behind_toe(const model::Ground& g, const model::Data& d, int leg) {
  return g.lowest_behind_toe(d.leg[leg].r_joint[2], d.leg[leg].toe.p);
}

// What stopped a run at a sole contact: a free foot's heel or sole more than kFootBelowGround
// under the ground, or its toe past a riser's foot (an event located in time, as a touchdown
// is; the model holds a foot by its toe only, and a flat foot's heel and toe meet the ground
// together).
std::string sole_contact(const model::Ground& g, const model::Data& d, int leg) {
  const model::Ground::SolePoint p = lowest_behind_toe(g, d, leg);
  if (toe_height(g, d, leg) < std::min(p.clearance, -model::kFootBelowGround))
    return foot(leg) + "'s toe ran into the riser at x = " + format_number(d.leg[leg].toe.p.x()) +
           " m";
  if (p.kind == model::Ground::SolePoint::Kind::heel)
    return foot(leg) + "'s heel reached the ground before its toe (the foot's contact point)";
  if (p.kind == model::Ground::SolePoint::Kind::riser)
    return foot(leg) + " ran into the riser at x = " + format_number(p.x) +
           " m, its sole below the riser's top";
  return foot(leg) + "'s sole reached the ground's corner at x = " + format_number(p.x) +
         " m before its toe (the foot's contact point)";
}

// A free foot below the ground between two steps, each end above it (an event the step did
// not see).
std::optional<std::string> free_foot_below(const model::Ground& g, const model::Data& d, int leg) {
  if (std::min(toe_height(g, d, leg), lowest_behind_toe(g, d, leg).clearance) <
      -model::kFootBelowGround)
    return foot(leg) + " went below the ground unnoticed";
  return std::nullopt;
}

const model::Ground& flat_ground() {
  static const model::Ground flat;
  return flat;
}

struct Event {
  enum class Kind {
    touchdown,     // a free toe reaching the ground
    liftoff,       // a held foot's normal force reaching zero
    sole_contact,  // a free foot's heel or sole reaching kFootBelowGround under it, or its toe
                   // running into a riser: the run stops
  } kind;
  int leg;
  double t;         // the event's time: the end of its root's bracket where the guard is ≤ 0
  double t_before;  // the bracket's other end, the guard still above 0
};

// One run: the hybrid system, its integrator and the result being written.
class HybridRun {
 public:
  // t_end: the end of the run (infinite: the plan's end); t_progress: the end reported to
  // settings.progress.
  HybridRun(const model::Robot& robot, const SimSettings& settings, control::GaitController* ctl,
            model::Phase phase0, double t_end, double t_progress)
      : robot_(robot),
        s_(settings),
        ctl_(ctl),
        ground_(ctl ? ctl->plan().ground : flat_ground()),
        sys_(robot, settings, ctl),
        stepper_([this](const State& x, State& dx, double t) { sys_.rhs(x, dx, t); },
                 settings.integrator),
        t_end_(t_end),
        t_progress_(t_progress),
        push_edges_(push_edges(settings.pushes)) {
    sys_.contacts = model::contacts_of(phase0);
  }

  SimResult run(const model::VectorQ& q0, const model::VectorQ& qd0);

 private:
  // Stages.
  void start(const model::VectorQ& q0, const model::VectorQ& qd0);
  double phase_deadline() const;
  double next_push_edge() const;
  void enter_push_interval();
  std::optional<std::string> advance(double t_stop, Eval& e1);
  std::optional<Event> locate_event(double t0, const Eval& e1) const;
  std::optional<std::string> check_step(const Eval& e1) const;
  void touchdown(const Event& ev, State& x, Eval& e, Transition& tr, model::Contacts& after);
  void liftoff(const Event& ev, const Eval& e, Transition& tr, model::Contacts& after) const;
  std::optional<std::string> change_phase(const std::optional<Event>& ev, State x, Eval e);

  void emit_until(double t_hi, PushSide at_t_hi);
  SimResult& fail(double t, const std::string& why);
  SimResult& stop_at_sole_contact(const Event& ev);
  bool lands_flat(double t, int leg) const;
  void set_anchors(const model::Data& d, model::Contacts feet);

  const model::Robot& robot_;
  const SimSettings& s_;
  control::GaitController* ctl_;
  const model::Ground& ground_;  // the plan's (flat without a plan, where it is not used)
  HybridSystem sys_;
  Stepper<HybridSystem::kNx> stepper_;
  double t_end_, t_progress_;
  std::vector<double> push_edges_;
  double t_ = 0.0, next_progress_ = 0.1;
  long next_sample_ = 0;
  Eval e0_;  // the evaluation at the start of the coming step
  SimResult result_;
};

void HybridRun::set_anchors(const model::Data& d, model::Contacts feet) {
  for (int j = 0; j < model::kNlegs; ++j)
    if (feet.held(j)) sys_.anchor[j] = foot_pose(d, j);
}

void HybridRun::emit_until(double t_hi, PushSide at_t_hi) {
  for (double ts; (ts = next_sample_ * s_.output_dt) <= t_hi + 1e-12 && ts <= t_end_ + 1e-12;
       ++next_sample_) {
    // A row at a push's edge carries the force from there on, but at t_hi where a phase ends
    // the force of the interval ending with the phase, whose contacts the row has.
    const PushSide side = ts >= t_hi - 1e-12 ? at_t_hi : PushSide::starting;
    Eval es;
    sys_.eval(ts, stepper_.state_at(ts), push_force(s_.pushes, ts, side), es);
    result_.samples.push_back(sys_.sample(ts, es));
  }
}

// A heel or sole on the ground before its toe ends the run at the event, named by the state
// there; its last row is the state on the dense output the event was located on, at the end of
// the root's bracket before it (the point within kFootBelowGround of the ground, to the
// bracket's width in time; where the profile jumps, a toe against a riser, before the jump).
SimResult& HybridRun::stop_at_sole_contact(const Event& ev) {
  Eval at, before;
  sys_.eval(ev.t, stepper_.state_at(ev.t), at);
  sys_.eval(ev.t_before, stepper_.state_at(ev.t_before), before);
  if (result_.samples.empty() || result_.samples.back().t < ev.t_before)
    result_.samples.push_back(sys_.sample(ev.t_before, before));
  return fail(ev.t, sole_contact(ground_, at.d, ev.leg));
}

// At T, foot LEG's lowest point behind its toe is its heel and the toe is at most kFlatLanding
// above the ground.
bool HybridRun::lands_flat(double t, int leg) const {
  Eval e;
  sys_.eval(t, stepper_.state_at(t), e);
  const model::Ground::SolePoint p = lowest_behind_toe(ground_, e.d, leg);
  const double toe = toe_height(ground_, e.d, leg);
  return p.kind == model::Ground::SolePoint::Kind::heel && toe >= p.clearance &&
         toe <= kFlatLanding;
}

SimResult& HybridRun::fail(double t, const std::string& why) {
  result_.failure = why + " at t = " + at_time(t);
  result_.end_time = t;
  return result_;
}

void HybridRun::start(const model::VectorQ& q0, const model::VectorQ& qd0) {
  State x;
  for (int i = 0; i < model::kNq; ++i) {
    x[i] = q0(i);
    x[model::kNq + i] = qd0(i);
  }
  sys_.eval(0.0, x, e0_);
  set_anchors(e0_.d, sys_.contacts);
  if (ctl_) ctl_->enter(0, 0.0, e0_.d);
  sys_.eval(0.0, x, e0_);
  stepper_.reset(0.0, x);
}

// The time by which the current planned phase must end: its planned end for a release or a
// timed end, the end of its window for an event. A cut (t_end_) does not clip the steps of a
// plan, so that a run cut short is the whole run up to the cut, to the last bit.
double HybridRun::phase_deadline() const {
  if (!ctl_) return t_end_;
  const control::GaitPhase& ph = ctl_->phase();
  const double planned = ctl_->entered_at() + ph.duration;
  const bool timed = ph.end == control::PhaseEnd::release || ph.end == control::PhaseEnd::time;
  return timed ? planned : planned + control::phase_window(ph);
}

// The first of the pushes' edges after t_ (infinite: none).
double HybridRun::next_push_edge() const {
  const auto next = std::upper_bound(push_edges_.begin(), push_edges_.end(), t_);
  return next == push_edges_.end() ? std::numeric_limits<double>::infinity() : *next;
}

// At an edge (or an event there) the force of the interval from t_ on; the next step restarts
// from the derivative with it, and e0_ (the event guards' start) is evaluated with it.
void HybridRun::enter_push_interval() {
  const model::Vector2 f = push_force(s_.pushes, t_);
  if (f == sys_.push) return;
  sys_.push = f;
  stepper_.restart();
  sys_.eval(t_, stepper_.state(), e0_);
}

// One integrator step towards t_stop; a state beyond s_.state_limit (or not finite) diverged,
// and an integrator that gives up (its budget of steps spent, or stalling) ends the run.
std::optional<std::string> HybridRun::advance(double t_stop, Eval& e1) {
  const double t0 = t_;
  t_ = stepper_.step(t_stop);
  result_.steps = stepper_.steps();
  result_.smallest_step = stepper_.smallest_step();
  if (const std::string why = stepper_.gave_up(); !why.empty()) {
    emit_until(t0, PushSide::starting);
    return why;
  }
  for (double v : stepper_.state())
    if (!(std::abs(v) <= s_.state_limit)) {
      emit_until(t0, PushSide::starting);
      if (!std::isfinite(v)) return "the state is not finite (diverged)";
      std::ostringstream why;
      why << "the state diverged (a coordinate or velocity beyond " << s_.state_limit << ")";
      return why.str();
    }
  sys_.eval(t_, stepper_.state(), e1);
  return std::nullopt;
}

// The earliest event inside the last step [t0, t]: a free toe reaching the ground, a free
// foot's heel or sole going kFootBelowGround under it, a held foot's normal force reaching
// zero; each located by TOMS 748 on the dense output where its guard reaches zero.
std::optional<Event> HybridRun::locate_event(double t0, const Eval& e1) const {
  std::optional<Event> first;
  if (!ctl_) return first;
  const double tol = 1e-6 * robot_.weight();
  const auto locate = [&](Event::Kind kind, int j, const auto& g) {
    const double g0 = g(e0_), g1 = g(e1);
    if (!(g0 > 0 && g1 <= 0)) return;
    const auto g_at = [&](double tt) {
      Eval ev;
      sys_.eval(tt, stepper_.state_at(tt), ev);
      return g(ev);
    };
    boost::uintmax_t iters = 100;
    const auto [t_before, te] = boost::math::tools::toms748_solve(
        g_at, t0, t_, g0, g1, boost::math::tools::eps_tolerance<double>(50), iters);
    // A toe whose guard jumps below the ground (past a riser's foot) ran into the riser; a
    // heel reaching the ground with the toe just above it is the foot's flat landing.
    if (kind == Event::Kind::touchdown && g_at(te) < -model::kFootBelowGround)
      kind = Event::Kind::sole_contact;
    if (kind == Event::Kind::sole_contact && lands_flat(te, j)) kind = Event::Kind::touchdown;
    if (!first || te < first->t) first = Event{kind, j, te, t_before};
  };
  for (int j = 0; j < model::kNlegs; ++j) {
    if (sys_.contacts.held(j)) {
      const model::Vector2 n = normal(ground_, e0_.d, j);
      locate(Event::Kind::liftoff, j,
             [&, j](const Eval& ev) { return n.dot(ev.fd.F_c.segment<2>(3 * j)) + tol; });
      continue;
    }
    locate(Event::Kind::touchdown, j,
           [&, j](const Eval& ev) { return toe_height(ground_, ev.d, j); });
    locate(Event::Kind::sole_contact, j, [&, j](const Eval& ev) {
      return lowest_behind_toe(ground_, ev.d, j).clearance + model::kSoleEventDepth;
    });
  }
  return first;
}

// What must hold at the end of every step without an event.
std::optional<std::string> HybridRun::check_step(const Eval& e1) const {
  for (int j = 0; j < model::kNlegs && ctl_; ++j)
    if (!sys_.contacts.held(j))
      if (auto below = free_foot_below(ground_, e1.d, j)) return below;
  if (e1.drift > s_.drift_limit)
    return "a held toe drifted " + format_number(e1.drift) + " m from its anchor";
  if (e1.u.tau.cwiseAbs().maxCoeff() > s_.torque_limit)
    return "the controller saturated (|tau| > " + format_number(s_.torque_limit) + " N m)";
  // A straight knee makes J_c's leg block singular: the contact system has no solution.
  for (int j = 0; j < model::kNlegs && ctl_; ++j)
    if (std::abs(std::sin(e1.d.q(model::leg_offset(j) + 1))) < s_.min_knee_sine)
      return "leg " + std::to_string(j + 1) + "'s knee is straight: the contact system is singular";
  return std::nullopt;
}

// Touchdown: every free toe on the ground lands; the impact (impact.hpp) decides which of the
// touching feet are held afterwards, and the state takes its post-impact velocity.
void HybridRun::touchdown(const Event& ev, State& x, Eval& e, Transition& tr,
                          model::Contacts& after) {
  model::Contacts touching = after;
  for (int j = 0; j < model::kNlegs; ++j)
    if (j == ev.leg || (!after.held(j) && toe_height(ground_, e.d, j) < kOnGround)) {
      touching = with(touching, j, true);
      tr.cause += (tr.cause.empty() ? "" : ", ") + std::string("touchdown of ") + foot(j);
    }
  const Impact imp = plastic_impact(e.d, touching, robot_.weight(), normals(ground_, e.d));
  for (int j = 0; j < model::kNlegs; ++j)
    if (after.held(j) && !imp.held.held(j))
      tr.cause += ", lift-off of " + foot(j) + " (the impact would pull it)";
  tr.impact = true;
  tr.impulse = imp.impulse;
  tr.kinetic_before = 0.5 * e.d.qd.dot(e.d.H * e.d.qd);
  tr.kinetic_after = 0.5 * imp.qd_plus.dot(e.d.H * imp.qd_plus);
  for (int j = 0; j < model::kNlegs; ++j) {
    tr.heel[j] = e.d.leg[j].r_joint[2];
    tr.toe[j] = e.d.leg[j].toe.p;
  }
  for (int i = 0; i < model::kNq; ++i) x[model::kNq + i] = imp.qd_plus(i);
  sys_.eval(tr.t, x, e);  // terms at the post-impact velocity
  for (int j = 0; j < model::kNlegs; ++j)
    if (imp.held.held(j))
      tr.residual =
          std::max(tr.residual, (e.d.Jc.middleRows<3>(3 * j) * e.d.qd).cwiseAbs().maxCoeff());
  set_anchors(e.d, model::Contacts{imp.held.foot1 && !after.foot1, imp.held.foot2 && !after.foot2});
  after = imp.held;
}

// Lift-off: the held feet whose normal force reached zero let go.
void HybridRun::liftoff(const Event& ev, const Eval& e, Transition& tr,
                        model::Contacts& after) const {
  const double tol = 1e-6 * robot_.weight();
  const auto n = normals(ground_, e.d);
  for (int j = 0; j < model::kNlegs; ++j)
    if (after.held(j) && (j == ev.leg || n[j].dot(e.fd.F_c.segment<2>(3 * j)) < tol)) {
      after = with(after, j, false);
      tr.cause += (tr.cause.empty() ? "" : ", ") + std::string("lift-off of ") + foot(j) +
                  " (normal force reached zero)";
    }
}

// A phase change at t_: an event, or the planned end of the current phase. The plan must
// agree (the kind of end, the time within the phase's window, the contacts of the next
// phase); the last phase ends the run.
std::optional<std::string> HybridRun::change_phase(const std::optional<Event>& ev, State x,
                                                   Eval e) {
  const control::GaitPhase& ph = ctl_->phase();
  const bool last = ctl_->index() + 1 >= ctl_->plan().phases.size();
  if (last && (result_.samples.empty() || result_.samples.back().t < t_ - 1e-9))
    result_.samples.push_back(sys_.sample(t_, e));
  Transition tr;
  tr.t = t_;
  tr.from = model::phase_of(sys_.contacts);
  tr.q = Eigen::Map<const model::VectorQ>(x.data());
  tr.qd_minus = Eigen::Map<const model::VectorQ>(x.data() + model::kNq);
  model::Contacts after = sys_.contacts;
  control::PhaseEnd end = ph.end;
  if (ev && ev->kind == Event::Kind::touchdown) {
    end = control::PhaseEnd::touchdown;
    touchdown(*ev, x, e, tr, after);
  } else if (ev) {
    end = control::PhaseEnd::liftoff;
    liftoff(*ev, e, tr, after);
  } else if (ph.end == control::PhaseEnd::release) {
    after = {after.foot1 && !ph.release.foot1, after.foot2 && !ph.release.foot2};
    tr.cause = "released by the controller";
  } else {
    tr.cause = "end of planned phase";
  }
  tr.to = model::phase_of(after);
  tr.qd_plus = Eigen::Map<const model::VectorQ>(x.data() + model::kNq);

  if (end != ph.end) return "unplanned " + tr.cause + " in phase " + model::phase_name(tr.from);
  const double tau = t_ - ctl_->entered_at();
  if (ev && tau < ph.duration - control::phase_window(ph))
    return tr.cause + " " + seconds(tau) + " into phase " + model::phase_name(tr.from) +
           ", far from its plan (" + seconds(ph.duration) + ", at least " +
           seconds(ph.duration - control::phase_window(ph)) + ")";
  ++result_.phases_ended;
  if (last) {
    if (tr.impact || tr.to != tr.from) result_.transitions.push_back(tr);
    return std::nullopt;
  }
  tr.plan_index = int(ctl_->index()) + 1;
  const model::Phase next = ctl_->plan().phases[ctl_->index() + 1].phase;
  if (tr.to != next)
    return tr.cause + " left the robot in " + model::phase_name(tr.to) + ", the plan expects " +
           model::phase_name(next);
  result_.transitions.push_back(tr);
  sys_.contacts = after;
  sys_.eval(t_, x, e);
  ctl_->enter(ctl_->index() + 1, t_, e.d);
  stepper_.reset(t_, x);
  e0_ = e;  // the samples up to t_ are written (emit_until): the next one is due as it was
  return std::nullopt;
}

SimResult HybridRun::run(const model::VectorQ& q0, const model::VectorQ& qd0) {
  start(q0, qd0);
  while (t_ < t_end_) {
    stop_if_cancelled(s_.cancel);
    enter_push_interval();
    const double t0 = t_, deadline = phase_deadline();
    Eval e1;
    if (auto why = advance(std::min(deadline, next_push_edge()), e1)) return fail(t_, *why);
    std::optional<Event> ev = locate_event(t0, e1);
    if (ev && ev->t > t_end_) ev.reset();
    if (ev) {
      t_ = ev->t;
      emit_until(t_, PushSide::ending);
      if (ev->kind == Event::Kind::sole_contact) return stop_at_sole_contact(*ev);
      const State x = stepper_.step_to(t_);
      Eval e;
      sys_.eval(t_, x, e);
      if (auto why = change_phase(ev, x, e)) return fail(t_, *why);
    } else {
      const bool ends_phase = ctl_ && t_ >= deadline && t_ < t_end_;
      emit_until(std::min(t_, t_end_), ends_phase ? PushSide::ending : PushSide::starting);
      if (t_ > t_end_) break;  // cut inside this step
      if (auto why = check_step(e1)) return fail(t_, *why);
      if (s_.progress && t_ >= next_progress_) {
        s_.progress(t_, t_progress_);
        next_progress_ = t_ + 0.1;
      }
      e0_ = e1;
      if (!ctl_ || t_ < deadline || t_ >= t_end_) continue;
      const control::GaitPhase& ph = ctl_->phase();
      if (ph.end == control::PhaseEnd::touchdown || ph.end == control::PhaseEnd::liftoff)
        return fail(t_, std::string("the planned ") +
                            (ph.end == control::PhaseEnd::touchdown ? "touchdown" : "lift-off") +
                            " ending phase " + model::phase_name(ph.phase) +
                            " did not happen within " +
                            seconds(ph.duration + control::phase_window(ph)) + " (planned after " +
                            seconds(ph.duration) + ")");
      if (auto why = change_phase(std::nullopt, stepper_.state(), e1)) return fail(t_, *why);
    }
    if (ctl_ && result_.phases_ended == int(ctl_->plan().phases.size())) break;
  }
  result_.end_time = std::min(t_, t_end_);
  return result_;
}

}  // namespace

Simulator::Simulator(const model::Robot& robot, const SimSettings& settings)
    : robot_(robot), settings_(settings) {}

SimResult Simulator::run_plan(const control::GaitPlan& plan, double duration) {
  control::GaitController ctl(robot_, plan);
  const double planned = control::plan_length(plan);
  const bool cut = control::cuts_plan(duration, planned);
  const double t_end = cut ? duration : std::numeric_limits<double>::infinity();
  return HybridRun(robot_, settings_, &ctl, plan.phases.front().phase, t_end,
                   cut ? duration : planned)
      .run(plan.q0, plan.qd0);
}

SimResult Simulator::run_flight(const model::VectorQ& q0, const model::VectorQ& qd0,
                                double duration) {
  return HybridRun(robot_, settings_, nullptr, model::Phase::flight, duration, duration)
      .run(q0, qd0);
}

}  // namespace biped9::sim
