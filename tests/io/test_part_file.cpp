// Files written under a temporary name and renamed: whole or not at all, errors naming the file.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <string>
#include <thread>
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

TEST(PartFile, ASymbolicLinkStaysAndItsFileIsWritten) {
  test::TempDir dir;
  const std::string target = dir.file("target.txt", "before");
  const std::string link = (dir.path() / "link.txt").string();
  fs::create_symlink("target.txt", link);
  io::write_file(link, "after");
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(test::slurp(target), "after");
  EXPECT_FALSE(fs::exists(io::part_path(link)));
  EXPECT_FALSE(fs::exists(target + ".part"));
}

TEST(PartFile, ADeviceIsWrittenToAndStaysADevice) {
  ASSERT_TRUE(fs::is_character_file("/dev/null"));
  EXPECT_EQ(io::part_path("/dev/null"), "/dev/null");
  io::write_file("/dev/null", "x");
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  EXPECT_FALSE(fs::exists("/dev/null.part"));
}

TEST(PartFile, AFullDeviceIsRefusedNamingItAndStaysADevice) {
  ASSERT_TRUE(fs::is_character_file("/dev/full"));
  EXPECT_EQ(test::input_error_of([] { io::write_file("/dev/full", "x"); }),
            "/dev/full: cannot be written (No space left on device)");
  EXPECT_TRUE(fs::is_character_file("/dev/full"));
  EXPECT_FALSE(fs::exists("/dev/full.part"));
}

TEST(PartFile, APipeIsWrittenThrough) {
  test::TempDir dir;
  const std::string fifo = (dir.path() / "pipe").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string read;
  std::thread reader([&] { read = test::slurp(fifo); });
  io::write_file(fifo, "through");
  reader.join();
  EXPECT_EQ(read, "through");
  EXPECT_TRUE(fs::is_fifo(fifo));
}

}  // namespace
}  // namespace biped9
