// The exception a long run throws once it is cancelled (Ctrl-C or SIGTERM, cli/interrupt.hpp),
// having removed what it wrote; the CLI's exit status 130. In namespace biped9, like InputError:
// every layer that writes throws it.
#pragma once

#include <atomic>
#include <stdexcept>

namespace biped9 {

struct Cancelled : std::runtime_error {
  Cancelled() : std::runtime_error("cancelled") {}
};

// Throws Cancelled when CANCEL is given and set.
inline void stop_if_cancelled(const std::atomic<bool>* cancel) {
  if (cancel && cancel->load()) throw Cancelled();
}

}  // namespace biped9
