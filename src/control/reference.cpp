#include "control/reference.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

namespace biped9::control {

Quintic::Quintic(double T, Ref start, Ref end) : T_(T), end_(end) {
  // p(t) = c0 + c1 t + c2 t² + c3 t³ + c4 t⁴ + c5 t⁵ with the six boundary conditions.
  c_[0] = start.p;
  c_[1] = start.v;
  c_[2] = 0.5 * start.a;
  Eigen::Matrix3d A;
  A << std::pow(T, 3), std::pow(T, 4), std::pow(T, 5),    //
      3 * T * T, 4 * std::pow(T, 3), 5 * std::pow(T, 4),  //
      6 * T, 12 * T * T, 20 * std::pow(T, 3);
  const Eigen::Vector3d b(end.p - (c_[0] + c_[1] * T + c_[2] * T * T),
                          end.v - (c_[1] + 2 * c_[2] * T), end.a - 2 * c_[2]);
  const Eigen::Vector3d x = A.partialPivLu().solve(b);
  c_[3] = x(0);
  c_[4] = x(1);
  c_[5] = x(2);
  // The derivatives' coefficients once, not at every evaluation.
  for (int k = 1; k <= 5; ++k) cv_[k - 1] = k * c_[k];
  for (int k = 2; k <= 5; ++k) ca_[k - 2] = k * (k - 1) * c_[k];
}

Ref Quintic::operator()(double t) const {
  if (t < 0.0) t = 0.0;
  if (t > T_) {
    const double dt = t - T_;
    return {end_.p + end_.v * dt + 0.5 * end_.a * dt * dt, end_.v + end_.a * dt, end_.a};
  }
  // Horner's rule on each polynomial.
  Ref r;
  for (int k = 5; k >= 0; --k) r.p = r.p * t + c_[k];
  for (int k = 4; k >= 0; --k) r.v = r.v * t + cv_[k];
  for (int k = 3; k >= 0; --k) r.a = r.a * t + ca_[k];
  return r;
}

Ref Lipm::operator()(double t) const {
  // cosh ωt and sinh ωt from one exponential, m = e^{ωt} − 1 (accurate near t = 0):
  //   sinh ωt = m (m + 2) / (2 (m + 1)),   cosh ωt = 1 + m² / (2 (m + 1))
  const double m = std::expm1(w_ * t), h = 0.5 / (m + 1.0);
  const double c = 1.0 + m * m * h, s = m * (m + 2.0) * h;
  const double A = x0_ - p_, B = v0_ / w_;
  const double x = p_ + A * c + B * s;
  return {x, w_ * (A * s + B * c), w_ * w_ * (x - p_)};
}

Ref swing_height(double t, double T, double clearance) {
  if (t >= T) return {};
  const double s = std::max(t, 0.0) / T, c = 16 * clearance;
  // y(s) = c (s² − 2s³ + s⁴)
  const double y = c * (s * s - 2 * s * s * s + s * s * s * s);
  const double dy = c * (2 * s - 6 * s * s + 4 * s * s * s);
  const double ddy = c * (2 - 12 * s + 12 * s * s);
  return {y, dy / T, ddy / (T * T)};
}

Ref toe_slap(double t, double T, double omega_td) {
  if (t >= T) return {-omega_td * (t - T), -omega_td, 0.0};
  const double s = std::max(t, 0.0) / T, k = omega_td * T;
  // β(s) = k (s² − s³)
  return {k * (s * s - s * s * s), k * (2 * s - 3 * s * s) / T, k * (2 - 6 * s) / (T * T)};
}

double smooth_step(double t, double T) {
  const double s = std::clamp(t / T, 0.0, 1.0);
  return s * s * s * (10 - 15 * s + 6 * s * s);
}

}  // namespace biped9::control
