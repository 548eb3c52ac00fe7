// `biped9 render` and `biped9 plot`: a good run writes the frames, the animated WebP (the same
// pixels as the frames) or the plot, and one line; bad input exits 2 with one line on stderr,
// nothing on stdout and no output file.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "cli_support.hpp"
#include "support/gait_csv.hpp"
#include "support/image_files.hpp"
#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

namespace biped9 {
namespace {

namespace fs = std::filesystem;
using test::run_command;

using test::kExe;

// A temporary directory holding walk.csv (0.3 s of a synthetic walk) and torso.csv (columns
// of the torso scenarios, no phase).
class CmdRender : public ::testing::Test {
 protected:
  void SetUp() override {
    test::write_gait_csv(csv_, test::synthetic_walk(0.3, 0.01));
    dir_.file("torso.csv", "t,x_k,e_p\n0,1,0\n0.5,2,-1e-12\n1,3,1e-9\n");
  }
  std::string path(const std::string& name) const { return (dir_.path() / name).string(); }
  std::vector<std::string> listing() const {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir_.path()))
      out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
  }

  test::TempDir dir_;
  std::string csv_ = path("walk.csv");
};

TEST_F(CmdRender, WritesOneFramePerSampleTime) {
  const auto r = run_command(kExe + " render --csv " + csv_ + " --out " + path("frames") +
                             " --width 160 --height 90 --fps 10 --ghost " + csv_);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(r.out, "wrote 4 frames (160x90) to " + path("frames") + "\n");
  for (int k = 0; k < 4; ++k) {
    const std::string png =
        test::slurp(fs::path(path("frames")) / ("frame_0000" + std::to_string(k) + ".png"));
    EXPECT_EQ(png.substr(0, 4), "\x89PNG") << k;
  }
  EXPECT_EQ(std::distance(fs::directory_iterator(path("frames")), fs::directory_iterator()), 4);
}

TEST_F(CmdRender, GhostFromSuffixedColumns) {
  // biped9 compare's layout: the model's q, then the ragdoll's with the suffix _b2d.
  std::string compare = "t,x,y,psi,q1,q2,q3,q4,q5,q6";
  for (const char* c : {"x", "y", "psi", "q1", "q2", "q3", "q4", "q5", "q6"})
    compare += std::string(",") + c + "_b2d";
  compare += "\n0,0,1.1,0,0,0,0,0,0,0,0.1,1.1,0,0.2,-0.2,0,-0.2,-0.1,0\n";
  const auto r = run_command(kExe + " render --csv " + csv_ + " --out " + path("frames") +
                             " --width 160 --height 90 --ghost " + dir_.file("cmp.csv", compare) +
                             " --ghost-suffix _b2d");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "wrote 10 frames (160x90) to " + path("frames") + "\n");
}

TEST_F(CmdRender, WritesOneAnimatedWebpOfThePngFrames) {
  const std::string args = " --width 160 --height 90 --fps 30 --ghost " + csv_;
  const auto png = run_command(kExe + " render --csv " + csv_ + " --out " + path("frames") + args);
  ASSERT_EQ(png.status, 0) << png.err;
  const auto r = run_command(kExe + " render --csv " + csv_ + " --format webp --out " +
                             path("walk.webp") + args);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(r.out, "wrote 10 frames (160x90) to " + path("walk.webp") + "\n");
  EXPECT_EQ(listing(), (std::vector<std::string>{"frames", "torso.csv", "walk.csv", "walk.webp"}));

  const test::WebpAnimation webp = test::read_webp(test::slurp(path("walk.webp")));
  ASSERT_TRUE(webp.ok);
  EXPECT_EQ(webp.width, 160);
  EXPECT_EQ(webp.height, 90);
  EXPECT_EQ(webp.loop_count, 0u);
  ASSERT_EQ(webp.frame_count, 10u);
  ASSERT_EQ(webp.frames.size(), 10u);
  for (int k = 0; k < 10; ++k) {
    const render::Image frame =
        test::read_png(path("frames") + "/frame_0000" + std::to_string(k) + ".png");
    ASSERT_EQ(frame.width, 160) << k;
    EXPECT_TRUE(webp.frames[k] == test::opaque_rgba(frame)) << "frame " << k;
  }
  // 1000 / 30 ms a frame, the accumulated time rounded: 33, 34, 33, 33, 34, 33, … ms.
  EXPECT_EQ(webp.end_ms, (std::vector<int>{33, 67, 100, 133, 167, 200, 233, 267, 300, 333}));

  const auto again = run_command(kExe + " render --csv " + csv_ + " --format webp --out " +
                                 path("again.WEBP") + args);
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(test::slurp(path("again.WEBP")), test::slurp(path("walk.webp")));
}

TEST_F(CmdRender, PlotsColumnsOnLinearAndLogAxes) {
  for (const std::string& args : {" --csv " + csv_ + " --columns q1,q2,q3 --title Joints",
                                  " --csv " + csv_ + " --columns fy1,t --log --x x",
                                  " --csv " + path("torso.csv") + " --columns x_k,e_p"}) {
    const auto r = run_command(kExe + " plot" + args + " --out " + path("plot.png") +
                               " --width 400 --height 300");
    ASSERT_EQ(r.status, 0) << args << ": " << r.err;
    EXPECT_EQ(r.out, "wrote " + path("plot.png") + "\n");
    EXPECT_EQ(test::slurp(path("plot.png")).substr(0, 4), "\x89PNG");
    fs::remove(path("plot.png"));
  }
}

TEST_F(CmdRender, ReadsACsvThatStartsWithAByteOrderMark) {
  const std::string bom = dir_.file("bom.csv", "\xEF\xBB\xBF" + test::slurp(csv_));
  for (const std::string& csv : {csv_, bom}) {
    const auto r =
        run_command(kExe + " plot --csv " + csv + " --columns q1 --title T --out " +
                    path(csv == bom ? "bom.png" : "plain.png") + " --width 200 --height 100");
    ASSERT_EQ(r.status, 0) << r.err;
  }
  EXPECT_EQ(test::slurp(path("bom.png")), test::slurp(path("plain.png")));
  const auto r = run_command(kExe + " render --csv " + bom + " --out " + path("frames") +
                             " --width 160 --height 90 --fps 10");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "wrote 4 frames (160x90) to " + path("frames") + "\n");
}

// The report's data/NAME.csv.gz as it is: the same plot as the plain file; a gzip stream cut
// short is refused naming the file.
TEST_F(CmdRender, ReadsAGzippedCsvAsThePlainOne) {
  const std::string plain = dir_.file("copy.csv", test::slurp(csv_)), gz = plain + ".gz";
  ASSERT_EQ(run_command("gzip -1 -k " + plain).status, 0);
  for (const std::string& csv : {csv_, gz}) {
    const auto r =
        run_command(kExe + " plot --csv " + csv + " --columns q1 --title T --out " +
                    path(csv == gz ? "gz.png" : "plain.png") + " --width 200 --height 100");
    ASSERT_EQ(r.status, 0) << r.err;
  }
  EXPECT_EQ(test::slurp(path("gz.png")), test::slurp(path("plain.png")));
  const std::string bytes = test::slurp(gz);
  const std::string cut = dir_.file("cut.csv.gz", bytes.substr(0, bytes.size() / 2));
  const auto r = run_command(kExe + " render --csv " + cut + " --out " + path("frames"));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "biped9: " + cut + ": cannot be read (unexpected end of file)\n");
  EXPECT_FALSE(fs::exists(path("frames")));
}

TEST_F(CmdRender, PlotAcceptsAnUpperCasePngExtension) {
  const auto r = run_command(kExe + " plot --csv " + csv_ + " --columns q1 --out " +
                             path("PLOT.PNG") + " --width 200 --height 100");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(test::slurp(path("PLOT.PNG")).substr(0, 4), "\x89PNG");
}

using test::BadArgs;  // args: CSV and OUT stand for walk.csv and the output

class CmdRenderBadInput : public CmdRender, public ::testing::WithParamInterface<BadArgs> {
 protected:
  std::string expand(std::string s) const {
    for (const auto& [key, value] : {std::pair<std::string, std::string>{"CSV", csv_},
                                     {"OUT", path("out")},
                                     {"BLOCKED", path("walk.csv") + "/sub"},
                                     {"TORSO", path("torso.csv")}})
      for (std::size_t at; (at = s.find(key)) != std::string::npos;)
        s.replace(at, key.size(), value);
    return s;
  }
};

TEST_P(CmdRenderBadInput, ExitsTwoWithOneLineAndWritesNothing) {
  const auto before = listing();
  const auto r = run_command(kExe + " " + expand(GetParam().args));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err.rfind("biped9: ", 0), 0u) << r.err;
  EXPECT_EQ(r.err.back(), '\n');
  EXPECT_NE(r.err.find(expand(GetParam().message)), std::string::npos) << r.err;
  EXPECT_EQ(listing(), before);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, CmdRenderBadInput,
    ::testing::Values(
        BadArgs{"RenderMissingCsv", "render --csv /nonexistent.csv --out OUT",
                "/nonexistent.csv: cannot be read"},
        BadArgs{"RenderZeroWidth", "render --csv CSV --out OUT --width 0",
                "--width: '0' is not a whole number from 1 to 8192"},
        BadArgs{"RenderNegativeHeight", "render --csv CSV --out OUT --height -5",
                "--height: '-5' is not a whole number"},
        BadArgs{"RenderFractionalWidth", "render --csv CSV --out OUT --width 12.5",
                "--width: '12.5' is not a whole number"},
        BadArgs{"RenderHugeWidth", "render --csv CSV --out OUT --width 100000",
                "--width: '100000' is not a whole number"},
        BadArgs{"RenderZeroFps", "render --csv CSV --out OUT --fps 0",
                "--fps: must be above 0 and at most 1000"},
        BadArgs{"RenderFpsNotANumber", "render --csv CSV --out OUT --fps fast",
                "--fps: 'fast' is not a number"},
        BadArgs{"RenderMissingGhost", "render --csv CSV --out OUT --ghost /nonexistent.csv",
                "/nonexistent.csv: cannot be read"},
        BadArgs{"RenderGhostWithoutSuffixedColumns",
                "render --csv CSV --out OUT --ghost CSV --ghost-suffix _b2d",
                "walk.csv: column 'x_b2d': not in the header"},
        BadArgs{"RenderNotATrajectory", "render --csv TORSO --out OUT",
                "torso.csv: column 'x': not in the header"},
        BadArgs{"RenderUnwritableOut", "render --csv CSV --out BLOCKED",
                "cannot create the directory"},
        BadArgs{"RenderBadRobot", "render --csv CSV --out OUT --robot /nonexistent.json",
                "/nonexistent.json: cannot be read"},
        BadArgs{"RenderMissingOut", "render --csv CSV", "the option '--out' is required"},
        BadArgs{"RenderUnknownFormat", "render --csv CSV --out OUT --format gif",
                "--format: 'gif' is neither png nor webp"},
        BadArgs{"RenderUpperCaseFormat", "render --csv CSV --out OUT.webp --format WEBP",
                "--format: 'WEBP' is neither png nor webp"},
        BadArgs{"RenderWebpOutNotWebp", "render --csv CSV --out OUT --format webp",
                "--out: 'OUT' does not end in .webp"},
        BadArgs{"RenderWebpOutPng", "render --csv CSV --out OUT.png --format webp",
                "--out: 'OUT.png' does not end in .webp"},
        BadArgs{"RenderWebpUnwritable", "render --csv CSV --out BLOCKED.webp --format webp",
                "BLOCKED.webp: cannot be written (Not a directory)"},
        BadArgs{"RenderWebpNoFolder", "render --csv CSV --out /nonexistent/a.webp --format webp",
                "/nonexistent/a.webp: cannot be written (No such file or directory)"},
        BadArgs{"RenderWebpBadFps", "render --csv CSV --out OUT.webp --format webp --fps 1001",
                "--fps: must be above 0 and at most 1000"},
        BadArgs{"PlotUnknownColumn", "plot --csv CSV --columns q1,nope --out OUT.png",
                "walk.csv: column 'nope': not in the header"},
        BadArgs{"PlotUnknownX", "plot --csv CSV --columns q1 --x nope --out OUT.png",
                "walk.csv: column 'nope': not in the header"},
        BadArgs{"PlotEmptyColumnName", "plot --csv CSV --columns q1,,q2 --out OUT.png",
                "--columns: 'q1,,q2' has an empty name"},
        BadArgs{"PlotLogOfNonPositive", "plot --csv CSV --columns fy1,n1 --log --out OUT.png",
                "--log: column 'n1' of CSV has no positive value"},
        BadArgs{"PlotMissingCsv", "plot --csv /nonexistent.csv --columns q1 --out OUT.png",
                "/nonexistent.csv: cannot be read"},
        BadArgs{"PlotZeroHeight", "plot --csv CSV --columns q1 --out OUT.png --height 0",
                "--height: '0' is not a whole number"},
        BadArgs{"PlotUnwritableOut", "plot --csv CSV --columns q1 --out BLOCKED.png",
                "BLOCKED.png: cannot be written (Not a directory)"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(CmdRenderHelp, DocumentsTheOptions) {
  const auto render = run_command(kExe + " render --help");
  EXPECT_EQ(render.status, 0);
  for (const char* option :
       {"--csv", "--out", "--width", "--height", "--fps", "--ghost", "--format", "png|webp"})
    EXPECT_NE(render.out.find(option), std::string::npos) << option;
  const auto plot = run_command(kExe + " plot --help");
  EXPECT_EQ(plot.status, 0);
  for (const char* option : {"--columns", "--title", "--log", "--x"})
    EXPECT_NE(plot.out.find(option), std::string::npos) << option;
}

}  // namespace
}  // namespace biped9
