#include "report/report_dir.hpp"

#include <unistd.h>

#include "io/input_error.hpp"

namespace biped9::report {

namespace fs = std::filesystem;

ReportDir::ReportDir(const fs::path& dir) {
  fs::path d = dir.lexically_normal();
  if (!d.empty() && d.filename().empty()) d = d.parent_path();  // "reports/x/" → "reports/x"
  const std::string name = d.filename().string();
  if (name.empty() || name == "." || name == "..")
    throw InputError("'" + dir.string() + "': does not name a folder");
  std::error_code ec;
  if (fs::exists(d, ec) && !fs::is_directory(d, ec))
    throw InputError(dir.string() + ": exists and is not a folder");
  const fs::path parent = d.has_parent_path() ? d.parent_path() : fs::path(".");
  fs::create_directories(parent, ec);
  if (ec || !fs::is_directory(parent))
    throw InputError(parent.string() + ": cannot create the folder" +
                     (ec ? ": " + ec.message() : ""));
  const std::string pid = std::to_string(::getpid());
  dir_ = d;
  temp_ = parent / ("." + name + ".tmp-" + pid);
  old_ = parent / ("." + name + ".old-" + pid);
  fs::remove_all(temp_, ec);
  if (!fs::create_directory(temp_, ec) || ec)
    throw InputError(parent.string() + ": cannot write in the folder" +
                     (ec ? ": " + ec.message() : ""));
}

ReportDir::~ReportDir() {
  if (committed_) return;
  std::error_code ignored;  // best effort: nothing more can be done about a failure here
  fs::remove_all(temp_, ignored);
}

void ReportDir::commit() {
  std::error_code ec;
  const bool previous = fs::exists(dir_, ec);
  if (previous) {
    fs::rename(dir_, old_, ec);
    if (ec)
      throw InputError(dir_.string() + ": cannot move the previous report aside: " + ec.message());
  }
  fs::rename(temp_, dir_, ec);
  if (ec) {
    std::error_code ignored;
    if (previous) fs::rename(old_, dir_, ignored);
    throw InputError(dir_.string() + ": cannot move the report into place: " + ec.message());
  }
  committed_ = true;
  if (previous) fs::remove_all(old_, ec);
}

}  // namespace biped9::report
