// Files written under a temporary name and renamed: whole or not at all, errors naming the file.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "io/part_file.hpp"
#include "support/input_error_of.hpp"
#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

namespace biped9 {
namespace {

namespace fs = std::filesystem;

TEST(PartFile, WriteFileLeavesTheBytesAndNoPart) {
  test::TempDir dir;
  const std::string path = (dir.path() / "a.bin").string();
  const std::string bytes("x\0y\n", 4);
  io::write_file(path, bytes);
  EXPECT_EQ(test::slurp(path), bytes);
  EXPECT_FALSE(fs::exists(io::part_path(path)));
}

TEST(PartFile, TheFileAppearsOnlyAtCommit) {
  test::TempDir dir;
  const std::string path = dir.file("a.txt", "before");
  io::write_part(path, std::vector<std::uint8_t>{'a', 'f', 't', 'e', 'r'});
  EXPECT_EQ(test::slurp(path), "before");  // the previous file stays until the rename
  EXPECT_EQ(test::slurp(io::part_path(path)), "after");
  io::commit_part(path);
  EXPECT_EQ(test::slurp(path), "after");
  EXPECT_FALSE(fs::exists(io::part_path(path)));
}

TEST(PartFile, DiscardRemovesOnlyThePart) {
  test::TempDir dir;
  const std::string path = dir.file("a.txt", "kept");
  io::write_part(path, "dropped");
  io::discard_part(path);
  io::discard_part(path);  // nothing left: no error
  EXPECT_EQ(test::slurp(path), "kept");
  EXPECT_FALSE(fs::exists(io::part_path(path)));
}

TEST(PartFile, MissingFolderIsRefusedNamingTheFile) {
  test::TempDir dir;
  const std::string path = (dir.path() / "none" / "a.txt").string();
  EXPECT_EQ(test::input_error_of([&] { io::write_file(path, "x"); }),
            path + ": cannot be written (No such file or directory)");
  EXPECT_FALSE(fs::exists(dir.path() / "none"));
}

TEST(PartFile, RenameOntoAFolderFailsAndLeavesNoPart) {
  test::TempDir dir;
  const std::string path = (dir.path() / "sub").string();
  fs::create_directories(path);
  EXPECT_EQ(test::input_error_of([&] {
              io::write_file(path, "x");
            }).rfind(path + ": cannot be written (", 0),
            0u);
  EXPECT_TRUE(fs::is_directory(path));
  EXPECT_FALSE(fs::exists(io::part_path(path)));
}

}  // namespace
}  // namespace biped9
