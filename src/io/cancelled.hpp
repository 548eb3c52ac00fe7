// The exception a long run throws once it is cancelled (Ctrl-C or SIGTERM, cli/interrupt.hpp),
// having removed what it wrote; the CLI's exit status 130. In namespace biped9, like InputError:
// every layer that writes throws it.
#pragma once

#include <atomic>
#include <stdexcept>
#include <string>

namespace biped9 {

// what(): what was left, where something was ("the CSV on stdout ends early"); else "".
struct Cancelled : std::runtime_error {
  explicit Cancelled(const std::string& left = "") : std::runtime_error(left) {}
};

// Throws Cancelled when CANCEL is given and set.
inline void stop_if_cancelled(const std::atomic<bool>* cancel) {
  if (cancel && cancel->load()) throw Cancelled();
}

}  // namespace biped9
