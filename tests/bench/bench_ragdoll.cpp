// Ragdoll benchmarks: one Box2D step of the ragdoll at the comparison's default settings
// (h = 50 µs, 20 velocity / 10 position iterations), torques applied. Arg 0: flight from the
// `flight` default state; arg 1: single support on a welded foot with holding torques. The state
// is reset every 1000 steps (50 ms), outside the timing. No timing is asserted anywhere.
#include <benchmark/benchmark.h>

#include "ragdoll/scenarios.hpp"

namespace {

using namespace biped9;

void BM_RagdollStep(benchmark::State& state) {
  const model::Robot robot = model::Robot::table2();
  const bool stance = state.range(0) == 1;
  const ragdoll::VectorQ q0 =
      stance ? ragdoll::standing_default_q0() : ragdoll::flight_default_q0();
  const ragdoll::VectorQ qd0 =
      stance ? ragdoll::VectorQ::Zero().eval() : ragdoll::flight_default_qd0();
  const model::Vector6 tau =
      stance ? ragdoll::holding_torques(robot, q0, 0) : model::Vector6::Zero().eval();
  const ragdoll::RagdollSettings settings;
  const double h = 1e-3 / settings.substeps;
  ragdoll::Ragdoll ragdoll(robot, settings.iterations);
  ragdoll.set_contacts({stance, false});
  long n = 0;
  for (auto _ : state) {
    if (n++ % 1000 == 0) {
      state.PauseTiming();
      ragdoll.set_contacts({});
      ragdoll.set_state(q0, qd0);
      ragdoll.set_contacts({stance, false});
      state.ResumeTiming();
    }
    ragdoll.apply_torques(tau);
    ragdoll.step(h);
  }
  benchmark::DoNotOptimize(ragdoll.com());
}
BENCHMARK(BM_RagdollStep)->Arg(0)->Arg(1);

}  // namespace
