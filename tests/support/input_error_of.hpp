// The message of the InputError that CALL throws, or "(no error)".
#pragma once

#include <string>

#include "io/input_error.hpp"

namespace biped9::test {

template <class Call>
std::string input_error_of(const Call& call) {
  try {
    call();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace biped9::test
