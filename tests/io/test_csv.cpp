// The CSV writer and reader: numbers that read back to the same double, the file whole or not
// at all, and errors that name the file, the line and the column.
#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "io/csv.hpp"
#include "io/part_file.hpp"
#include "support/input_error_of.hpp"
#include "support/temp_dir.hpp"

namespace biped9 {
namespace {

namespace fs = std::filesystem;

TEST(Csv, NumbersReadBackToTheSameDouble) {
  const std::vector<double> xs = {0.1,
                                  1.0 / 3.0,
                                  -2.5e-300,
                                  std::numeric_limits<double>::denorm_min(),
                                  std::numeric_limits<double>::max(),
                                  std::nextafter(1.0, 2.0),
                                  -0.0};
  std::string text = "x\n";
  for (double x : xs) {
    io::append_number(text, x);
    text += "\n";
  }
  const std::vector<double> back = io::CsvTable::parse(text, "n.csv").numbers("x");
  ASSERT_EQ(back.size(), xs.size());
  for (std::size_t i = 0; i < xs.size(); ++i) EXPECT_EQ(back[i], xs[i]) << i;
  EXPECT_FALSE(std::signbit(back.back()));  // −0 is written "0"
  EXPECT_EQ(text.substr(text.size() - 2), "0\n");
}

TEST(Csv, WriterCommitsTheWholeFileAndNothingWithoutCommit) {
  test::TempDir dir;
  const std::string path = (dir.path() / "r.csv").string();
  {
    io::CsvWriter w(path, {"t", "phase"});
    w.write_line("0,flight");
    EXPECT_FALSE(fs::exists(path));
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(io::part_path(path)));
  io::CsvWriter w(path, {"t", "phase"});
  w.write_line("0,flight");
  w.write_line("0.5,single");
  w.commit();
  const io::CsvTable t = io::CsvTable::read(path);
  EXPECT_EQ(t.columns(), (std::vector<std::string>{"t", "phase"}));
  EXPECT_EQ(t.numbers("t"), (std::vector<double>{0.0, 0.5}));
  EXPECT_EQ(t.text("phase"), (std::vector<std::string>{"flight", "single"}));
  EXPECT_FALSE(fs::exists(io::part_path(path)));
}

TEST(Csv, ReadsGzippedAsPlain) {
  test::TempDir dir;
  const std::string text = "t,x\n0,1.5\n0.1,-2\n";
  const std::string plain = dir.file("a.csv", text);
  const std::string gz = (dir.path() / "a.csv.gz").string();
  gzFile out = gzopen(gz.c_str(), "wb");
  ASSERT_NE(out, nullptr);
  ASSERT_EQ(gzwrite(out, text.data(), unsigned(text.size())), int(text.size()));
  ASSERT_EQ(gzclose(out), Z_OK);
  EXPECT_EQ(io::CsvTable::read(gz).numbers("x"), io::CsvTable::read(plain).numbers("x"));
  EXPECT_EQ(io::CsvTable::read(gz).numbers("x"), (std::vector<double>{1.5, -2.0}));
}

TEST(Csv, LineNumbersCountTheBomBlankLinesAndCrLf) {
  const std::string text = "\xEF\xBB\xBFt,x\r\n\r\n0,1\r\n0.1,oops\r\n";
  const io::CsvTable t = io::CsvTable::parse(text, "b.csv");
  EXPECT_EQ(t.columns(), (std::vector<std::string>{"t", "x"}));
  EXPECT_EQ(t.rows(), 2u);
  EXPECT_EQ(test::input_error_of([&] { t.numbers("x"); }),
            "b.csv: line 4: column 'x': 'oops' is not a finite number");
}

TEST(Csv, MalformedFilesAreRefusedByLine) {
  const auto parse = [](const std::string& text) {
    return test::input_error_of([&] { io::CsvTable::parse(text, "m.csv"); });
  };
  EXPECT_EQ(parse(""), "m.csv: is empty");
  EXPECT_EQ(parse("\xEF\xBB\xBF"), "m.csv: is empty");
  EXPECT_EQ(parse("t,x\n"), "m.csv: has no rows, only the header");
  EXPECT_EQ(parse("t,x\n0,1\n1\n"), "m.csv: line 3: 1 cells, the header has 2");
  EXPECT_EQ(parse("t,t\n0,1\n"), "m.csv: line 1: duplicate column 't'");
  EXPECT_EQ(parse("t,,x\n0,1,2\n"), "m.csv: line 1: empty column name");
}

TEST(Csv, ColumnsAreCheckedByName) {
  const io::CsvTable t = io::CsvTable::parse("t,x\n0,1\n0.2,nan\n0.1,inf\n", "c.csv");
  EXPECT_TRUE(t.has("x"));
  EXPECT_FALSE(t.has("y"));
  EXPECT_EQ(test::input_error_of([&] { t.numbers("y"); }), "c.csv: column 'y': not in the header");
  EXPECT_EQ(test::input_error_of([&] { t.numbers("x"); }),
            "c.csv: line 3: column 'x': 'nan' is not a finite number");
  EXPECT_EQ(test::input_error_of([&] { t.increasing("t"); }),
            "c.csv: line 4: column 't': 0.1 is not greater than 0.2 on line 3 (rows out of order)");
}

TEST(Csv, UnreadableFilesNameTheFile) {
  test::TempDir dir;
  const std::string none = (dir.path() / "none.csv").string();
  EXPECT_EQ(test::input_error_of([&] { io::CsvTable::read(none); }), none + ": cannot be read");
  EXPECT_EQ(test::input_error_of([&] { io::CsvTable::read(dir.path().string()); }),
            dir.path().string() + ": is a folder, not a file");
  const std::string blocked = (dir.path() / "none" / "w.csv").string();
  EXPECT_EQ(test::input_error_of([&] { io::CsvWriter(blocked, {"t"}); }),
            blocked + ": cannot be written (No such file or directory)");
}

}  // namespace
}  // namespace biped9
