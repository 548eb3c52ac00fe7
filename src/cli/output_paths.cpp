#include "cli/output_paths.hpp"

#include <algorithm>
#include <filesystem>

#include "io/input_error.hpp"
#include "sim/scenario.hpp"

namespace biped9::cli {
namespace {

namespace fs = std::filesystem;

// The file a path ends at: absolute, its links followed (a dangling one too: writing through it
// creates its target), then canonical as far as it exists and normalised.
fs::path resolved(const std::string& path) {
  std::error_code ec;
  fs::path p = fs::absolute(path, ec);
  if (ec) return fs::path(path).lexically_normal();
  for (int hops = 0; hops < 40 && fs::is_symlink(fs::symlink_status(p, ec)); ++hops) {
    const fs::path target = fs::read_symlink(p, ec);
    if (ec) break;
    p = target.is_absolute() ? target : p.parent_path() / target;
  }
  const fs::path canonical = fs::weakly_canonical(p, ec);
  return ec ? p.lexically_normal() : canonical;
}

// The same file: the same resolved path, or the same inode (a hard link).
bool same_file(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  return a == b || fs::equivalent(a, b, ec);
}

}  // namespace

void check_output_paths(const std::vector<PathOption>& outputs,
                        const std::vector<PathOption>& inputs) {
  std::vector<fs::path> written;
  for (const PathOption& o : outputs) written.push_back(resolved(o.path));
  for (std::size_t i = 0; i < outputs.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (same_file(written[i], written[j]))
        throw InputError(outputs[j].option + " and " + outputs[i].option + ": both name " +
                         written[i].string() + " (" + outputs[j].path + ", " + outputs[i].path +
                         "); give each output its own file");
  for (const PathOption& in : inputs) {
    const fs::path read = resolved(in.path);
    for (std::size_t i = 0; i < outputs.size(); ++i)
      if (same_file(written[i], read))
        throw InputError(outputs[i].option + ": names " + outputs[i].path + ", which " + in.option +
                         " reads (" + read.string() +
                         "): the output would overwrite an input; give it another name");
  }
}

void add_scenario_input(std::vector<PathOption>& inputs, const std::string& value,
                        const std::vector<std::string>& own) {
  const auto& builtins = sim::builtin_scenarios();
  if (std::find(builtins.begin(), builtins.end(), value) == builtins.end() &&
      std::find(own.begin(), own.end(), value) == own.end())
    inputs.push_back({"--scenario", value});
}

}  // namespace biped9::cli
