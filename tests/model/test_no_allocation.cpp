// The model's hot path allocates nothing: compute_terms and the solvers, for every contact set.
// The counter (support/allocation_counter.hpp) sees operator new and malloc, also under ASan.
#include <gtest/gtest.h>

#include <vector>

#include <Eigen/Core>

#include "model/dynamics.hpp"
#include "model/terms.hpp"
#include "support/allocation_counter.hpp"

namespace biped9::model {
namespace {

using test::allocations_in;

// The counter sees both routes to the heap, so a zero below means something.
TEST(ModelNoAllocation, CounterSeesOperatorNewAndEigenHeapObjects) {
  std::vector<double> v;
  EXPECT_EQ(allocations_in([&] { v.resize(kNq); }), 1);
  Eigen::VectorXd x;
  EXPECT_EQ(allocations_in([&] { x.resize(kNq); }), 1);
  EXPECT_EQ(v.size() + x.size(), 2u * kNq);
}

TEST(ModelNoAllocation, TermsAndSolversAllocateNothing) {
  const Robot robot = Robot::table2();
  VectorQ q, qd, tau = VectorQ::Zero();
  q << 0.1, 1.1, 0.05, 0.3, -0.6, 0.2, -0.2, -0.3, 0.4;
  qd << 0.8, -0.1, 0.2, 1.0, -2.0, 0.5, -1.0, 1.5, -0.3;
  tau.tail<6>() << 10.0, -20.0, 5.0, -8.0, 12.0, -3.0;
  const std::array<Contacts, 4> sets = {Contacts{false, false}, Contacts{true, false},
                                        Contacts{false, true}, Contacts{true, true}};
  Data data;
  VectorQ qdd_flight;
  std::array<ContactDynamics, 4> contact;
  std::array<SingleSupportWrench, kNlegs> inverse;

  const long allocations = allocations_in([&] {
    compute_terms(robot, q, qd, data);
    qdd_flight = forward_dynamics_flight(data, tau);
    for (int s = 0; s < 4; ++s) contact[s] = forward_dynamics_contact(data, tau, sets[s]);
    for (int leg = 0; leg < kNlegs; ++leg)
      inverse[leg] = inverse_dynamics_single(data, leg, contact[1 + leg].qdd);
  });
  EXPECT_EQ(allocations, 0);

  // The calls did their work: flight is the empty contact set, and inverse dynamics of each
  // single-support q̈ returns its torques.
  EXPECT_EQ(contact[0].qdd, qdd_flight);
  for (int leg = 0; leg < kNlegs; ++leg)
    EXPECT_LT((inverse[leg].tau_m - tau.tail<6>()).cwiseAbs().maxCoeff(), 1e-9);
}

}  // namespace
}  // namespace biped9::model
