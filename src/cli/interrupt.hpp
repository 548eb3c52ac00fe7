// Ctrl-C and SIGTERM as a flag that a long command polls (report, sweep, merge, render): while
// an Interrupt lives, the signals set interrupted() instead of ending the process; its destructor
// puts the previous handlers back.
#pragma once

#include <atomic>
#include <exception>
#include <iostream>
#include <string>

#include "io/cancelled.hpp"
#include "io/input_error.hpp"

namespace biped9::cli {

class Interrupt {
 public:
  Interrupt();
  ~Interrupt();
  Interrupt(const Interrupt&) = delete;
  Interrupt& operator=(const Interrupt&) = delete;
  const std::atomic<bool>* flag() const;

 private:
  void (*previous_int_)(int);
  void (*previous_term_)(int);
};

// Runs RUN (which returns the exit status): an interruption (Cancelled) gives 130 and an
// environment failure 3, each with one line on stderr naming COMMAND and saying that nothing was
// written (or, for an interruption, what was left); bad input (InputError) is thrown on.
template <class Run>
int guarded(const char* command, Run&& run) {
  try {
    return run();
  } catch (const InputError&) {
    throw;
  } catch (const Cancelled& e) {
    const std::string left = e.what();
    std::cerr << "biped9: " << command << ": interrupted; "
              << (left.empty() ? "nothing written" : left) << "\n";
    return 130;
  } catch (const std::exception& e) {
    std::cerr << "biped9: " << command << ": " << e.what() << "; nothing written\n";
    return 3;
  }
}

}  // namespace biped9::cli
