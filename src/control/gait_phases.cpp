// Phases → GaitPlan (gait_phases.hpp gives each target's meaning). Single support on a hip_travel
// pendulum with ω = √(g / z_c) over the stance mid-foot p:
//   x(τ) = p + (x0 − p) cosh ωτ + (v0/ω) sinh ωτ,  x0 = p − d/2,  v0 = v_m cosh(ωT/2),
//   v_m = (d/2) ω / sinh(ωT/2),
// entering at (p − d/2, k d, −ω² d/2) and leaving at (p + d/2, k d, ω² d/2), k = (ω/2) coth(ωT/2).
// Other hip targets are quintics between (p, v, a) at both ends; the end of a phase is read off
// the support of the next.
#include "control/gait_phases.hpp"

#include <cmath>

#include "control/gait.hpp"
#include "control/gait_build.hpp"
#include "io/input_error.hpp"

namespace biped9::control {
namespace {

using model::Vector2;
using namespace build;

constexpr std::array<const char*, 4> kSupportNames = {"none", "leg1", "leg2", "both"};
constexpr std::array<const char*, 2> kBalanceNames = {"playback", "capture_point"};

// The enumerator E named NAME in NAMES (indexed by E's values).
template <typename E, std::size_t N>
std::optional<E> parse_name(const std::array<const char*, N>& names, const std::string& name) {
  for (std::size_t k = 0; k < N; ++k)
    if (name == names[k]) return static_cast<E>(k);
  return std::nullopt;
}

// The hip's planned x and y at a phase's entry or end.
struct HipState {
  Ref x, y;
};

// A single support's pendulum (hip_travel): ω, the mid-foot p, the travel d and k.
struct Pendulum {
  double w, mid, d, k;
  Ref entry() const { return {mid - 0.5 * d, k * d, -(0.5 * w * w * d)}; }
  Ref exit() const { return {mid + 0.5 * d, k * d, 0.5 * w * w * d}; }
};

class Compiler {
 public:
  Compiler(const model::Robot& robot, const GaitSpec& spec, const model::Ground& ground,
           const std::string& where)
      : robot_(robot), spec_(spec), ground_(ground), where_(where) {}

  GaitPlan plan() {
    GaitPlan plan;
    plan.mu = spec_.mu;
    plan.hip_advance = spec_.hip_advance;
    plan.stand_height = spec_.stand_height;
    plan.strides = spec_.strides;
    plan.running_strides = spec_.running_strides;
    plan.running_speed = spec_.running_speed;
    plan.ground = ground_;
    require_sequence();
    require_coherent(spec_, where_);
    HipState end{};
    for (std::size_t i = 0; i < spec_.phases.size(); ++i) {
      try {
        plan.phases.push_back(phase(i, end, plan.phases));
        end = end_of(i, plan.phases.back(), end);
      } catch (const UnreachablePlan& e) {  // a pendulum's height out of reach
        if (e.phase >= 0) throw;
        throw UnreachablePlan(e.what(), int(i), e.part);
      }
    }
    finish(robot_, plan);
    return plan;
  }

 private:
  [[noreturn]] void fail(std::size_t i, const std::string& field, const std::string& why) const {
    phase_failure(where_, spec_.phases, i, field, why);
  }

  // Which supports may follow which: a single support's swing foot lands into double support,
  // a flight lands into single or double support, a gait starts on the ground.
  void require_sequence() const {
    const auto& ph = spec_.phases;
    if (ph.empty()) throw InputError(where_ + ": phases: must hold at least one phase");
    if (ph[0].support == model::Phase::flight)
      fail(0, "support", "a gait starts on the ground (leg1, leg2 or both), not in flight");
    for (std::size_t i = 1; i < ph.size(); ++i) {
      const model::Phase from = ph[i - 1].support, to = ph[i].support;
      if (model::single(from) && to != model::Phase::double_support && to != model::Phase::flight)
        fail(i, "support",
             std::string(support_name(to)) + " after " + support_name(from) +
                 ": a single support ends when its swing foot lands, in double support (both)");
      if (from == model::Phase::flight && to == model::Phase::flight)
        fail(i, "support", "none after none: a flight ends when a foot lands");
      if (to == model::Phase::flight && ph[i].lands.count() > 0 && !model::single(from))
        fail(i, "lands", "only after a single support (the stance the flight leaves)");
    }
  }

  // A phase that plans the CoM's x after one that planned the hip's restarts its references
  // from the state at entry (quintics to its planned ends).
  bool restarts_com(std::size_t i) const { return i > 0 && !spec_.phases[i - 1].com_x; }

  bool before_flight(std::size_t i) const {
    return i + 1 < spec_.phases.size() && spec_.phases[i + 1].support == model::Phase::flight;
  }

  PhaseEnd end_type(std::size_t i) const {
    const model::Phase now = spec_.phases[i].support;
    if (before_flight(i) && now != model::Phase::flight) return PhaseEnd::liftoff;
    if (now != model::Phase::double_support) return PhaseEnd::touchdown;
    if (i + 1 == spec_.phases.size()) return PhaseEnd::time;
    const model::Phase next = spec_.phases[i + 1].support;
    return model::single(next) ? PhaseEnd::release : PhaseEnd::time;
  }

  // Phase I's pendulum; a height out of reach is phase I's (also when a double support before
  // it asks).
  Pendulum pendulum(std::size_t i) const {
    const PhaseSpec& s = spec_.phases[i];
    const int stance = model::stance_leg(s.support);
    double z_c = 0.0;
    try {
      z_c = com_height(robot_, s.hip_height);
    } catch (const UnreachablePlan& e) {
      throw UnreachablePlan(e.what(), int(i), e.part);
    }
    const double w = std::sqrt(robot_.gravity / z_c);
    return {w, s.toes[stance] - 0.5 * foot_length(robot_, stance), *s.hip_travel,
            0.5 * w / std::tanh(0.5 * w * s.duration)};
  }
  bool is_pendulum(std::size_t i) const {
    return i < spec_.phases.size() && model::single(spec_.phases[i].support) &&
           spec_.phases[i].hip_travel;
  }

  // The CoM's x on com_x (at rest at the ends unless com_vx).
  Quintic com_quintic(const PhaseSpec& s) const {
    const std::array<double, 2> v = s.com_vx.value_or(std::array{0.0, 0.0});
    return Quintic(s.duration, {(*s.com_x)[0], v[0], 0}, {(*s.com_x)[1], v[1], 0});
  }

  // Hip y: hip_y on a quintic, else held at the previous phase's planned end, or for the first
  // phase hip_height above the ground under the stance mid-feet.
  Quintic hip_y(std::size_t i, const HipState& before) const {
    const PhaseSpec& s = spec_.phases[i];
    if (s.hip_y) {
      const std::array<double, 2> v = s.hip_vy.value_or(std::array{0.0, 0.0});
      const double a_end = end_type(i) == PhaseEnd::liftoff ? -1.5 * robot_.gravity : 0.0;
      return Quintic(s.duration, {(*s.hip_y)[0], v[0], 0}, {(*s.hip_y)[1], v[1], a_end});
    }
    if (i > 0) return Quintic::hold(before.y.p);
    if (s.hip_height <= 0) fail(i, "hip_height", "required: the first phase's hip height");
    if (model::single(s.support)) {
      const int leg = model::stance_leg(s.support);
      return Quintic::hold(s.hip_height + mid_foot_ground(robot_, ground_, leg, s.toes[leg]));
    }
    return Quintic::hold(s.hip_height + 0.5 * (mid_foot_ground(robot_, ground_, 0, s.toes[0]) +
                                               mid_foot_ground(robot_, ground_, 1, s.toes[1])));
  }

  GaitPhase phase(std::size_t i, const HipState& before,
                  const std::vector<GaitPhase>& earlier) const {
    const PhaseSpec& s = spec_.phases[i];
    GaitPhase ph = torso_held(s.support, end_type(i), s.duration, Quintic::hold(before.x.p), 0.0);
    ph.psi = Quintic::hold(s.torso_angle);
    ph.hip_y = hip_y(i, before);
    if (model::single(s.support)) single_support(i, ph);
    if (s.support == model::Phase::double_support) double_support(i, before, ph);
    if (s.support == model::Phase::flight) flight(i, before, earlier.back(), ph);
    return ph;
  }

  void single_support(std::size_t i, GaitPhase& ph) const {
    const PhaseSpec& s = spec_.phases[i];
    const int stance = model::stance_leg(s.support), swing = 1 - stance;
    if (s.hip_travel && !(s.hip_height > 0))
      fail(i, "hip_height", "required with hip_travel: the pendulum's height");
    if (s.hip_travel) {
      ph.hip_x = lipm(pendulum(i), s.duration);
      on_pendulum(pendulum(i), ph);
      ph.cop_limited = ph.balance == Balance::capture_point;
    } else if (s.com_x) {
      ph.hip_x = com_quintic(s);
      ph.com_x = true;
      ph.from_state = restarts_com(i);
    } else {
      fail(i, "hip_travel", "required in single support (or com_x)");
    }
    ph.feet[stance] = foot_on_ground(robot_, ground_, stance, s.toes[stance]);
    ph.feet[swing] = s.swing_from ? FootPose{Vector2((*s.swing_from)[0], (*s.swing_from)[1]), 0.0}
                                  : foot_on_ground(robot_, ground_, swing, s.toes[swing]);
    if (before_flight(i)) return stance_before_flight(i, ph);
    if (!(s.touchdown_speed > 0))
      fail(i, "touchdown_speed", "required in single support: the swing toe's landing speed");
    ph.swing[swing] = swing_path(robot_, swing, s.duration, ph.feet[swing],
                                 foot_on_ground(robot_, ground_, swing, *s.swing_to), s.clearance,
                                 s.touchdown_speed);
  }

  // A run's stance: from the state at entry, the centre of pressure kept on the sole, the
  // angular momentum held towards lift-off, the swing foot to swing_via.
  void stance_before_flight(std::size_t i, GaitPhase& ph) const {
    const PhaseSpec& s = spec_.phases[i];
    const int swing = 1 - model::stance_leg(s.support);
    if (!s.swing_via) fail(i, "swing_via", "required before a flight: the swing ankle at lift-off");
    const std::array<double, 2> v = s.swing_velocity.value_or(std::array{0.0, 0.0});
    ph.swing[swing] = swing_path(robot_, swing, s.duration, ph.feet[swing],
                                 {Vector2((*s.swing_via)[0], (*s.swing_via)[1]), 0.0}, 0.0, 0.0,
                                 Vector2(v[0], v[1]));
    ph.from_state = ph.cop_limited = true;
    ph.zero_L_by = first_below(ph.hip_y, -robot_.gravity);  // the foot unloads
    ph.zero_L_from = 0.7 * ph.zero_L_by;
  }

  // When a quintic's acceleration first falls to A (its end if never), by 1 ms samples.
  static double first_below(const Quintic& q, double a) {
    for (double t = 0; t < q.duration(); t += 1e-3)
      if (q(t).a <= a) return t;
    return q.duration();
  }

  // The hip's x held on pendulum P as the gait's balance says.
  void on_pendulum(const Pendulum& p, GaitPhase& ph) const {
    ph.balance = spec_.balance;
    ph.omega = p.w;
  }

  static Lipm lipm(const Pendulum& p, double T) {
    const double v_mid = 0.5 * p.d * p.w / std::sinh(0.5 * p.w * T);
    return Lipm(p.w, p.mid, p.mid - 0.5 * p.d, v_mid * std::cosh(0.5 * p.w * T));
  }

  void double_support(std::size_t i, const HipState& before, GaitPhase& ph) const {
    const PhaseSpec& s = spec_.phases[i];
    ph.feet = {foot_on_ground(robot_, ground_, 0, s.toes[0]),
               foot_on_ground(robot_, ground_, 1, s.toes[1])};
    if (ph.end == PhaseEnd::release) {
      const int lifted = 1 - model::stance_leg(spec_.phases[i + 1].support);
      ph.release = {lifted == 0, lifted == 1};
    }
    ph.regulate_L = ph.end == PhaseEnd::liftoff;
    if (s.com_x) {
      ph.hip_x = com_quintic(s);
      ph.com_x = true;
      ph.from_state = restarts_com(i);
    } else if (s.rest_x) {
      if (!(s.rest_time > 0 && s.rest_time <= s.duration))
        fail(i, "rest_time", "required with rest_x: above 0, at most the phase's duration");
      ph.hip_x = Quintic(s.rest_time, before.x, {*s.rest_x, 0, 0});
      if (is_pendulum(i - 1) && spec_.balance == Balance::capture_point)
        ph.hip_x_restart = s.rest_time;
    } else if (s.com_rest) {
      if (!(s.rest_time > 0 && s.rest_time <= s.duration))
        fail(i, "rest_time", "required with com_rest: above 0, at most the phase's duration");
      if (!(s.rest_y > 0)) fail(i, "rest_y", "required with com_rest: the hip's height at rest");
      ph.com_x = ph.hip_from_state = true;
      ph.rest_at_capture_point = *s.com_rest == ComRest::capture_point;
      ph.hip_rest_y = s.rest_y;
      ph.hip_rest_time = s.rest_time;
      ph.hip_y = Quintic::hold(s.rest_y);
    } else if (i > 0 && is_pendulum(i + 1)) {
      // Into the pendulum from where the last phase left the hip: planned, after a pendulum or
      // a rest at a planned x; else from the state at entry.
      ph.hip_x = Quintic(s.duration, before.x, pendulum(i + 1).entry());
      on_pendulum(pendulum(i + 1), ph);
      const PhaseSpec& last = spec_.phases[i - 1];
      ph.from_state = !is_pendulum(i - 1) && !last.rest_x;
    } else {
      fail(i, "com_x",
           "a double support needs com_x, rest_x or com_rest, unless it leads into a single "
           "support with hip_travel");
    }
  }

  void flight(std::size_t i, const HipState& before, const GaitPhase& last, GaitPhase& ph) const {
    const PhaseSpec& s = spec_.phases[i];
    if (!(s.tuck_time > 0)) fail(i, "tuck_time", "required in flight: above 0");
    ph.tuck_time = s.tuck_time;
    ph.tuck_speed = s.tuck_speed;
    for (int j = 0; j < model::kNlegs; ++j) {
      const Vector2 ankle_rel = last.feet[j].ankle - Vector2(before.x.p, before.y.p);
      ph.tuck[j] = {ankle_rel + Vector2(0.0, s.tuck), last.feet[j].pitch};
    }
    if (s.lands.count() == 0) return;
    // Landing heel first: the swing foot from where the stance left it, the stance foot back.
    if (!(s.touchdown_speed > 0))
      fail(i, "touchdown_speed", "required with lands: the landing toe's speed");
    ph.lands = s.lands;
    ph.from_state = true;
    const int stance = model::stance_leg(last.phase), swing = 1 - stance;
    ph.feet[stance] = last.feet[stance];
    ph.swing[stance] = swing_path(robot_, stance, s.duration, last.feet[stance], last.feet[stance],
                                  s.clearance, s.touchdown_speed);
    if (!s.lands.held(swing)) return;
    ph.swing[swing] =
        swing_path(robot_, swing, s.duration, last.swing[swing].to,
                   foot_on_ground(robot_, ground_, swing, *s.swing_to), 0.0, s.touchdown_speed);
  }

  // Where phase I leaves the hip (its planned end), from its references and what came before.
  HipState end_of(std::size_t i, const GaitPhase& ph, const HipState& before) const {
    const PhaseSpec& s = spec_.phases[i];
    HipState end = before;
    if (s.hip_y) {
      const std::array<double, 2> v = s.hip_vy.value_or(std::array{0.0, 0.0});
      end.y = {(*s.hip_y)[1], v[1], 0};
    } else {
      end.y = {ph.hip_y(s.duration).p, 0, 0};
    }
    if (is_pendulum(i))
      end.x = pendulum(i).exit();
    else if (s.com_x)
      end.x = {(*s.com_x)[1], s.com_vx ? (*s.com_vx)[1] : 0.0, 0};
    else if (s.rest_x)
      end.x = {*s.rest_x, 0, 0};
    else if (s.com_rest)  // over the middle of the feet (a capture point is not known here)
      end = {{0.25 * (ph.feet[0].ankle.x() + toe_of(robot_.legs[0][2], ph.feet[0]).x() +
                      ph.feet[1].ankle.x() + toe_of(robot_.legs[1][2], ph.feet[1]).x()),
              0, 0},
             {s.rest_y, 0, 0}};
    else if (s.support == model::Phase::double_support)
      end.x = pendulum(i + 1).entry();
    return end;
  }

  const model::Robot& robot_;
  const GaitSpec& spec_;
  const model::Ground& ground_;
  const std::string& where_;
};

}  // namespace

namespace build {

void phase_failure(const std::string& where, const std::vector<PhaseSpec>& phases, std::size_t i,
                   const std::string& field, const std::string& why) {
  throw InputError(where + ": phases[" + std::to_string(i) + "]" +
                   (field.empty() ? "" : "." + field) + ": (" + support_name(phases[i].support) +
                   ") " + why);
}

}  // namespace build

GaitPlan compile_gait(const model::Robot& robot, const GaitSpec& spec, const model::Ground& ground,
                      const std::string& where) {
  return Compiler(robot, spec, ground, where).plan();
}

const char* support_name(model::Phase support) {
  return kSupportNames[static_cast<int>(support)];
}

std::optional<model::Phase> parse_support(const std::string& name) {
  return parse_name<model::Phase>(kSupportNames, name);
}

const char* balance_name(Balance balance) {
  return kBalanceNames[static_cast<int>(balance)];
}

std::optional<Balance> parse_balance(const std::string& name) {
  return parse_name<Balance>(kBalanceNames, name);
}

}  // namespace biped9::control
