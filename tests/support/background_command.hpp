// A command started in the background for the CLI tests that signal it midway (sweep, merge and
// render interrupted): its pid, its exit status, and a wait for a file it writes.
#pragma once

#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>

namespace biped9::test {

// COMMAND started as `sh -c 'exec COMMAND'` (its pid is the command's), its standard error in
// ERR.
inline pid_t start_command(const std::string& command, const std::filesystem::path& err) {
  const std::string line = "exec " + command + " >/dev/null 2>" + err.string();
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execl("/bin/sh", "sh", "-c", line.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  return pid;
}

inline int exit_status(pid_t pid) {
  int raw = 0;
  ::waitpid(pid, &raw, 0);
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

// Waits up to 60 s for FILE to exist.
inline bool appears(const std::filesystem::path& file) {
  for (int k = 0; k < 6000; ++k) {
    if (std::filesystem::exists(file)) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

// Waits up to 60 s for an entry of DIR whose name starts with PREFIX to hold INNER (a path
// relative to it; "" for the entry itself): a command's temporary output folder
// (".NAME.tmp-XXXXXX", io::OutputFolder) once it has written INNER there.
inline bool appears_in(const std::filesystem::path& dir, const std::string& prefix,
                       const std::filesystem::path& inner = "") {
  for (int k = 0; k < 6000; ++k) {
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(dir, ec))
      if (e.path().filename().string().rfind(prefix, 0) == 0 &&
          (inner.empty() || std::filesystem::exists(e.path() / inner, ec)))
        return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

}  // namespace biped9::test
