// The wall time of the report's stages (biped9 report --verbose), on std::chrono::steady_clock.
#pragma once

#include <chrono>

namespace biped9::report {

// Calls f(), adds the wall seconds it took to `into` (also when it throws) and returns its
// result.
template <class F>
decltype(auto) timed(double& into, F&& f) {
  struct Add {
    double& into;
    std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
    ~Add() {
      into += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
  } add{into};
  return f();
}

}  // namespace biped9::report
