// The report's folder, replaced whole or not at all: the report is built in a temporary folder
// beside DIR (".NAME.tmp-PID" in DIR's parent) and renamed into place by commit(); a previous
// report at DIR is renamed aside (".NAME.old-PID"), the new one renamed in, then the old one
// deleted. Until commit() nothing at DIR changes; a destroyed, uncommitted ReportDir removes
// its temporary folder.
#pragma once

#include <filesystem>

namespace biped9::report {

class ReportDir {
 public:
  // Throws InputError naming DIR or its parent when DIR names no folder ("", ".", ".."),
  // exists and is not a folder, or its parent cannot be created or written.
  explicit ReportDir(const std::filesystem::path& dir);
  ~ReportDir();
  ReportDir(const ReportDir&) = delete;
  ReportDir& operator=(const ReportDir&) = delete;

  const std::filesystem::path& dir() const { return dir_; }
  const std::filesystem::path& temp() const { return temp_; }  // build the report here
  // Moves the temporary folder to DIR (replacing a previous report); throws InputError when a
  // rename fails, leaving the previous report in place.
  void commit();

 private:
  std::filesystem::path dir_, temp_, old_;
  bool committed_ = false;
};

}  // namespace biped9::report
