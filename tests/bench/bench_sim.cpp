// Simulator benchmarks: one RK4 step in single support with the controller in the loop, and
// whole scenarios.
#include <benchmark/benchmark.h>

#include "sim/hybrid_system.hpp"
#include "sim/run.hpp"

namespace {

using namespace biped9;

// One RK4 step (4 evaluations of terms, controller and contact dynamics) of the step scenario.
void BM_SimStep(benchmark::State& state) {
  const model::Robot robot = model::Robot::table2();
  const sim::Scenario s = sim::find_scenario("step");
  const control::GaitPlan plan = sim::plan_of(s, robot);
  control::GaitController ctl(robot, plan);
  sim::SimSettings settings;
  sim::HybridSystem sys(robot, settings, &ctl);
  sys.contacts = {true, false};
  sim::HybridSystem::State x;
  for (int i = 0; i < model::kNq; ++i) {
    x[i] = plan.q0(i);
    x[model::kNq + i] = plan.qd0(i);
  }
  sim::HybridSystem::Eval e;
  sys.eval(0.0, x, e);
  sys.anchor[0] = sim::foot_pose(e.d, 0);
  ctl.enter(0, 0.0, e.d);
  boost::numeric::odeint::runge_kutta4<sim::HybridSystem::State> rk4;
  const auto rhs = [&sys](const sim::HybridSystem::State& s, sim::HybridSystem::State& ds,
                          double t) { sys.rhs(s, ds, t); };
  for (auto _ : state) {
    sim::HybridSystem::State y = x;
    rk4.do_step(rhs, y, 0.1, 1e-3);
    benchmark::DoNotOptimize(y.data());
  }
}
BENCHMARK(BM_SimStep);

void BM_Scenario(benchmark::State& state, const char* name) {
  const model::Robot robot = model::Robot::table2();
  const sim::Scenario s = sim::find_scenario(name);
  for (auto _ : state) {
    const sim::ScenarioRun run = sim::run_scenario(s, robot);
    benchmark::DoNotOptimize(run.sim.samples.data());
  }
}
BENCHMARK_CAPTURE(BM_Scenario, walk, "walk")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Scenario, step, "step")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Scenario, jump, "jump")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Scenario, run, "run")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Scenario, slope, "slope")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Scenario, stairs, "stairs")->Unit(benchmark::kMillisecond);

}  // namespace
