// A file is written under a temporary name beside it (PATH.part) and renamed into place once
// whole, so a run that fails leaves no half-written file; the rename is atomic within a folder.
// A symbolic link is followed: the file it ends at is written (TARGET.part, renamed to TARGET)
// and the link stays. What renaming would destroy instead of write (a device such as /dev/null,
// a pipe, a socket, /dev/stdout) is written to directly, and its part is itself.
// Every error is InputError("PATH: cannot be written (reason)"), PATH the file asked for.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace biped9::io {

// The temporary name PATH is written under (PATH itself for a device or a pipe).
std::string part_path(const std::string& path);

// Writes BYTES to part_path(PATH); on failure removes what it wrote and throws.
void write_part(const std::string& path, std::string_view bytes);
void write_part(const std::string& path, const std::vector<std::uint8_t>& bytes);

// Renames part_path(PATH) to PATH; on failure removes the part and throws.
void commit_part(const std::string& path);

// Removes part_path(PATH) if it is a file (best effort, never throws).
void discard_part(const std::string& path) noexcept;

// write_part, then commit_part.
void write_file(const std::string& path, std::string_view bytes);
void write_file(const std::string& path, const std::vector<std::uint8_t>& bytes);

// Throws InputError("PATH: cannot be written (REASON)").
[[noreturn]] void fail_write(const std::string& path, const std::string& reason);

}  // namespace biped9::io
