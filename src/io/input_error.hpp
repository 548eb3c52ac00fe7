// The error every loader and command-line parser throws for bad input: the message names the
// file and field (lower layers) or the option (the CLI only), and what is wrong. The CLI prints
// it on one line, exit status 2. In namespace biped9, not io: every layer throws and catches it.
#pragma once

#include <stdexcept>
#include <string>

namespace biped9 {

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace biped9
