// Central differences for the identity tests: (f(x + h d) − f(x − h d)) / 2h, error O(h²).
#pragma once

#include <Eigen/Core>

namespace biped9::test {

inline constexpr double kStep = 1e-6;

template <class F, class V>
auto central_difference(F&& f, const V& x, const V& direction, double h = kStep) {
  const V xp = x + h * direction;
  const V xm = x - h * direction;
  return ((f(xp) - f(xm)) / (2.0 * h)).eval();
}

// Jacobian ∂f/∂x, column by column.
template <class F, class V>
Eigen::MatrixXd jacobian(F&& f, const V& x, double h = kStep) {
  Eigen::MatrixXd J;
  for (int i = 0; i < x.size(); ++i) {
    V e = V::Zero(x.size());
    e(i) = 1.0;
    const Eigen::VectorXd col = central_difference(f, x, e, h);
    if (i == 0) J.resize(col.size(), x.size());
    J.col(i) = col;
  }
  return J;
}

// Gradient of a scalar function, coordinate by coordinate.
template <class F, class V>
V gradient(F&& f, const V& x, double h = kStep) {
  V g(x.size());
  for (int i = 0; i < x.size(); ++i) {
    V xp = x, xm = x;
    xp(i) += h;
    xm(i) -= h;
    g(i) = (f(xp) - f(xm)) / (2.0 * h);
  }
  return g;
}

// ‖a − b‖∞ / max(1, ‖b‖∞): relative for large quantities, absolute for small ones.
template <class A, class B>
double rel_error(const A& a, const B& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}

}  // namespace biped9::test
