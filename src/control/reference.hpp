// Reference trajectories of the gait controller: smooth 1-D segments with their first two
// derivatives, composed into the Cartesian references of Sec. IV-B (hip x, y; torso angle;
// swing ankle x, y with ground clearance; swing-foot pitch).
#pragma once

#include <array>

namespace biped9::control {

// A reference value and its first two time derivatives.
struct Ref {
  double p = 0.0, v = 0.0, a = 0.0;
};

// Quintic polynomial over [0, T] matching (p, v, a) at both ends; held (with v, a continued as
// a parabola) outside.
class Quintic {
 public:
  Quintic() = default;
  Quintic(double T, Ref start, Ref end);
  static Quintic hold(double p) { return Quintic(1.0, {p, 0, 0}, {p, 0, 0}); }
  Ref operator()(double t) const;
  double duration() const { return T_; }

 private:
  double T_ = 1.0;
  std::array<double, 6> c_{};   // p(t) = Σ c_k t^k
  std::array<double, 5> cv_{};  // ṗ(t) = Σ cv_k t^k,  cv_k = (k+1) c_{k+1}
  std::array<double, 4> ca_{};  // p̈(t) = Σ ca_k t^k,  ca_k = (k+2)(k+1) c_{k+2}
  Ref end_;
};

// Linear inverted pendulum with its centre of pressure at p: x = p + A cosh ωt + B sinh ωt,
// ẍ = ω² (x − p).
class Lipm {
 public:
  Lipm() = default;
  Lipm(double omega, double p, double x0, double v0) : w_(omega), p_(p), x0_(x0), v0_(v0) {}
  Ref operator()(double t) const;

 private:
  double w_ = 1.0, p_ = 0.0, x0_ = 0.0, v0_ = 0.0;
};

// Either kind of segment for the hip's x.
class HipX {
 public:
  HipX() = default;
  HipX(Quintic q) : quintic_(q), is_lipm_(false) {}
  HipX(Lipm l) : lipm_(l), is_lipm_(true) {}
  Ref operator()(double t) const { return is_lipm_ ? lipm_(t) : quintic_(t); }

 private:
  Quintic quintic_;
  Lipm lipm_;
  bool is_lipm_ = false;
};

// Height of a swing ankle (the heel) over s = t/T ∈ [0, 1]: leaves the ground and comes back
// to it at rest, peaking at `clearance`; held on the ground after T.
//   y(s) = 16 c s²(1 − s)²
Ref swing_height(double t, double T, double clearance);

// The swing foot's toe-down rotation about its heel: a pitch (toe up) added over s = t/T that
// is zero at both ends and turns at T with rate −ω_td, so that the toe meets the ground while
// the heel rests on it; continues down after T.
//   β(s) = ω_td T s²(1 − s)
Ref toe_slap(double t, double T, double omega_td);

// Smooth step 0 → 1 over [0, T] (10s³ − 15s⁴ + 6s⁵), clamped outside.
double smooth_step(double t, double T);

}  // namespace biped9::control
