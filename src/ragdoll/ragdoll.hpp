// The Box2D 2.4 ragdoll of the biped: seven bodies with the robot's masses, inertias and CoMs,
// revolute joints at the hips (both thighs on the torso's hip point), knees and ankles, no
// fixtures (so no collision at all, between links or with the ground), gravity −y. A foot in
// contact is welded to a static ground body at its pose, the weld's anchor at the toe.
//
// Box2D works in float32 (b2Vec2, float): every value crossing this interface is rounded to
// float on the way in. Box2D's world is a frame that follows the robot, so that float32 carries
// only the motion relative to it: its origin sits at origin() in Σ0, within kRecenterDistance of
// the torso along x and kRecenterHeight along y (b2World::ShiftOrigin by whole metres after any
// step that leaves it further), so positions keep their resolution of a few 1e-8 m however far a
// walk goes (at x = 60 m float32 resolves only 4e-6 m, a seventh of what a 50 µs step at 0.5 m/s
// moves). While no foot is welded the frame also falls freely: it moves at frame_velocity()
// (shifted by whole m/s to within kRecenterSpeed of the torso's) and accelerates with gravity,
// integrated in double by Box2D's own symplectic Euler, and Box2D's gravity is off. Uniform gravity
// on every body is the frame's acceleration and the joints see only relative motion, so the
// dynamics are the same; float32 would otherwise round each step's h g = 4.9e-4 m/s (50 µs) against
// the fall's speed: at 981 m/s (a 100 s flight) its resolution is 6.1e-5 m/s, an error of 0.5 % of
// h g per step, 240 m of height after 100 s. A weld holds a foot on the static ground, so the
// frame stops falling (its velocity given back to the bodies) before one is made.
// Units SI, Σ0; body order and frames those of body_map.hpp.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>

#include "model/dynamics.hpp"
#include "model/ground.hpp"
#include "ragdoll/body_map.hpp"

class b2World;
class b2Body;
class b2Joint;

namespace biped9::ragdoll {

using model::Contacts;
using model::Vector6;
using model::VectorC;

// b2World::Step's iteration counts (its sequential-impulse velocity solver and its
// nonlinear Gauss–Seidel position solver).
struct SolverIterations {
  int velocity = 20;
  int position = 10;
};

// The Box2D build and the constants of b2_common.h that bound its accuracy.
struct Box2dLimits {
  std::string version;     // b2_version, "2.4.0" in Debian's 2.4.1
  double max_translation;  // b2_maxTranslation, m per step
  double max_rotation;     // b2_maxRotation, rad per step
  double linear_slop;      // b2_linearSlop: the position solver stops below it, m
};
Box2dLimits box2d_limits();

// What Box2D's float32 can carry. Its solver multiplies and divides masses, inertias and
// lengths, up to three at a time (K = 1/m + r² / I, impulse · r / I, …), so each must lie in
// [kMinMagnitude, kMaxMagnitude] for every such product to stay a normal float (FLT_MIN 1.2e-38,
// FLT_MAX 3.4e38): outside it a mass underflows to 0 (which b2Body::SetMassData silently
// replaces by 1 kg) or an inverse overflows; gravity at most kMaxMagnitude. And b2MassData::I is
// the inertia about the body origin, I_cm + m|c|², in float, from which SetMassData subtracts m|c|²
// again (asserting a positive result, an abort in Debian's build): I_cm must be at least
// kMinInertiaShare of I_cm + m|c|² for I_cm to come back to 1e-3 (2 float epsilons of I_cm + m|c|²
// against I_cm).
inline constexpr double kMinMagnitude = 1e-12;
inline constexpr double kMaxMagnitude = 1e12;
inline constexpr double kMinInertiaShare = 2.0 * 1.1920929e-7 / 1e-3;

// The first robot field the float32 ragdoll cannot represent: its path in the robot file
// (`leg1.foot.inertia`) and why ("1e-09 kg m^2 is below what the float32 ragdoll can represent
// (…)"); nothing when every field fits.
struct Unrepresentable {
  std::string field, reason;
};
std::optional<Unrepresentable> float32_unrepresentable(const model::Robot& robot);

// The shortest Box2D step Ragdoll::step takes, s: the weld wrench is the step's impulse over its
// length, and Box2D warm-starts a step with the last step's impulses times the ratio of their
// lengths.
inline constexpr double kMinTimeStep = 1e-7;
// The frame's re-centring (above): along x by whole metres once the torso is kRecenterDistance
// from origin(); along y beyond kRecenterHeight, above every gait's hip (float32 resolves 4.8e-7 m
// there, a hundredth of a 50 µs step at 1 m/s), so that a gait on level ground runs in the
// ground's own frame; its velocity by whole m/s once the torso's Box2D velocity reaches
// kRecenterSpeed (float32 resolves 1.2e-7 m/s below it).
inline constexpr double kRecenterDistance = 1.0;  // m
inline constexpr double kRecenterHeight = 4.0;    // m
inline constexpr double kRecenterSpeed = 1.0;     // m/s

class Ragdoll {
 public:
  // Throws std::invalid_argument when float32_unrepresentable(robot) (before any Box2D call).
  // The ground body carries `ground` as a b2ChainShape (its points, the horizontal extensions
  // kGroundReach / 10 beyond its ends; the flat floor from −kGroundReach / 10 to +…): the welds
  // hold the feet on it, and nothing collides with it (the bodies have no fixtures).
  Ragdoll(const model::Robot& robot, SolverIterations iterations,
          const model::Ground& ground = model::Ground());
  ~Ragdoll();
  Ragdoll(const Ragdoll&) = delete;
  Ragdoll& operator=(const Ragdoll&) = delete;

  // Every body's pose and velocity from (q, q̇) (body_map.hpp); existing welds are kept.
  void set_state(const VectorQ& q, const VectorQ& qd);
  void set_bodies(const BodyStates& bodies);
  // The bodies as they are, and (q, q̇) read from them.
  BodyStates bodies() const;
  void state(VectorQ& q, VectorQ& qd) const;

  // Welds the feet of `contacts` not yet welded, at their current pose (touchdown), and
  // destroys the welds of the others (lift-off).
  void set_contacts(Contacts contacts);
  Contacts contacts() const { return contacts_; }

  // τ_m = (τ1..τ6), N·m: τk on joint k's distal body, −τk on its proximal body. Held for the
  // next step only (Box2D clears forces after each step).
  void apply_torques(const Vector6& tau_m);
  // A force f (N, Σ0) on the torso's centre of mass (a push, sim::Push),
  // b2Body::ApplyForceToCenter; held for the next step only. Box2D's step adds h f / m to the
  // torso's velocity before the joints' impulses, which are equal and opposite on their two bodies,
  // so the bodies' summed momentum Σ m_b v_b changes by h (f + M g) per step.
  void apply_torso_force(const Vector2& f);
  // One b2World::Step of dt seconds, with the constructor's iterations or those given; dt at
  // least kMinTimeStep and finite (else std::invalid_argument, nothing stepped).
  void step(double dt) { step(dt, iterations_); }
  void step(double dt, SolverIterations iterations);

  // Toe wrenches F_c = (f_x1, f_y1, n1, f_x2, f_y2, n2) in Σ0 of the last step: the weld's
  // impulse on the foot at the toe over dt (zero for a foot without a weld).
  VectorC toe_wrenches() const;
  // The robot's centre of mass, Σ m_b c_b / M over Box2D's body centres, m.
  Vector2 com() const;
  // max over the revolute joints of |anchor on the proximal body − anchor on the distal|, m.
  double joint_drift() const;
  // Steps so far in which a body moved at Box2D's per-step limit (b2_maxTranslation = 2 m,
  // b2_maxRotation = π/2 rad): Box2D clamps such velocities.
  long clamped_steps() const { return clamped_steps_; }

  // Box2D's body b (body_map.hpp order), for inspection; its positions are from origin(), its
  // velocities relative to frame_velocity().
  const b2Body& body(int b) const { return *bodies_[b]; }
  // The ground body (its one fixture the chain of the constructor's ground), for inspection; at
  // −origin() in Box2D's world whenever a foot is welded (the free-falling frame leaves it).
  const b2Body& ground_body() const { return *ground_; }
  // The point of Σ0 at Box2D's world origin, m, and the velocity of Box2D's frame in Σ0, m/s
  // (zero while a foot is welded).
  const Vector2& origin() const { return origin_; }
  const Vector2& frame_velocity() const { return frame_velocity_; }

 private:
  model::Robot robot_;
  BodyLayout layout_;
  SolverIterations iterations_;
  std::unique_ptr<b2World> world_;
  b2Body* ground_ = nullptr;
  std::array<b2Body*, kNbodies> bodies_{};
  std::array<b2Joint*, kNjoints> joints_{};
  std::array<b2Joint*, model::kNlegs> welds_{};
  Contacts contacts_;
  double last_dt_ = 0.0;
  long clamped_steps_ = 0;
  Vector2 origin_ = Vector2::Zero();
  Vector2 frame_velocity_ = Vector2::Zero();
  bool falling_ = false;  // the frame falls freely: no weld, Box2D's gravity off

  // Shifts Box2D's world origin by whole metres towards p (Σ0), as kRecenterDistance and
  // kRecenterHeight say.
  void recenter(const Vector2& p);
  // Whole m/s of the torso's Box2D velocity into frame_velocity() once it reaches kRecenterSpeed.
  void recenter_velocity();
  // Into the free-falling frame (no weld), or back to the ground's (before a weld is made).
  void fall();
  void land();
};

}  // namespace biped9::ragdoll
