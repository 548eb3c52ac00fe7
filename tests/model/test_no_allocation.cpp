// The model's hot path allocates nothing: compute_terms and the solvers, for every contact set.
// This binary counts every heap allocation made while a counter is armed: it replaces the
// global operator new and interposes the C allocator's malloc, calloc and realloc (Eigen's
// aligned_malloc calls std::malloc, not operator new), forwarding to glibc's implementation.
// Under AddressSanitizer (the asan preset), which owns malloc and operator new, it counts with
// the sanitizer allocator's malloc hook instead, which sees both routes as well.
#include <gtest/gtest.h>

#include <cstdlib>
#include <new>
#include <vector>

#include <Eigen/Core>

#include "model/dynamics.hpp"
#include "model/terms.hpp"

#if defined(__SANITIZE_ADDRESS__)
extern "C" int __sanitizer_install_malloc_and_free_hooks(
    void (*malloc_hook)(const volatile void* ptr, std::size_t size),
    void (*free_hook)(const volatile void* ptr));
#else
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* ptr, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
}
#endif

namespace {

// Volatile: the compiler assumes malloc touches no global, and would otherwise move or drop
// the stores around a call to the sanitizer's malloc.
volatile bool g_armed = false;
volatile long g_allocations = 0;

void note_allocation() {
  if (g_armed) g_allocations = g_allocations + 1;
}

}  // namespace

#if defined(__SANITIZE_ADDRESS__)
// The runtime installs the pair only with both hooks given; frees are not counted.
[[maybe_unused]] const int g_hook_installed = __sanitizer_install_malloc_and_free_hooks(
    [](const volatile void*, std::size_t) { note_allocation(); }, [](const volatile void*) {});
#else
namespace {
void* checked(void* ptr) {
  if (ptr == nullptr) throw std::bad_alloc();
  return ptr;
}
}  // namespace

extern "C" void* malloc(std::size_t size) noexcept {
  note_allocation();
  return __libc_malloc(size);
}

extern "C" void* calloc(std::size_t count, std::size_t size) noexcept {
  note_allocation();
  return __libc_calloc(count, size);
}

extern "C" void* realloc(void* ptr, std::size_t size) noexcept {
  note_allocation();
  return __libc_realloc(ptr, size);
}

void* operator new(std::size_t size) {
  note_allocation();
  return checked(__libc_malloc(size == 0 ? 1 : size));
}

void* operator new(std::size_t size, std::align_val_t alignment) {
  note_allocation();
  return checked(__libc_memalign(static_cast<std::size_t>(alignment), size == 0 ? 1 : size));
}

void operator delete(void* ptr) noexcept {
  std::free(ptr);
}
void operator delete(void* ptr, std::size_t) noexcept {
  std::free(ptr);
}
void operator delete(void* ptr, std::align_val_t) noexcept {
  std::free(ptr);
}
void operator delete(void* ptr, std::size_t, std::align_val_t) noexcept {
  std::free(ptr);
}
#endif

namespace biped9::model {
namespace {

// Heap allocations made by f().
template <class F>
long allocations_in(F&& f) {
  g_allocations = 0;
  g_armed = true;
  f();
  g_armed = false;
  return g_allocations;
}

// The counter sees both routes to the heap, so a zero below means something.
TEST(NoAllocation, CounterSeesOperatorNewAndEigenHeapObjects) {
  std::vector<double> v;
  EXPECT_EQ(allocations_in([&] { v.resize(kNq); }), 1);
  Eigen::VectorXd x;
  EXPECT_EQ(allocations_in([&] { x.resize(kNq); }), 1);
  EXPECT_EQ(v.size() + x.size(), 2u * kNq);
}

TEST(NoAllocation, TermsAndSolversAllocateNothing) {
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
