#include "cli/output_paths.hpp"

#include <filesystem>

#include "io/input_error.hpp"

namespace biped9::cli {
namespace {

namespace fs = std::filesystem;

// A or B, as files to be written: a regular file or none yet (devices and pipes never collide).
bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  for (const std::string& p : {a, b})
    if (fs::exists(p, ec) && !fs::is_regular_file(p, ec) && !fs::is_directory(p, ec)) return false;
  if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
  return fs::weakly_canonical(a, ec) == fs::weakly_canonical(b, ec);
}

}  // namespace

void check_outputs(const std::vector<PathOption>& inputs, const std::vector<PathOption>& outputs) {
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const PathOption& out = outputs[i];
    if (out.path.empty()) continue;
    for (const PathOption& in : inputs)
      if (!in.path.empty() && same_file(out.path, in.path))
        throw InputError("--" + out.option + ": " + out.path + " is the file --" + in.option +
                         " reads, which writing it would destroy: give another file");
    for (std::size_t j = 0; j < i; ++j)
      if (!outputs[j].path.empty() && same_file(out.path, outputs[j].path))
        throw InputError("--" + out.option + ": " + out.path + " is also --" + outputs[j].option +
                         "'s file: give each output its own");
  }
}

}  // namespace biped9::cli
