#include "sim/push_loads.hpp"

#include <algorithm>
#include <cmath>

namespace biped9::sim {
namespace {

// The part [a, b] of push P's window [t_p, t_p + d_p] inside [t0, t1] (a = b: none).
std::pair<double, double> overlap(const Push& p, double t0, double t1) {
  const double a = std::clamp(p.t, t0, t1);
  return {a, std::clamp(p.t + p.duration, a, t1)};
}

model::Vector2 torso_cm(const model::Robot& robot, const model::VectorQ& q) {
  const double c = std::cos(q(2)), s = std::sin(q(2));
  const model::Vector2& r = robot.torso.r_cv;
  return q.head<2>() + model::Vector2(c * r.x() - s * r.y(), s * r.x() + c * r.y());
}

// The polynomial through the M ≤ 4 points (T[k], Y[k]), in Lagrange's form.
struct Interpolant {
  const double* t;
  const model::Vector2* y;
  int m;
  model::Vector2 operator()(double tau) const {
    model::Vector2 sum = model::Vector2::Zero();
    for (int k = 0; k < m; ++k) {
      double w = 1.0;
      for (int l = 0; l < m; ++l)
        if (l != k) w *= (tau - t[l]) / (t[k] - t[l]);
      sum += w * y[k];
    }
    return sum;
  }
  // ∫ over [u, v] by 2-point Gauss–Legendre, exact for a cubic.
  model::Vector2 integral(double u, double v) const {
    const double mid = 0.5 * (u + v), half = 0.5 * (v - u), r = half / std::sqrt(3.0);
    return half * ((*this)(mid - r) + (*this)(mid + r));
  }
};

double cross(const model::Vector2& a, const model::Vector2& b) {
  return a.x() * b.y() - a.y() * b.x();
}

}  // namespace

model::Vector2 push_impulse(const std::vector<Push>& pushes, double t0, double t1) {
  model::Vector2 J = model::Vector2::Zero();
  for (const Push& p : pushes) {
    const auto [a, b] = overlap(p, t0, t1);
    J += (b - a) * p.force;
  }
  return J;
}

model::Vector2 push_moment_of_impulse(const std::vector<Push>& pushes, double t0, double t1) {
  model::Vector2 D = model::Vector2::Zero();
  for (const Push& p : pushes) {
    const auto [a, b] = overlap(p, t0, t1);
    D += 0.5 * ((t1 - a) * (t1 - a) - (t1 - b) * (t1 - b)) * p.force;
  }
  return D;
}

std::vector<PushLoads> push_loads(const std::vector<Push>& pushes, const model::Robot& robot,
                                  const Sample* flight, std::size_t count) {
  std::vector<PushLoads> out(count);
  if (pushes.empty() || count == 0) return out;
  const std::vector<double> edges = push_edges(pushes);
  const double M = robot.total_mass(), t0 = flight[0].t;
  std::vector<double> t(count);
  std::vector<model::Vector2> p_v(count), arm(count);
  for (std::size_t i = 0; i < count; ++i) {
    t[i] = flight[i].t;
    p_v[i] = torso_cm(robot, flight[i].q);
    arm[i] = p_v[i] - flight[i].e.com;
  }
  const int n = int(count), m = std::min(n, 4);
  for (int i = 1; i < n; ++i) {
    // Samples i − 2 … i + 1 around [t_{i−1}, t_i], shifted inside the flight.
    const int j0 = std::clamp(i - 2, 0, n - m);
    const Interpolant arm_at{&t[j0], &arm[j0], m}, p_v_at{&t[j0], &p_v[j0], m};
    PushLoads& L = out[i];
    L = out[i - 1];
    // Stretches of constant force: from t_{i−1} and each edge inside, to the next.
    auto edge = std::upper_bound(edges.begin(), edges.end(), t[i - 1]);
    for (double u = t[i - 1]; u < t[i];) {
      const double v = edge != edges.end() && *edge < t[i] ? *edge++ : t[i];
      const model::Vector2 f = push_force(pushes, u);
      if (f != model::Vector2::Zero()) {
        L.angular_momentum += cross(arm_at.integral(u, v), f);
        L.energy += f.dot(p_v_at(v) - p_v_at(u));
      }
      u = v;
    }
    L.com_velocity = push_impulse(pushes, t0, t[i]) / M;
    L.com_position = push_moment_of_impulse(pushes, t0, t[i]) / M;
  }
  return out;
}

}  // namespace biped9::sim
