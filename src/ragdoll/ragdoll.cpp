// Box2D mass data (b2MassData): `center` is the CoM in the body frame and `I` the inertia
// about the body ORIGIN, I = I_cm + m |center|² (b2Body::SetMassData subtracts m |center|²).
// Box2D moves bodies by symplectic Euler, v ← v + h (g + F/m), then joint impulses, then
// x ← x + h v; a body's b2Vec2 velocity is that of its CoM. A weld's impulse P (linear, applied
// to body B at the anchor) and Z (angular) give the wrench P/h, Z/h on body B (b2WeldJoint).
#include "ragdoll/ragdoll.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include <box2d/box2d.h>

namespace biped9::ragdoll {
namespace {

b2Vec2 to_b2(const Vector2& v) {
  return b2Vec2(float(v.x()), float(v.y()));
}

Vector2 from_b2(const b2Vec2& v) {
  return Vector2(v.x, v.y);
}

std::string body_name(int b) {
  static const char* const links[] = {"thigh", "shank", "foot"};
  if (b == 0) return "torso";
  return "leg" + std::to_string(1 + (b - 1) / model::kNlinks) + "." +
         links[(b - 1) % model::kNlinks];
}

std::optional<Unrepresentable> out_of_range(const std::string& field, double value,
                                            const char* unit) {
  if (value >= kMinMagnitude && value <= kMaxMagnitude) return std::nullopt;
  char text[320];
  const bool low = value < kMinMagnitude;
  std::snprintf(text, sizeof text,
                "%g %s is %s what the float32 ragdoll can represent (Box2D multiplies and divides "
                "up to three masses, inertias and lengths in float32: %s %g %s such products "
                "leave its normal range)",
                value, unit, low ? "below" : "above", low ? "below" : "above",
                low ? kMinMagnitude : kMaxMagnitude, unit);
  return Unrepresentable{field, text};
}

}  // namespace

std::optional<Unrepresentable> float32_unrepresentable(const model::Robot& robot) {
  // Gravity is only Box2D's b2Vec2 (zero, say, is fine): it must not overflow a product.
  if (robot.gravity > kMaxMagnitude) return out_of_range("gravity", robot.gravity, "m/s^2");
  const BodyLayout layout = body_layout(robot);
  for (int b = 0; b < kNbodies; ++b) {
    const std::string name = body_name(b);
    const BodyFrame& frame = layout.bodies[b];
    // The torso's length only draws it; a link's is its distal joint.
    if (b > 0)
      if (auto bad = out_of_range(name + ".length", -frame.local_distal.y(), "m")) return bad;
    if (auto bad = out_of_range(name + ".mass", frame.mass, "kg")) return bad;
    if (auto bad = out_of_range(name + ".inertia", frame.inertia_cm, "kg m^2")) return bad;
    for (int i = 0; i < 2 && b == 0; ++i)
      if (std::abs(frame.local_center(i)) > kMaxMagnitude)
        return out_of_range("torso.com[" + std::to_string(i) + "]", std::abs(frame.local_center(i)),
                            "m");
    const double shift = frame.mass * frame.local_center.squaredNorm();
    const double origin = frame.inertia_cm + shift;
    if (frame.inertia_cm < kMinInertiaShare * origin) {
      char text[400];
      std::snprintf(text, sizeof text,
                    "%g kg m^2 is below what the float32 ragdoll can represent (Box2D holds the "
                    "inertia about the link's origin, I + m|c|^2 = %g kg m^2, in float32 and "
                    "subtracts m|c|^2 = %g kg m^2 again: below %.3g kg m^2 less than 3 "
                    "significant digits of I survive)",
                    frame.inertia_cm, origin, shift,
                    kMinInertiaShare * shift / (1.0 - kMinInertiaShare));
      return Unrepresentable{name + ".inertia", text};
    }
    if (auto bad = out_of_range(name + ".inertia", origin, "kg m^2 (about the link's origin)"))
      return bad;
  }
  return std::nullopt;
}

Box2dLimits box2d_limits() {
  return {std::to_string(b2_version.major) + "." + std::to_string(b2_version.minor) + "." +
              std::to_string(b2_version.revision),
          b2_maxTranslation, b2_maxRotation, b2_linearSlop};
}

namespace {

// The chain's vertices: the profile's points between its horizontal extensions, in Box2D's
// world (float, from the origin), consecutive duplicates dropped (Box2D refuses them).
std::vector<b2Vec2> chain_vertices(const model::Ground& ground) {
  const double reach = 0.1 * model::kGroundReach;
  if (ground.points().empty()) return {b2Vec2(float(-reach), 0.0f), b2Vec2(float(reach), 0.0f)};
  std::vector<model::Vector2> points = ground.points();
  points.insert(points.begin(), {std::min(-reach, points.front().x() - 1.0), points.front().y()});
  points.emplace_back(std::max(reach, points.back().x() + 1.0), points.back().y());
  std::vector<b2Vec2> out;
  for (const model::Vector2& p : points) {
    const b2Vec2 v = to_b2(p);
    if (out.empty() || b2DistanceSquared(out.back(), v) > b2_linearSlop * b2_linearSlop)
      out.push_back(v);
  }
  return out;
}

}  // namespace

Ragdoll::Ragdoll(const model::Robot& robot, SolverIterations iterations,
                 const model::Ground& ground)
    : robot_(robot), layout_(body_layout(robot)), iterations_(iterations) {
  if (const auto bad = float32_unrepresentable(robot))
    throw std::invalid_argument("Ragdoll: " + bad->field + ": " + bad->reason);
  world_ = std::make_unique<b2World>(b2Vec2(0.0f, float(-robot.gravity)));
  world_->SetAllowSleeping(false);
  world_->SetContinuousPhysics(false);

  b2BodyDef ground_def;
  ground_ = world_->CreateBody(&ground_def);
  const std::vector<b2Vec2> chain = chain_vertices(ground);
  b2ChainShape shape;
  shape.CreateChain(chain.data(), int32(chain.size()), chain.front(), chain.back());
  ground_->CreateFixture(&shape, 0.0f);

  // Bodies: dynamic, no fixtures, explicit mass data.
  for (int b = 0; b < kNbodies; ++b) {
    b2BodyDef def;
    def.type = b2_dynamicBody;
    def.allowSleep = false;
    bodies_[b] = world_->CreateBody(&def);
    const BodyFrame& frame = layout_.bodies[b];
    b2MassData mass;
    mass.mass = float(frame.mass);
    mass.center = to_b2(frame.local_center);
    mass.I = float(frame.inertia_cm + frame.mass * frame.local_center.squaredNorm());
    bodies_[b]->SetMassData(&mass);
  }

  // Revolute joints: the distal body's origin on the proximal body's distal point.
  for (int i = 0; i < kNjoints; ++i) {
    const JointFrame& joint = layout_.joints[i];
    b2RevoluteJointDef def;
    def.bodyA = bodies_[joint.proximal];
    def.bodyB = bodies_[joint.distal];
    def.localAnchorA = to_b2(joint.anchor_proximal);
    def.localAnchorB = b2Vec2(0.0f, 0.0f);
    def.collideConnected = false;
    joints_[i] = world_->CreateJoint(&def);
  }
  fall();  // no weld yet
}

Ragdoll::~Ragdoll() = default;

void Ragdoll::set_state(const VectorQ& q, const VectorQ& qd) {
  set_bodies(bodies_from_state(robot_, q, qd));
}

namespace {

// Whole units of v, per coordinate, where |v_i| reaches `from`; else 0.
Vector2 whole_part(const Vector2& v, double from) {
  const auto whole = [from](double x) { return std::abs(x) >= from ? std::round(x) : 0.0; };
  return {whole(v.x()), whole(v.y())};
}

}  // namespace

void Ragdoll::recenter(const Vector2& p) {
  const Vector2 offset = p - origin_;
  const Vector2 shift(
      std::abs(std::round(offset.x())) >= kRecenterDistance ? std::round(offset.x()) : 0.0,
      std::abs(offset.y()) > kRecenterHeight ? std::round(offset.y()) : 0.0);
  if (shift.isZero()) return;
  // Box2D subtracts the shift (whole metres, exact in float) from every position, exactly for
  // those within a factor 2 of it (Sterbenz), the ground and its welds included.
  world_->ShiftOrigin(to_b2(shift));
  origin_ += shift;
}

void Ragdoll::recenter_velocity() {
  const Vector2 shift = whole_part(from_b2(bodies_[0]->GetLinearVelocity()), kRecenterSpeed);
  if (shift.isZero()) return;
  // Subtracting whole m/s is exact or within half a float32 ulp of the result.
  for (b2Body* body : bodies_) body->SetLinearVelocity(body->GetLinearVelocity() - to_b2(shift));
  frame_velocity_ += shift;
}

void Ragdoll::fall() {
  world_->SetGravity(b2Vec2(0.0f, 0.0f));
  falling_ = true;
}

void Ragdoll::land() {
  if (!falling_) return;
  // The frame's fraction of a metre and its velocity go back to the bodies (their float32
  // positions and velocities are small there), the ground under origin() again.
  const Vector2 whole = origin_.array().round().matrix();
  const Vector2 fraction = origin_ - whole;
  if (!fraction.isZero() || !frame_velocity_.isZero())
    for (b2Body* body : bodies_) {
      body->SetTransform(to_b2(from_b2(body->GetPosition()) + fraction), body->GetAngle());
      body->SetLinearVelocity(to_b2(from_b2(body->GetLinearVelocity()) + frame_velocity_));
    }
  origin_ = whole;
  frame_velocity_.setZero();
  ground_->SetTransform(to_b2(-whole), 0.0f);
  world_->SetGravity(b2Vec2(0.0f, float(-robot_.gravity)));
  falling_ = false;
}

void Ragdoll::set_bodies(const BodyStates& states) {
  recenter(states[0].origin);
  if (falling_) frame_velocity_ = whole_part(states[0].com_velocity, kRecenterSpeed);
  for (int b = 0; b < kNbodies; ++b) {
    bodies_[b]->SetTransform(to_b2(states[b].origin - origin_), float(states[b].angle));
    bodies_[b]->SetLinearVelocity(to_b2(states[b].com_velocity - frame_velocity_));
    bodies_[b]->SetAngularVelocity(float(states[b].omega));
  }
}

BodyStates Ragdoll::bodies() const {
  BodyStates states;
  for (int b = 0; b < kNbodies; ++b)
    states[b] = {from_b2(bodies_[b]->GetPosition()) + origin_, bodies_[b]->GetAngle(),
                 from_b2(bodies_[b]->GetLinearVelocity()) + frame_velocity_,
                 bodies_[b]->GetAngularVelocity()};
  return states;
}

void Ragdoll::state(VectorQ& q, VectorQ& qd) const {
  state_from_bodies(robot_, bodies(), q, qd);
}

void Ragdoll::set_contacts(Contacts contacts) {
  if (contacts.count() > 0) land();
  for (int j = 0; j < model::kNlegs; ++j) {
    const bool held = contacts.held(j);
    if (held && welds_[j] == nullptr) {
      b2Body* foot = bodies_[link_body(j, 2)];
      b2WeldJointDef def;
      def.Initialize(ground_, foot,
                     foot->GetWorldPoint(to_b2(layout_.bodies[link_body(j, 2)].local_distal)));
      welds_[j] = world_->CreateJoint(&def);
    } else if (!held && welds_[j] != nullptr) {
      world_->DestroyJoint(welds_[j]);
      welds_[j] = nullptr;
    }
  }
  contacts_ = contacts;
  if (contacts.count() == 0) fall();
}

void Ragdoll::apply_torques(const Vector6& tau_m) {
  for (int i = 0; i < kNjoints; ++i) {
    const JointFrame& joint = layout_.joints[i];
    bodies_[joint.distal]->ApplyTorque(float(tau_m(i)), true);
    bodies_[joint.proximal]->ApplyTorque(float(-tau_m(i)), true);
  }
}

void Ragdoll::apply_torso_force(const Vector2& f) {
  if (f.x() != 0.0 || f.y() != 0.0) bodies_[0]->ApplyForceToCenter(to_b2(f), true);
}

void Ragdoll::step(double dt, SolverIterations iterations) {
  if (!(dt >= kMinTimeStep && std::isfinite(dt))) {
    char text[120];
    std::snprintf(text, sizeof text, "Ragdoll::step: a step of %g s (at least %g s)", dt,
                  kMinTimeStep);
    throw std::invalid_argument(text);
  }
  world_->Step(float(dt), iterations.velocity, iterations.position);
  last_dt_ = dt;
  if (falling_) {
    // The frame's fall by Box2D's symplectic Euler (v then x) over Box2D's float32 step.
    const double h = float(dt);
    frame_velocity_.y() -= h * robot_.gravity;
    origin_ += h * frame_velocity_;
    recenter_velocity();
  }
  recenter(origin_ + from_b2(bodies_[0]->GetPosition()));
  // Box2D scales its (relative) v so that |h v| ≤ b2_maxTranslation and |h ω| ≤ b2_maxRotation.
  const float h = float(dt);
  const bool clamped = std::any_of(bodies_.begin(), bodies_.end(), [h](const b2Body* body) {
    return h * body->GetLinearVelocity().Length() >= 0.999f * b2_maxTranslation ||
           h * std::abs(body->GetAngularVelocity()) >= 0.999f * b2_maxRotation;
  });
  clamped_steps_ += clamped ? 1 : 0;
}

VectorC Ragdoll::toe_wrenches() const {
  VectorC F = VectorC::Zero();
  if (last_dt_ <= 0.0) return F;
  for (int j = 0; j < model::kNlegs; ++j) {
    if (welds_[j] == nullptr) continue;
    // inv_dt = 1 returns the step's impulses themselves.
    F.segment<2>(3 * j) = from_b2(welds_[j]->GetReactionForce(1.0f)) / last_dt_;
    F(3 * j + 2) = welds_[j]->GetReactionTorque(1.0f) / last_dt_;
  }
  return F;
}

Vector2 Ragdoll::com() const {
  Vector2 sum = Vector2::Zero();
  double mass = 0.0;
  for (int b = 0; b < kNbodies; ++b) {
    sum += layout_.bodies[b].mass * from_b2(bodies_[b]->GetWorldCenter());
    mass += layout_.bodies[b].mass;
  }
  return sum / mass + origin_;
}

double Ragdoll::joint_drift() const {
  double drift = 0.0;
  for (const b2Joint* joint : joints_)
    drift = std::max(drift, (from_b2(joint->GetAnchorA()) - from_b2(joint->GetAnchorB())).norm());
  return drift;
}

}  // namespace biped9::ragdoll
