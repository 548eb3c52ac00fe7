#include "cli/interrupt.hpp"

#include <csignal>

namespace biped9::cli {
namespace {

std::atomic<bool> g_interrupted = false;

extern "C" void on_signal(int) {
  g_interrupted = true;
}

}  // namespace

Interrupt::Interrupt()
    : previous_int_(std::signal(SIGINT, on_signal)),
      previous_term_(std::signal(SIGTERM, on_signal)) {}

Interrupt::~Interrupt() {
  std::signal(SIGINT, previous_int_);
  std::signal(SIGTERM, previous_term_);
}

const std::atomic<bool>* Interrupt::flag() const {
  return &g_interrupted;
}

}  // namespace biped9::cli
