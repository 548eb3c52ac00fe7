// Model benchmarks: run `biped9_bench` (Release). No timing is asserted anywhere.
#include <benchmark/benchmark.h>

#include "model/dynamics.hpp"
#include "model/terms.hpp"

namespace {

using namespace biped9::model;

// H, C q̇, g, J_c and J̇_c q̇ at one state (the whole of compute_terms).
void BM_ModelTerms(benchmark::State& state) {
  const Robot robot = Robot::table2();
  VectorQ q, qd;
  q << 0.1, 1.1, 0.05, 0.3, -0.6, 0.2, -0.2, -0.3, 0.4;
  qd << 0.8, -0.1, 0.2, 1.0, -2.0, 0.5, -1.0, 1.5, -0.3;
  Data data;
  for (auto _ : state) {
    compute_terms(robot, q, qd, data);
    benchmark::DoNotOptimize(data.H.data());
    benchmark::DoNotOptimize(data.Jcdot_qd.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_ModelTerms);

// Constrained forward dynamics in single support on top of the terms.
void BM_ContactDynamics(benchmark::State& state) {
  const Robot robot = Robot::table2();
  VectorQ q, qd, tau = VectorQ::Zero();
  q << 0.1, 1.1, 0.05, 0.3, -0.6, 0.2, -0.2, -0.3, 0.4;
  qd << 0.8, -0.1, 0.2, 1.0, -2.0, 0.5, -1.0, 1.5, -0.3;
  Data data;
  compute_terms(robot, q, qd, data);
  for (auto _ : state) {
    const ContactDynamics out = forward_dynamics_contact(data, tau, Contacts{true, false});
    benchmark::DoNotOptimize(out.qdd.data());
  }
}
BENCHMARK(BM_ContactDynamics);

}  // namespace
