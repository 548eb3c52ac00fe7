// A command's outputs checked against its inputs and each other before anything is written:
// an output that is one of the inputs would destroy what the command reads, and two outputs
// that are one file would write it twice. "The same file" is the same path once links, "." and
// ".." are resolved, or the same inode (a hard link); devices and pipes (/dev/null, /dev/stdout)
// may be named by several options.
#pragma once

#include <string>
#include <vector>

namespace biped9::cli {

struct PathOption {
  std::string option;  // without the dashes: "csv"
  std::string path;    // "" when the option is not given
};

// Throws InputError naming the output's option and the other option it collides with.
void check_outputs(const std::vector<PathOption>& inputs, const std::vector<PathOption>& outputs);

}  // namespace biped9::cli
