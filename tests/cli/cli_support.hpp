// What the CLI tests share: the biped9 executable under test, and a bad-input case.
#pragma once

#include <string>

namespace biped9::test {

inline const std::string kExe = BIPED9_EXE;

// One bad invocation: its test name, the arguments, a part of the one error line.
struct BadArgs {
  const char* name;
  const char* args;
  const char* message;
};

}  // namespace biped9::test
