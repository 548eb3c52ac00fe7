// Counting heap allocations, for the no-allocation tests. Include this header in exactly ONE
// translation unit of a test binary of its own: it replaces the global operator new and
// interposes the C allocator's malloc, calloc and realloc (Eigen's aligned_malloc calls
// std::malloc, not operator new), forwarding to glibc's implementation. Under AddressSanitizer
// (the asan preset), which owns malloc and operator new, it counts with the sanitizer
// allocator's malloc hook instead, which sees both routes as well.
#pragma once

#include <cstdlib>
#include <new>

// GCC says __SANITIZE_ADDRESS__, clang __has_feature(address_sanitizer).
#if defined(__SANITIZE_ADDRESS__)
#define BIPED9_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define BIPED9_ASAN 1
#endif
#endif

#if defined(BIPED9_ASAN)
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

#if defined(BIPED9_ASAN)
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

// The replaced new allocates with malloc, so free is its match; gcc, where it inlines a delete
// into a new-expression's cleanup, flags the free as mismatched.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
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
#pragma GCC diagnostic pop
#endif

namespace biped9::test {

// Heap allocations made by f().
template <class F>
long allocations_in(F&& f) {
  g_allocations = 0;
  g_armed = true;
  f();
  g_armed = false;
  return g_allocations;
}

}  // namespace biped9::test
