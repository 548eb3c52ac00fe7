#include "io/part_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>

#include "io/input_error.hpp"

namespace biped9::io {

namespace fs = std::filesystem;

namespace {

std::string_view chars_of(const std::vector<std::uint8_t>& bytes) {
  return {reinterpret_cast<const char*>(bytes.data()), bytes.size()};
}

// Where PATH's bytes go: the file at the end of its chain of symbolic links (PATH itself if it is
// none), so that a link stays a link; or, `direct`, PATH as it is when that file cannot be
// replaced by renaming a file over it: a device, a pipe or a socket (/dev/null, a FIFO), or a
// descriptor behind /proc (/dev/stdout → /proc/self/fd/1).
struct Target {
  fs::path path;
  bool direct;
};

Target target_of(const std::string& path) {
  std::error_code error;
  fs::path p = path;
  for (int hop = 0; hop < 40 && fs::is_symlink(p, error); ++hop) {
    fs::path next = fs::read_symlink(p, error);
    if (error) break;
    if (next.is_relative()) next = p.parent_path() / next;
    if (next.lexically_normal().string().starts_with("/proc/")) return {path, true};
    p = next;
  }
  const fs::file_status status = fs::status(p, error);
  if (fs::exists(status) && !fs::is_regular_file(status) && !fs::is_directory(status))
    return {path, true};
  return {p, false};
}

}  // namespace

std::string part_path(const std::string& path) {
  const Target target = target_of(path);
  return target.direct ? path : target.path.string() + ".part";
}

void fail_write(const std::string& path, const std::string& reason) {
  throw InputError(path + ": cannot be written (" + reason + ")");
}

void write_part(const std::string& path, std::string_view bytes) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(part_path(path).c_str(), "wb"),
                                                       std::fclose);
  if (!file) fail_write(path, std::strerror(errno));
  // fwrite and fclose both report a full disk; errno is the first failure's.
  const bool written = std::fwrite(bytes.data(), 1, bytes.size(), file.get()) == bytes.size();
  const int write_errno = errno;
  if (!written || std::fclose(file.release()) != 0) {
    const int error = written ? errno : write_errno;
    discard_part(path);
    fail_write(path, std::strerror(error));
  }
}

void write_part(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  write_part(path, chars_of(bytes));
}

void commit_part(const std::string& path) {
  const Target target = target_of(path);
  if (target.direct) return;  // written to as it is
  std::error_code error;
  fs::rename(target.path.string() + ".part", target.path, error);
  if (error) {
    discard_part(path);
    fail_write(path, error.message());
  }
}

void discard_part(const std::string& path) noexcept {
  std::error_code ignored;  // nothing more can be done about a failure here
  if (fs::is_regular_file(part_path(path), ignored)) fs::remove(part_path(path), ignored);
}

void write_file(const std::string& path, std::string_view bytes) {
  write_part(path, bytes);
  commit_part(path);
}

void write_file(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  write_file(path, chars_of(bytes));
}

}  // namespace biped9::io
