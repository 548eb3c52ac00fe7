// Outputs that would overwrite each other or an input. Two paths name the same file when they
// are equal once made absolute, their symbolic links resolved and their `.` and `..` parts
// removed (what a part file's rename ends at, io/part_file.hpp): `F`, `./F`, `d/../F` and a
// link to F are all F, and so is a hard link to F.
#pragma once

#include <string>
#include <vector>

namespace biped9::cli {

// An option and the path it gives ("--csv", "out.csv"); `option` may name another channel
// ("standard output (without --json)").
struct PathOption {
  std::string option;
  std::string path;
};

// Throws InputError, before anything is written, naming both options when two outputs name the
// same file ("--csv and --json: both name out.csv …"), or the output and the input when an
// output names a file the command reads ("--csv: names s.json, which --scenario reads …").
void check_output_paths(const std::vector<PathOption>& outputs,
                        const std::vector<PathOption>& inputs);

// The file --scenario VALUE reads appended to INPUTS: none for a built-in name (or one of the
// command's own names, `own`).
void add_scenario_input(std::vector<PathOption>& inputs, const std::string& value,
                        const std::vector<std::string>& own = {});

}  // namespace biped9::cli
