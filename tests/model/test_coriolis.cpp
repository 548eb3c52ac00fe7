// C_T: Ḣ_T − 2 C_T skew-symmetric (Ḣ_T by central differences along q̇), and C_T q̇ against the
// Lagrangian: d/dt ∂K/∂q̇ − ∂K/∂q = H q̈ + (Ḣ q̇ − ∂K/∂q), so C_T q̇ = Ḣ q̇ − ∂K/∂q.
#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "support/finite_diff.hpp"
#include "support/random_state.hpp"
#include "terms_fixture.hpp"

namespace biped9::model {
namespace {

using test::central_difference;
using test::terms_at;

MatrixQ Hdot_fd(const test::State& s) {
  const auto H = [&](const VectorQ& q) { return terms_at(q, s.qd).H.reshaped().eval(); };
  return central_difference(H, s.q, s.qd).reshaped(kNq, kNq);
}

TEST(Coriolis, HdotMinusTwoCIsSkew) {
  std::mt19937 rng(4);
  for (int i = 0; i < 50; ++i) {
    const test::State s = test::random_state(rng);
    const MatrixQ C = coriolis_matrix(test::robot(), terms_at(s.q, s.qd));
    const MatrixQ N = Hdot_fd(s) - 2.0 * C;
    EXPECT_LT((N + N.transpose()).cwiseAbs().maxCoeff(), 1e-7 * C.cwiseAbs().maxCoeff());
  }
}

TEST(Coriolis, MatchesTheLagrangian) {
  std::mt19937 rng(5);
  for (int i = 0; i < 50; ++i) {
    const test::State s = test::random_state(rng);
    const Data d = terms_at(s.q, s.qd);
    const VectorQ dK_dq = test::gradient(
        [&](const VectorQ& q) { return 0.5 * s.qd.dot(terms_at(q, s.qd).H * s.qd); }, s.q);
    const VectorQ expected = Hdot_fd(s) * s.qd - dK_dq;
    EXPECT_LT(test::rel_error(d.C_qd, expected), 1e-7);
    // C_T q̇ (summed over the bodies) against C_T times q̇: two orderings of sums whose terms
    // reach Σ_j |C_ij| |q̇_j|, each within kNq ε of that scale (a 9-term dot product).
    const MatrixQ C = coriolis_matrix(test::robot(), d);
    const double scale = (C.cwiseAbs() * s.qd.cwiseAbs()).maxCoeff();
    EXPECT_LE((d.C_qd - C * s.qd).cwiseAbs().maxCoeff(),
              kNq * std::numeric_limits<double>::epsilon() * scale);
  }
}

}  // namespace
}  // namespace biped9::model
