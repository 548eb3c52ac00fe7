// The simulator's inner loop allocates nothing: HybridSystem::rhs (model terms, controller,
// contact dynamics) in every phase of the walk and the jump. Its own binary (the counter
// replaces the global allocation functions).
#include <gtest/gtest.h>

#include <vector>

#include "sim/hybrid_system.hpp"
#include "sim/run.hpp"
#include "support/allocation_counter.hpp"

namespace biped9::sim {
namespace {

using test::allocations_in;

// The counter sees both routes to the heap, so a zero below means something.
TEST(SimNoAllocation, CounterSeesOperatorNewAndEigenHeapObjects) {
  std::vector<double> v;
  EXPECT_EQ(allocations_in([&] { v.resize(model::kNq); }), 1);
  Eigen::VectorXd x;
  EXPECT_EQ(allocations_in([&] { x.resize(model::kNq); }), 1);
  EXPECT_EQ(v.size() + x.size(), 2u * model::kNq);
}

// Each phase of the plan entered at the plan's initial state, with the held feet anchored a
// little off their poses so that the drift correction γ = 2ω_b J_c q̇ + ω_b² (pose − anchor)
// is not zero.
void expect_rhs_allocates_nothing(const std::string& scenario) {
  const model::Robot robot = model::Robot::table2();
  const Scenario s = find_scenario(scenario);
  const control::GaitPlan plan = plan_of(s, robot);
  control::GaitController ctl(robot, plan);
  HybridSystem sys(robot, s.settings, &ctl);
  HybridSystem::State x;
  for (int i = 0; i < model::kNq; ++i) {
    x[i] = plan.q0(i);
    x[model::kNq + i] = plan.qd0(i);
  }
  const double t = 0.05, w = s.settings.baumgarte;
  for (std::size_t index = 0; index < plan.phases.size(); ++index) {
    SCOPED_TRACE(scenario + " phase " + std::to_string(index));
    sys.contacts = model::contacts_of(plan.phases[index].phase);
    HybridSystem::Eval e;
    sys.eval(0.0, x, e);
    for (int j = 0; j < model::kNlegs; ++j)
      sys.anchor[j] = foot_pose(e.d, j) - model::Vector3(1e-3, -2e-3, 3e-3);
    ctl.enter(index, 0.0, e.d);

    HybridSystem::State dx;
    EXPECT_EQ(allocations_in([&] { sys.rhs(x, dx, t); }), 0);

    // rhs did its work: ẋ = (q̇, q̈) with q̈ on the held feet's corrected constraint
    // J_cj q̈ + J̇_cj q̇ = −γ_j.
    sys.eval(t, x, e);
    for (int i = 0; i < model::kNq; ++i) {
      EXPECT_EQ(dx[i], x[model::kNq + i]);
      EXPECT_EQ(dx[model::kNq + i], e.fd.qdd(i));
    }
    for (int j = 0; j < model::kNlegs; ++j) {
      if (!sys.contacts.held(j)) continue;
      const model::Vector3 rate = e.d.Jc.middleRows<3>(3 * j) * e.d.qd;
      const model::Vector3 gamma = 2 * w * rate + w * w * (foot_pose(e.d, j) - sys.anchor[j]);
      const auto J = e.d.Jc.middleRows<3>(3 * j);
      const model::Vector3 residual = J * e.fd.qdd + e.d.Jcdot_qd.segment<3>(3 * j) + gamma;
      // Relative to the size of the products summed in J_cj q̈ (round-off's scale).
      const double scale = (J.cwiseAbs() * e.fd.qdd.cwiseAbs()).maxCoeff();
      EXPECT_LT(residual.cwiseAbs().maxCoeff(), 1e-12 * scale);
    }
  }
}

TEST(SimNoAllocation, HybridSystemRhsInEveryPhaseOfTheWalk) {
  expect_rhs_allocates_nothing("walk");
}

TEST(SimNoAllocation, HybridSystemRhsInEveryPhaseOfTheJump) {
  expect_rhs_allocates_nothing("jump");
}

}  // namespace
}  // namespace biped9::sim
