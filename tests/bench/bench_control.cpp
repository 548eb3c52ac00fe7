// Control benchmarks: run `biped9_bench` (Release). No timing is asserted anywhere.
#include <benchmark/benchmark.h>

#include "control/wrench_distribution.hpp"
#include "model/centroidal.hpp"
#include "model/terms.hpp"
#include "support/stance.hpp"

namespace {

using namespace biped9;

// The walk's double support (hip 1.0 m high, heels at 0.1 and −0.4 m, torso upright, feet flat)
// asked for gravity compensation with the ZMP 0.1 m ahead of the CoM: the QP's six wrenches and
// ten inequalities, built and solved.
void BM_WrenchDistribution(benchmark::State& state) {
  const model::Robot robot = model::Robot::table2();
  model::Data data;
  model::compute_terms(robot, test::flat_feet_stance(robot, -0.15, 1.0, {0.1, -0.4}),
                       model::VectorQ::Zero(), data);
  const model::Centroidal c = model::compute_centroidal(robot, data);
  model::PlanarWrench desired = model::ground_reaction(c, model::Vector3::Zero(), robot.gravity);
  desired.moment = 0.1 * desired.force.y();
  const std::array<control::FootSupport, 2> feet = {control::flat_foot(data, 0),
                                                    control::flat_foot(data, 1)};
  const control::WrenchDistributionSettings settings{0.8};
  for (auto _ : state) {
    const control::WrenchDistribution w = control::distribute_wrench(feet, desired, settings);
    benchmark::DoNotOptimize(w.F_c.data());
  }
}
BENCHMARK(BM_WrenchDistribution);

}  // namespace
