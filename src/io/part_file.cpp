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

}  // namespace

std::string part_path(const std::string& path) {
  return path + ".part";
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
  std::error_code error;
  fs::rename(part_path(path), path, error);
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
