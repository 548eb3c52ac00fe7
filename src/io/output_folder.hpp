// An output folder, replaced whole or not at all, and only where nothing of the user's is lost.
//
// The rule, the same for every command that writes a folder (report, sweep, merge, sweep --variant,
// render): DIR may be replaced only when it does not exist, is empty, or is an output of the same
// kind that holds nothing but what biped9 wrote there: its mark (the file kMarkFile: the kind on
// the first line, then the path of every file and folder the output put there) names the kind and
// lists every entry below DIR. And never when it holds one of the command's inputs or the
// working folder. Otherwise the constructor throws InputError naming the option and the first
// entry in the way ("--out: src holds notes.txt, which biped9 did not write, …").
//
// The output is built in a temporary folder beside DIR (".NAME.tmp-XXXXXX", mkdtemp); commit()
// writes its mark and puts it at DIR: a rename where DIR is absent, else an atomic
// exchange of the two (renameat2 RENAME_EXCHANGE), after which the previous output, now under
// the temporary name, is removed. Commits into one parent folder are serialised by a lock on
// that folder (flock), and the rule is checked again under it, so two commands ending at once
// each put a whole output in place (the later one stays) and leave nothing behind. Until
// commit() nothing at DIR changes; a destroyed, uncommitted OutputFolder removes its temporary
// folder.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace biped9::io {

enum class OutputKind { report, sweep, variant, frames };

// The file that marks a folder as biped9's output of a kind: output_kind_name(kind), then the
// folder's entries, a line each.
inline constexpr const char* kMarkFile = ".biped9-output";
const char* output_kind_name(OutputKind kind);

class OutputFolder {
 public:
  // OPTION names the folder in messages ("out" for --out). INPUTS are the files and folders the
  // command reads (built-in names that are no file are skipped).
  OutputFolder(const std::filesystem::path& dir, OutputKind kind, std::string option,
               const std::vector<std::filesystem::path>& inputs);
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  const std::filesystem::path& dir() const { return dir_; }
  const std::filesystem::path& temp() const { return temp_; }  // build the output here
  // Puts the temporary folder at DIR. Throws std::runtime_error when DIR changed meanwhile so
  // that the rule no longer allows replacing it, or a rename fails; DIR is then as it was.
  void commit();

 private:
  // Throws (InputError at the start, std::runtime_error at the commit) when DIR may not be
  // replaced; false when DIR does not exist.
  bool check_replaceable(bool at_commit) const;
  void remove_created_parents() noexcept;
  void write_mark() const;  // TEMP's mark: the kind and TEMP's entries

  std::filesystem::path dir_, temp_;
  std::vector<std::filesystem::path> created_;  // DIR's parents this made, deepest first
  OutputKind kind_;
  std::string option_;
  struct Input {
    std::filesystem::path given, canonical;
  };
  std::vector<Input> inputs_;
  bool committed_ = false;
};

}  // namespace biped9::io
