// A gait's phases agree with one another (docs/files.md "Gait files"), checked before compiling:
// - footholds: each phase's `toes` are where the phases before it leave the feet (a single
//   support's stance foot where it stands, its swing foot on swing_to; a flight's landing feet
//   on swing_to or back on their foothold, moved by the CoM's ballistic travel v T when nothing
//   lands on a path); a foot in the air states where it last stood;
// - sequence: a gait ends on the ground; a flight after a single support lands `lands` and the
//   next phase stands on exactly those feet, one after a double support lands on both;
// - a key is stated only where it acts (a swing_to before lift-off, a swing_from on a foot on
//   the ground, a tuck_time longer than its flight, a hip_height nothing reads, … are refused).
// Each refusal names the phase (index and support) and the field.
#include <cmath>

#include "control/gait_build.hpp"

namespace biped9::control {
namespace {

// Toe x that name the same foothold: hand-written decimals against the generators' sums
// (step · length) differ by rounding, 1e-16 m; a contradiction is mm, m.
constexpr double kFootholdTolerance = 1e-9;  // m

std::string meters(double x) {
  return build::fmt(x) + " m";
}

// Where the phases so far leave a foot: its toe x, on the ground or in the air (the x it last
// stood on), and the phase and field that put it there.
struct Foot {
  double x = 0.0;
  bool on_ground = true;
  std::string from, field;  // "phases[i] (leg1)", "swing_to"
};

class Coherence {
 public:
  Coherence(const GaitSpec& spec, const std::string& where) : ph_(spec.phases), where_(where) {}

  void check() {
    for (std::size_t i = 0; i < ph_.size(); ++i) {
      sequence(i);
      keys(i);
      if (i == 0) start();
      if (i > 0 && ph_[i].support != model::Phase::flight) toes(i);
      if (model::single(ph_[i].support)) swing_start(i);
      leave(i);
    }
  }

 private:
  // "phases[i] (leg1)".
  std::string name(std::size_t i) const {
    return "phases[" + std::to_string(i) + "] (" + support_name(ph_[i].support) + ")";
  }
  [[noreturn]] void fail(std::size_t i, const std::string& field, const std::string& why) const {
    build::phase_failure(where_, ph_, i, field, why);
  }
  bool before_flight(std::size_t i) const {
    return i + 1 < ph_.size() && ph_[i + 1].support == model::Phase::flight;
  }

  // A flight lands on the support that follows it; a gait ends on the ground.
  void sequence(std::size_t i) const {
    const PhaseSpec& p = ph_[i];
    if (p.support != model::Phase::flight) return;
    if (i + 1 == ph_.size())
      fail(i, "support",
           "a gait ends on the ground: a flight ends at a touchdown, into the phase after it, "
           "and this is the last phase");
    if (i > 0 && model::single(ph_[i - 1].support) && p.lands.count() == 0)
      fail(i, "lands",
           "required after a single support (" + name(i - 1) +
               "): the feet that land (leg1, leg2 or both)");
    const model::Phase lands =
        p.lands.count() > 0 ? model::phase_of(p.lands) : model::Phase::double_support;
    if (ph_[i + 1].support != lands)
      fail(i + 1, "support",
           std::string("after ") + name(i) + ", which lands " +
               (p.lands.count() > 0 ? "on " + std::string(support_name(lands))
                                    : std::string("on both feet (it sets no lands)")) +
               ": the next phase stands on " + support_name(lands));
  }

  // Keys that nothing reads in this phase, where they are.
  void keys(std::size_t i) const {
    const PhaseSpec& p = ph_[i];
    const bool stance_to_flight = model::single(p.support) && before_flight(i);
    const bool lands_path = model::single(p.support) ? !stance_to_flight : p.lands.count() > 0;
    const std::string no_landing =
        model::single(p.support)
            ? "this single support ends at lift-off into the flight after it, whose "
              "swing_to lands the swing foot"
            : "this flight sets no lands: no foot lands on a path";
    if (p.support != model::Phase::double_support && !lands_path) {
      if (p.swing_to) fail(i, "swing_to", no_landing);
      if (p.clearance > 0) fail(i, "clearance", no_landing);
      if (p.touchdown_speed > 0) fail(i, "touchdown_speed", no_landing);
    }
    if (model::single(p.support) && !stance_to_flight && !p.swing_to)
      fail(i, "swing_to", "required in single support: where the swing toe lands");
    if (model::single(p.support) && !stance_to_flight)
      for (const auto& [key, set] : {std::pair{"swing_via", p.swing_via.has_value()},
                                     {"swing_velocity", p.swing_velocity.has_value()}})
        if (set)
          fail(i, key,
               "only before a flight: this single support ends at its swing foot's "
               "touchdown on swing_to");
    if (p.support == model::Phase::flight) flight_keys(i);
    if (p.support == model::Phase::double_support && before_flight(i) && p.torso_angle != 0)
      fail(i, "torso_angle",
           "a double support before a flight drives the angular momentum about "
           "the CoM to zero instead of holding a torso angle");
    if (p.com_rest && p.hip_y)
      fail(i, "hip_y", "not with com_rest, which brings the hip to rest_y");
    const bool pendulum = model::single(p.support) && p.hip_travel;
    if (p.hip_height > 0 && !pendulum && !(i == 0 && !p.hip_y))
      fail(i, "hip_height",
           "read only with hip_travel (the pendulum's height) or by a first phase "
           "without hip_y (the hip's height at the start)");
  }

  void flight_keys(std::size_t i) const {
    const PhaseSpec& p = ph_[i];
    if (p.tuck_time > p.duration)
      fail(i, "tuck_time",
           "the tuck lasts " + seconds(p.tuck_time) + ", longer than its flight (" +
               seconds(p.duration) + ")");
    if (p.lands.count() == 0 || i == 0 || !model::single(ph_[i - 1].support)) return;
    const int swing = 1 - model::stance_leg(ph_[i - 1].support);
    if (!p.swing_to && p.lands.held(swing))
      fail(i, "swing_to", "required when the swing foot lands: its toe's x");
    if (p.swing_to && !p.lands.held(swing))
      fail(i, "swing_to",
           "the swing foot of " + name(i - 1) + ", leg " + std::to_string(swing + 1) +
               ", does not land (lands " + support_name(model::phase_of(p.lands)) + ")");
  }

  static std::string seconds(double t) { return build::fmt(t) + " s"; }

  // The first phase's feet: where its toes say, a swing foot with swing_from in the air.
  void start() {
    const PhaseSpec& p = ph_[0];
    for (int j = 0; j < model::kNlegs; ++j) {
      const bool swinging = model::single(p.support) && j != model::stance_leg(p.support);
      feet_[j] = {p.toes[j], p.support != model::Phase::flight && !(swinging && p.swing_from),
                  name(0), "toes"};
    }
  }

  // Each foot's toe where the phases before leave it.
  void toes(std::size_t i) const {
    for (int j = 0; j < model::kNlegs; ++j)
      if (std::abs(ph_[i].toes[j] - feet_[j].x) > kFootholdTolerance)
        fail(i, "toes",
             "foot " + std::to_string(j + 1) + "'s toe at " + meters(ph_[i].toes[j]) + ", but " +
                 feet_[j].from + " leaves it " +
                 (feet_[j].on_ground ? "at " : "in the air, last at ") + meters(feet_[j].x) +
                 " (its " + feet_[j].field + ")");
  }

  // A swing that starts in the air states where (swing_from); one on the ground does not.
  void swing_start(std::size_t i) const {
    const PhaseSpec& p = ph_[i];
    const int swing = 1 - model::stance_leg(p.support);
    const Foot& f = feet_[swing];
    if (i > 0 && f.on_ground && p.swing_from)
      fail(i, "swing_from",
           "foot " + std::to_string(swing + 1) + " stands on the ground at entry (" + f.from +
               "): its swing starts from its toe");
    if (i > 0 && !f.on_ground && !p.swing_from)
      fail(i, "swing_from",
           "required: foot " + std::to_string(swing + 1) + " is in the air at entry (" + f.from +
               ")");
  }

  // Where phase I leaves the feet.
  void leave(std::size_t i) {
    const PhaseSpec& p = ph_[i];
    const bool lifts = before_flight(i);
    if (p.support == model::Phase::double_support)
      for (int j = 0; j < model::kNlegs; ++j) feet_[j] = {p.toes[j], !lifts, name(i), "toes"};
    if (model::single(p.support)) {
      const int stance = model::stance_leg(p.support), swing = 1 - stance;
      feet_[stance] = {p.toes[stance], !lifts, name(i), "toes"};
      feet_[swing] = lifts ? Foot{p.toes[swing], false, name(i), "toes"}
                           : Foot{*p.swing_to, true, name(i), "swing_to"};
    }
    if (p.support == model::Phase::flight) land(i);
  }

  // A flight's landing: the feet in lands on their paths, else both where the CoM carries them.
  void land(std::size_t i) {
    const PhaseSpec& p = ph_[i];
    if (i == 0) return;
    const PhaseSpec& last = ph_[i - 1];
    if (p.lands.count() == 0) {
      const double v = last.com_vx ? (*last.com_vx)[1] : 0.0;
      for (Foot& f : feet_) {
        f.x += v * p.duration;
        f.on_ground = true;
        if (v != 0) f = {f.x, true, name(i), "lift-off toes + com_vx × duration"};
      }
      return;
    }
    const int swing = model::single(last.support) ? 1 - model::stance_leg(last.support) : -1;
    for (int j = 0; j < model::kNlegs; ++j) {
      if (!p.lands.held(j)) continue;
      feet_[j].on_ground = true;
      if (j == swing) feet_[j] = {*p.swing_to, true, name(i), "swing_to"};
    }
  }

  const std::vector<PhaseSpec>& ph_;
  const std::string& where_;
  std::array<Foot, model::kNlegs> feet_{};
};

}  // namespace

void require_coherent(const GaitSpec& spec, const std::string& where) {
  Coherence(spec, where).check();
}

}  // namespace biped9::control
