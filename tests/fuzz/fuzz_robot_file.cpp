// libFuzzer target: sim::load_robot_text on arbitrary bytes. A robot or an InputError are the
// only acceptable answers; a loaded robot must satisfy what the loader promises (positive
// lengths, masses, inertias and gravity, com_fraction in [0, 1], finite torso centre:
// fuzz_robot.hpp).
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_robot.hpp"
#include "sim/robot_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  biped9::fuzz::expect_robot_or_input_error(
      [&] { return biped9::sim::load_robot_text(text, "fuzz.json"); });
  return 0;
}
