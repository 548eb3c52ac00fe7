// libFuzzer target: formats::mjcf_robot_text (the MJCF reader, tinyxml2) on arbitrary bytes. A
// robot or an InputError are the only acceptable answers; a robot read must be one the model
// can take (fuzz_robot.hpp).
#include <cstddef>
#include <cstdint>
#include <string>

#include "formats/mjcf_read.hpp"
#include "fuzz_robot.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  biped9::fuzz::expect_robot_or_input_error(
      [&] { return biped9::formats::mjcf_robot_text(text, "fuzz.xml"); });
  return 0;
}
