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

}  // namespace biped9::test
