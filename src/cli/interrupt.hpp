// Ctrl-C and SIGTERM as a flag that a long command polls (report, sweep): while an Interrupt
// lives, the signals set interrupted() instead of ending the process; its destructor puts the
// previous handlers back.
#pragma once

#include <atomic>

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

}  // namespace biped9::cli
