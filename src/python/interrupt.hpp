// Long work (a simulation, a sweep) without the GIL, stopped by Ctrl-C: the work polls
// Python's signal handlers now and then through a SignalPoll (the simulator's progress callback,
// about every 0.1 s of simulated time; the sweep's, after each row), and one that raises
// (SIGINT: KeyboardInterrupt) sets the cancel flag that the work stops at (Cancelled); the
// handler's exception is then raised in Python, whether or not the work had finished.
#pragma once

#include <atomic>
#include <optional>
#include <utility>

#include <pybind11/pybind11.h>

#include "io/cancelled.hpp"

namespace biped9::python {

class SignalPoll {
 public:
  // Called by the work, on the thread that called run_without_gil, without the GIL.
  void operator()() {
    const pybind11::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) cancel_ = true;
  }
  const std::atomic<bool>* flag() const { return &cancel_; }
  bool cancelled() const { return cancel_; }

 private:
  std::atomic<bool> cancel_ = false;
};

// WORK() with the GIL released; the exception of a signal handler that POLL ran instead of its
// result.
template <class Work>
auto run_without_gil(const SignalPoll& poll, Work&& work) {
  std::optional<decltype(work())> result;
  {
    const pybind11::gil_scoped_release no_gil;
    try {
      result.emplace(work());
    } catch (const Cancelled&) {
    }
  }
  if (poll.cancelled()) throw pybind11::error_already_set();
  return std::move(*result);
}

}  // namespace biped9::python
