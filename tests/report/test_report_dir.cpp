// The report folder is replaced whole or not at all (report_dir.hpp).
#include <gtest/gtest.h>

#include <fstream>

#include "io/input_error.hpp"
#include "report/report_dir.hpp"
#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

namespace biped9::report {
namespace {

namespace fs = std::filesystem;

std::size_t entries(const fs::path& dir) {
  return static_cast<std::size_t>(
      std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

TEST(ReportDir, CommitReplacesThePreviousReport) {
  test::TempDir tmp;
  const fs::path out = tmp.path() / "r";
  fs::create_directory(out);
  tmp.file("r/old.txt", "old");
  {
    ReportDir dir(out / "");  // a trailing separator names the same folder
    EXPECT_EQ(dir.temp().parent_path(), tmp.path());
    std::ofstream(dir.temp() / "new.txt") << "new";
    EXPECT_TRUE(fs::exists(out / "old.txt"));  // untouched until the commit
    dir.commit();
  }
  EXPECT_FALSE(fs::exists(out / "old.txt"));
  EXPECT_EQ(test::slurp(out / "new.txt"), "new");
  EXPECT_EQ(entries(tmp.path()), 1u);  // neither the temporary nor the old folder is left
}

TEST(ReportDir, WithoutCommitNothingChanges) {
  test::TempDir tmp;
  tmp.file("old.txt", "old");
  const fs::path out = tmp.path() / "r";
  fs::create_directory(out);
  fs::copy_file(tmp.path() / "old.txt", out / "old.txt");
  {
    ReportDir dir(out);
    std::ofstream(dir.temp() / "half.txt") << "half";
  }
  EXPECT_EQ(entries(out), 1u);
  EXPECT_EQ(test::slurp(out / "old.txt"), "old");
  EXPECT_EQ(entries(tmp.path()), 2u);  // old.txt and r
}

TEST(ReportDir, RefusesWhatCannotBeAFolder) {
  test::TempDir tmp;
  const std::string file = tmp.file("f", "x");
  EXPECT_THROW(ReportDir{fs::path(file)}, InputError);          // a regular file
  EXPECT_THROW(ReportDir{fs::path(file) / "sub"}, InputError);  // under a regular file
  EXPECT_THROW(ReportDir{fs::path(".")}, InputError);
  EXPECT_THROW(ReportDir{fs::path("")}, InputError);
  EXPECT_EQ(entries(tmp.path()), 1u);
}

}  // namespace
}  // namespace biped9::report
