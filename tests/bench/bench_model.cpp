// Model benchmarks: run `biped9_bench` (Release). No timing is asserted anywhere.
#include <benchmark/benchmark.h>

#include "model/centroidal.hpp"
#include "model/dynamics.hpp"
#include "model/sin_cos.hpp"
#include "model/terms.hpp"
#include "model/zmp.hpp"

namespace {

using namespace biped9::model;

// One mid-stride state of the Table II robot.
struct BenchState {
  Robot robot = Robot::table2();
  VectorQ q, qd;
  BenchState() {
    q << 0.1, 1.1, 0.05, 0.3, -0.6, 0.2, -0.2, -0.3, 0.4;
    qd << 0.8, -0.1, 0.2, 1.0, -2.0, 0.5, -1.0, 1.5, -0.3;
  }
  Data terms() const {
    Data data;
    compute_terms(robot, q, qd, data);
    return data;
  }
};

// H, C q̇, g, J_c and J̇_c q̇ at one state (the whole of compute_terms).
void BM_ModelTerms(benchmark::State& state) {
  const BenchState s;
  Data data;
  for (auto _ : state) {
    compute_terms(s.robot, s.q, s.qd, data);
    benchmark::DoNotOptimize(data.H.data());
    benchmark::DoNotOptimize(data.Jcdot_qd.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_ModelTerms);

// The state's eight angle lanes, by sin_cos and by its portable path.
void sin_cos_loop(benchmark::State& state, SinCos (*f)(const AngleLanes&)) {
  AngleLanes x = {0.05, 1.2, 0.7, 2.4, -0.3, 0.9, 1.8, 0.0};
  for (auto _ : state) {
    benchmark::DoNotOptimize(x.data());
    const SinCos sc = f(x);
    benchmark::DoNotOptimize(sc.sin.data());
    benchmark::DoNotOptimize(sc.cos.data());
  }
}
void BM_SinCos(benchmark::State& state) {
  sin_cos_loop(state, sin_cos);
}
BENCHMARK(BM_SinCos);
void BM_SinCosScalar(benchmark::State& state) {
  sin_cos_loop(state, sin_cos_scalar);
}
BENCHMARK(BM_SinCosScalar);

// Constrained forward dynamics on top of the terms.
void contact_dynamics_loop(benchmark::State& state, Contacts contacts) {
  const Data data = BenchState().terms();
  const VectorQ tau = VectorQ::Zero();
  for (auto _ : state) {
    const ContactDynamics out = forward_dynamics_contact(data, tau, contacts);
    benchmark::DoNotOptimize(out.qdd.data());
  }
}

// Single support (the simulator's inner loop) and double support.
void BM_ContactDynamics(benchmark::State& state) {
  contact_dynamics_loop(state, Contacts{true, false});
}
BENCHMARK(BM_ContactDynamics);

void BM_ContactDynamicsDouble(benchmark::State& state) {
  contact_dynamics_loop(state, Contacts{true, true});
}
BENCHMARK(BM_ContactDynamicsDouble);

// Inverse dynamics in single support on leg 1.
void BM_InverseDynamics(benchmark::State& state) {
  const Data data = BenchState().terms();
  const VectorQ qdd = VectorQ::Constant(0.5);
  for (auto _ : state) {
    const SingleSupportWrench out = inverse_dynamics_single(data, 0, qdd);
    benchmark::DoNotOptimize(out.tau_m.data());
  }
}
BENCHMARK(BM_InverseDynamics);

// p_G, J_G, J̇_G q̇, A_G, Ȧ_G q̇ and h_G on top of the terms.
void BM_Centroidal(benchmark::State& state) {
  const BenchState s;
  const Data data = s.terms();
  for (auto _ : state) {
    const Centroidal c = compute_centroidal(s.robot, data);
    benchmark::DoNotOptimize(c.A.data());
    benchmark::DoNotOptimize(c.Adot_qd.data());
  }
}
BENCHMARK(BM_Centroidal);

// The ZMP from double support's contact wrenches and from the momentum rate.
void BM_Zmp(benchmark::State& state) {
  const BenchState s;
  const Data data = s.terms();
  const Centroidal c = compute_centroidal(s.robot, data);
  const ContactDynamics fd = forward_dynamics_contact(data, VectorQ::Zero(), Contacts{true, true});
  for (auto _ : state) {
    const auto from_contacts = zero_moment_point(contact_wrench(data, fd.F_c, c.com), 0.0);
    const auto from_momentum =
        zero_moment_point(ground_reaction(c, momentum_rate(c, fd.qdd), s.robot.gravity), 0.0);
    benchmark::DoNotOptimize(from_contacts);
    benchmark::DoNotOptimize(from_momentum);
  }
}
BENCHMARK(BM_Zmp);

}  // namespace
