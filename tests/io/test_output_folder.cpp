// An output folder is replaced whole or not at all, and only when nothing of the user's is in it
// (output_folder.hpp): every folder a user can hand --out is tried, with its bytes compared
// before and after.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <thread>

#include "io/input_error.hpp"
#include "io/output_folder.hpp"
#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

namespace biped9::io {
namespace {

namespace fs = std::filesystem;

std::size_t entries(const fs::path& dir) {
  return static_cast<std::size_t>(
      std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

// Every file below DIR (relative path → bytes): what a refusal must leave as it was.
std::map<std::string, std::string> tree(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir))
    files[fs::relative(e.path(), dir).string()] =
        e.is_regular_file() ? test::slurp(e.path()) : std::string("(folder)");
  return files;
}

void put(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary) << text;
}

// An output of KIND at DIR holding NAME with TEXT, as a command writes it.
void write_output(const fs::path& dir, OutputKind kind, const std::string& name,
                  const std::string& text) {
  OutputFolder out(dir, kind, "out", {});
  put(out.temp() / name, text);
  out.commit();
}

TEST(OutputFolder, CommitReplacesAnOutputOfItsKind) {
  test::TempDir tmp;
  const fs::path out = tmp.path() / "r";
  write_output(out, OutputKind::report, "old.txt", "old");
  EXPECT_EQ(test::slurp(out / kMarkFile), "report\nold.txt\n");
  {
    OutputFolder dir(out / "", OutputKind::report, "out", {});  // "r/" names the same folder
    EXPECT_EQ(dir.temp().parent_path(), tmp.path());
    put(dir.temp() / "new.txt", "new");
    EXPECT_TRUE(fs::exists(out / "old.txt"));  // untouched until the commit
    dir.commit();
  }
  EXPECT_EQ(tree(out), (std::map<std::string, std::string>{{kMarkFile, "report\nnew.txt\n"},
                                                           {"new.txt", "new"}}));
  EXPECT_EQ(entries(tmp.path()), 1u);  // neither the temporary nor the old folder is left
}

TEST(OutputFolder, WithoutCommitNothingChangesAndTheParentsItMadeGo) {
  test::TempDir tmp;
  write_output(tmp.path() / "r", OutputKind::sweep, "old.txt", "old");
  const auto before = tree(tmp.path());
  {
    OutputFolder dir(tmp.path() / "r", OutputKind::sweep, "out", {});
    put(dir.temp() / "half.txt", "half");
  }
  {
    OutputFolder dir(tmp.path() / "a" / "b" / "r", OutputKind::sweep, "out", {});
    EXPECT_TRUE(fs::is_directory(tmp.path() / "a" / "b"));
  }
  EXPECT_EQ(tree(tmp.path()), before);
}

TEST(OutputFolder, RefusesWhatCannotBeAFolder) {
  test::TempDir tmp;
  const std::string file = tmp.file("f", "x");
  for (const fs::path& p : {fs::path(file), fs::path(file) / "sub", fs::path("."), fs::path(""),
                            fs::path(".."), tmp.path() / "x" / ".."})
    EXPECT_THROW(OutputFolder(p, OutputKind::report, "out", {}), InputError) << p;
  EXPECT_EQ(entries(tmp.path()), 1u);
}

// Every folder that holds something of the user's, each refused by name with nothing changed:
// files biped9 did not write (at any depth, hidden, a mark that is no kind's), another kind's
// output, one of the command's inputs, the working folder.
TEST(OutputFolder, RefusesEveryFolderHoldingWhatIsNotItsOwn) {
  struct Case {
    std::string what;
    std::function<void(const fs::path& out)> make;
    std::string message;
  };
  const std::vector<Case> cases = {
      {"a user's file", [](const fs::path& o) { put(o / "notes.txt", "mine"); }, "did not write"},
      {"a hidden file", [](const fs::path& o) { put(o / ".keep", ""); }, "did not write"},
      {"a nested file", [](const fs::path& o) { put(o / "a/b/c.txt", "deep"); }, "did not write"},
      {"a mark of no kind", [](const fs::path& o) { put(o / kMarkFile, "mine\n"); },
       "did not write"},
      {"another kind's output", [](const fs::path& o) { put(o / kMarkFile, "sweep\n"); },
       "holds biped9's sweep, not its report"},
      {"its input",
       [](const fs::path& o) {
         put(o / kMarkFile, "report\nin\nin/step.json\n");
         put(o / "in" / "step.json", "{}");
       },
       "step.json, which replacing"},
      {"a user's file beside biped9's",
       [](const fs::path& o) {
         put(o / kMarkFile, "report\nframes\nframes/f.png\n");
         put(o / "frames" / "f.png", "png");
         put(o / "frames" / "notes.txt", "mine");
       },
       "holds frames/notes.txt, which biped9 did not write"},
  };
  for (const Case& c : cases) {
    test::TempDir tmp;
    const fs::path out = tmp.path() / "src";
    fs::create_directory(out);
    c.make(out);
    const auto before = tree(tmp.path());
    try {
      OutputFolder(out, OutputKind::report, "out", {out / "in" / "step.json"});
      ADD_FAILURE() << c.what << ": not refused";
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_EQ(m.rfind("--out: " + out.string() + " ", 0), 0u) << c.what << ": " << m;
      EXPECT_NE(m.find(c.message), std::string::npos) << c.what << ": " << m;
    }
    EXPECT_EQ(tree(tmp.path()), before) << c.what;
  }
}

TEST(OutputFolder, RefusesTheFolderItStandsInHowEverItIsNamed) {
  test::TempDir tmp;
  const fs::path inner = tmp.path() / "inner";
  write_output(inner, OutputKind::report, "r.txt", "ours");  // even an output of its own
  const fs::path cwd = fs::current_path();
  fs::current_path(inner);
  for (const fs::path& p : {fs::path("../inner"), inner, fs::path("../inner/")})
    EXPECT_THROW(OutputFolder(p, OutputKind::report, "out", {}), InputError) << p;
  fs::current_path(cwd);
  EXPECT_EQ(test::slurp(inner / "r.txt"), "ours");
}

TEST(OutputFolder, AnEmptyFolderIsReplaced) {
  test::TempDir tmp;
  fs::create_directory(tmp.path() / "e");
  write_output(tmp.path() / "e", OutputKind::frames, "f.png", "png");
  EXPECT_EQ(test::slurp(tmp.path() / "e" / "f.png"), "png");
}

TEST(OutputFolder, ALinkToAnOutputReplacesWhatItNamesAndStays) {
  test::TempDir tmp;
  write_output(tmp.path() / "real", OutputKind::report, "old.txt", "old");
  fs::create_directory_symlink(tmp.path() / "real", tmp.path() / "link");
  write_output(tmp.path() / "link", OutputKind::report, "new.txt", "new");
  EXPECT_TRUE(fs::is_symlink(tmp.path() / "link"));
  EXPECT_EQ(test::slurp(tmp.path() / "real" / "new.txt"), "new");
  EXPECT_FALSE(fs::exists(tmp.path() / "real" / "old.txt"));
  EXPECT_EQ(entries(tmp.path()), 2u);
}

// A user's file put into the folder while the output was made: the commit refuses and leaves
// the folder as it is; the same folder at the start is refused.
TEST(OutputFolder, ACommitChecksTheRuleAgain) {
  test::TempDir tmp;
  const fs::path out = tmp.path() / "r";
  write_output(out, OutputKind::report, "old.txt", "old");
  {
    OutputFolder dir(out, OutputKind::report, "out", {});
    put(out / "mine.txt", "mine");
    EXPECT_THROW(dir.commit(), std::runtime_error);
  }
  EXPECT_THROW(OutputFolder(out, OutputKind::report, "out", {}), InputError);
  EXPECT_EQ(test::slurp(out / "mine.txt"), "mine");
  EXPECT_EQ(test::slurp(out / "old.txt"), "old");
  EXPECT_EQ(entries(tmp.path()), 1u);
}

// Outputs committed at once into one folder, the first of them into none: each commit succeeds,
// the folder ends as one whole output of them, nothing else is left beside it.
TEST(OutputFolder, ConcurrentCommitsEachPutAWholeOutput) {
  constexpr int kWriters = 8, kFiles = 20;
  test::TempDir tmp;
  const fs::path out = tmp.path() / "r";
  std::vector<std::unique_ptr<OutputFolder>> dirs;
  for (int w = 0; w < kWriters; ++w) {
    dirs.push_back(
        std::make_unique<OutputFolder>(out, OutputKind::report, "out", std::vector<fs::path>{}));
    for (int f = 0; f < kFiles; ++f)
      put(dirs.back()->temp() / std::to_string(f), std::to_string(w));
  }
  std::vector<std::thread> threads;
  std::atomic<int> failed = 0;
  for (auto& d : dirs)
    threads.emplace_back([&d, &failed] {
      try {
        d->commit();
      } catch (const std::exception&) {
        ++failed;
      }
    });
  for (std::thread& t : threads) t.join();
  dirs.clear();
  EXPECT_EQ(failed, 0);
  EXPECT_EQ(entries(tmp.path()), 1u);
  const auto files = tree(out);
  ASSERT_EQ(files.size(), std::size_t(kFiles + 1));
  for (int f = 1; f < kFiles; ++f) EXPECT_EQ(files.at(std::to_string(f)), files.at("0"));
}

}  // namespace
}  // namespace biped9::io
