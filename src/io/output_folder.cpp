#include "io/output_folder.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "io/input_error.hpp"

namespace biped9::io {

namespace fs = std::filesystem;

namespace {

// How often commit() looks again when DIR appears or vanishes between its look and its rename
// (another command committing the same folder without the lock: a file system without flock).
constexpr int kCommitAttempts = 8;

bool inside(const fs::path& folder, const fs::path& p) {
  return std::mismatch(folder.begin(), folder.end(), p.begin(), p.end()).first == folder.end();
}

// The entries below DIR (paths relative to it), sorted, links not followed, the mark left out.
std::vector<std::string> entries_below(const fs::path& dir) {
  std::vector<std::string> entries;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir))
    if (e.path().filename() != kMarkFile || e.path().parent_path() != dir)
      entries.push_back(fs::relative(e.path(), dir).generic_string());
  std::sort(entries.begin(), entries.end());
  return entries;
}

// DIR's mark: its kind (empty when there is none) and the entries it lists, sorted.
struct Mark {
  std::string kind;
  std::vector<std::string> entries;
};
Mark mark_of(const fs::path& dir) {
  Mark mark;
  std::ifstream in(dir / kMarkFile, std::ios::binary);
  std::getline(in, mark.kind);
  for (std::string line; std::getline(in, line);) mark.entries.push_back(line);
  std::sort(mark.entries.begin(), mark.entries.end());
  return mark;
}

// The first entry below DIR that its mark does not list, "" when none.
std::string unlisted_entry(const fs::path& dir, const Mark& mark) {
  for (const std::string& e : entries_below(dir))
    if (!std::binary_search(mark.entries.begin(), mark.entries.end(), e)) return e;
  return "";
}

// The folder's parent, locked (flock) while it lives: commits into one folder take turns.
class ParentLock {
 public:
  explicit ParentLock(const fs::path& parent)
      : fd_(::open(parent.c_str(), O_RDONLY | O_DIRECTORY)) {
    if (fd_ >= 0) ::flock(fd_, LOCK_EX);  // no lock where unsupported: the exchange still holds
  }
  ~ParentLock() {
    if (fd_ >= 0) ::close(fd_);
  }
  ParentLock(const ParentLock&) = delete;
  ParentLock& operator=(const ParentLock&) = delete;

 private:
  int fd_;
};

}  // namespace

const char* output_kind_name(OutputKind kind) {
  switch (kind) {
    case OutputKind::report:
      return "report";
    case OutputKind::sweep:
      return "sweep";
    case OutputKind::variant:
      return "variant";
    case OutputKind::frames:
      return "frames";
  }
  return "";
}

OutputFolder::OutputFolder(const fs::path& dir, OutputKind kind, std::string option,
                           const std::vector<fs::path>& inputs)
    : kind_(kind), option_(std::move(option)) {
  fs::path d = dir.lexically_normal();
  if (!d.empty() && d.filename().empty()) d = d.parent_path();  // "reports/x/" → "reports/x"
  const std::string name = d.filename().string();
  if (name.empty() || name == "." || name == "..")
    throw InputError("--" + option_ + ": '" + dir.string() + "' does not name a folder");
  std::error_code ec;
  if (fs::is_symlink(d, ec)) {  // the folder the link names is the one replaced
    d = fs::canonical(d, ec);
    if (ec) throw InputError("--" + option_ + ": " + dir.string() + " is a link to nothing");
  }
  dir_ = d;
  for (const fs::path& input : inputs)
    if (fs::exists(input, ec)) inputs_.push_back({input, fs::weakly_canonical(input, ec)});
  check_replaceable(false);

  const fs::path parent = d.has_parent_path() ? d.parent_path() : fs::path(".");
  for (fs::path p = parent; !p.empty() && !fs::exists(p, ec); p = p.parent_path())
    created_.push_back(p);
  fs::create_directories(parent, ec);
  if (ec || !fs::is_directory(parent))
    throw InputError("--" + option_ + ": " + parent.string() + ": cannot create the folder" +
                     (ec ? ": " + ec.message() : ""));
  std::string pattern = (parent / ("." + name + ".tmp-XXXXXX")).string();
  if (!::mkdtemp(pattern.data())) {
    const std::string reason = std::strerror(errno);
    remove_created_parents();
    throw InputError("--" + option_ + ": " + parent.string() +
                     ": cannot write in the folder: " + reason);
  }
  temp_ = pattern;
}

OutputFolder::~OutputFolder() {
  if (committed_) return;
  std::error_code ignored;  // best effort: nothing more can be done about a failure here
  fs::remove_all(temp_, ignored);
  remove_created_parents();
}

void OutputFolder::remove_created_parents() noexcept {
  std::error_code ignored;
  for (const fs::path& p : created_) fs::remove(p, ignored);  // deepest first; only if empty
}

bool OutputFolder::check_replaceable(bool at_commit) const {
  const auto fail = [&](const std::string& what) {
    if (at_commit)
      throw std::runtime_error(dir_.string() + " changed while the output was made: it " + what);
    throw InputError("--" + option_ + ": " + dir_.string() + " " + what);
  };
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(dir_, ec))) return false;
  if (!fs::is_directory(dir_, ec)) fail("exists and is not a folder");
  const fs::path folder = fs::canonical(dir_, ec);
  for (const Input& input : inputs_)
    if (inside(folder, input.canonical))
      fail("holds " + input.given.string() +
           ", which replacing the folder would delete: give another folder");
  if (inside(folder, fs::current_path(ec)))
    fail("holds the working folder, which replacing it would delete: give another folder");
  if (fs::is_empty(folder, ec)) return true;
  const Mark mark = mark_of(folder);
  if (mark.kind != output_kind_name(kind_)) {
    for (const OutputKind other : {OutputKind::report, OutputKind::sweep, OutputKind::frames})
      if (mark.kind == output_kind_name(other))
        fail("holds biped9's " + mark.kind + ", not its " + output_kind_name(kind_) +
             ": give another folder or remove it");
    fail("holds files that biped9 did not write (no " + std::string(kMarkFile) +
         "), which replacing it would delete: give another folder or remove it");
  }
  if (const std::string extra = unlisted_entry(folder, mark); !extra.empty())
    fail("holds " + extra + ", which biped9 did not write and replacing the folder would " +
         "delete: give another folder or move it out");
  return true;
}

void OutputFolder::write_mark() const {
  std::string text = std::string(output_kind_name(kind_)) + "\n";
  for (const std::string& e : entries_below(temp_)) text += e + "\n";
  std::ofstream mark(temp_ / kMarkFile, std::ios::binary);
  mark << text;
  if (!mark.flush())
    throw std::runtime_error(dir_.string() + "/" + kMarkFile + ": cannot be written");
}

void OutputFolder::commit() {
  write_mark();
  const fs::path parent = temp_.parent_path();
  bool replaced = false;
  {
    const ParentLock lock(parent);
    for (int attempt = 0; attempt < kCommitAttempts && !committed_; ++attempt) {
      const bool exists = check_replaceable(true);
      const int status =
          exists ? ::renameat2(AT_FDCWD, temp_.c_str(), AT_FDCWD, dir_.c_str(), RENAME_EXCHANGE)
                 : ::rename(temp_.c_str(), dir_.c_str());
      if (status == 0) {
        committed_ = true;
        replaced = exists;
      } else if (errno != EEXIST && errno != ENOTEMPTY && errno != ENOENT) {
        throw std::runtime_error(dir_.string() +
                                 ": cannot move the output into place: " + std::strerror(errno));
      }
    }
  }
  if (!committed_)
    throw std::runtime_error(dir_.string() +
                             ": cannot move the output into place: other commands keep "
                             "writing it");
  std::error_code ignored;
  if (replaced) fs::remove_all(temp_, ignored);  // the previous output, exchanged to here
}

}  // namespace biped9::io
