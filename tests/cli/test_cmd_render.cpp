// `biped9 render` and `biped9 plot`: a good run writes the frames, the animated WebP (the same
// pixels as the frames) or the plot at any size the options accept, and one line; bad input exits
// 2 with one line on stderr, nothing on stdout and no output file; an interrupted render exits
// 130 and leaves nothing of its own.
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <fstream>

#include "cli_support.hpp"
#include "support/background_command.hpp"
#include "support/gait_csv.hpp"
#include "support/image_files.hpp"
#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

namespace biped9 {
namespace {

namespace fs = std::filesystem;
using test::run_command;

using test::kExe;

// A temporary directory holding walk.csv (0.3 s of a synthetic walk), torso.csv (columns of
// the torso scenarios, no phase) and long.csv (a standing pose held from t = 0 to 10⁶ s).
class CmdRender : public ::testing::Test {
 protected:
  void SetUp() override {
    test::write_gait_csv(csv_, test::synthetic_walk(0.3, 0.01));
    dir_.file("torso.csv", "t,x_k,e_p\n0,1,0\n0.5,2,-1e-12\n1,3,1e-9\n");
    dir_.file("long.csv", std::string(kPose) + "0" + kStanding + "1e6" + kStanding);
  }
  static constexpr const char* kPose = "t,x,y,psi,q1,q2,q3,q4,q5,q6\n";
  static constexpr const char* kStanding = ",0,1.1,0,0,0,0,0,0,0\n";
  std::string path(const std::string& name) const { return (dir_.path() / name).string(); }
  std::vector<std::string> frame_files() const {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(path("frames")))
      out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
  }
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
  EXPECT_EQ(frame_files(),
            (std::vector<std::string>{".biped9-output", "frame_00000.png", "frame_00001.png",
                                      "frame_00002.png", "frame_00003.png"}));
}

// A folder of frames is replaced whole: fewer frames the second time leave no stale ones.
TEST_F(CmdRender, AFolderOfFramesIsReplacedWhole) {
  for (const char* fps : {"10", "5"}) {
    const auto r = run_command(kExe + " render --csv " + csv_ + " --out " + path("frames") +
                               " --width 32 --height 18 --fps " + fps);
    ASSERT_EQ(r.status, 0) << r.err;
  }
  EXPECT_EQ(frame_files(),
            (std::vector<std::string>{".biped9-output", "frame_00000.png", "frame_00001.png"}));
  EXPECT_EQ(listing(), (std::vector<std::string>{"frames", "long.csv", "torso.csv", "walk.csv"}));
}

// An --out ending in .webp chooses the format: the same bytes as with --format webp; asked for
// PNGs there, render refuses rather than make a folder of that name.
TEST_F(CmdRender, AWebpNameChoosesTheFormat) {
  const std::string args = " --csv " + csv_ + " --width 32 --height 18 --fps 10";
  ASSERT_EQ(run_command(kExe + " render" + args + " --out " + path("a.webp")).status, 0);
  ASSERT_EQ(run_command(kExe + " render" + args + " --format webp --out " + path("b.webp")).status,
            0);
  EXPECT_TRUE(fs::is_regular_file(path("a.webp")));
  EXPECT_EQ(test::slurp(path("a.webp")), test::slurp(path("b.webp")));
  const auto r = run_command(kExe + " render" + args + " --format png --out " + path("c.webp"));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "biped9: --out: " + path("c.webp") +
                       " ends in .webp, but --format png writes a folder of PNGs: drop --format "
                       "or name a folder\n");
  EXPECT_FALSE(fs::exists(path("c.webp")));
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
  EXPECT_EQ(listing(),
            (std::vector<std::string>{"frames", "long.csv", "torso.csv", "walk.csv", "walk.webp"}));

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

// The sizes whose margins leave the data area no room (the y label, the tick labels and the
// title are wider or taller than the image) draw as well as the larger ones.
TEST_F(CmdRender, PlotDrawsAtEverySizeItAccepts) {
  for (const auto& [w, h] : std::vector<std::pair<int, int>>{
           {1, 1}, {64, 36}, {100, 50}, {250, 50}, {120, 720}, {1280, 60}, {100, 100}}) {
    const std::string out = path("p" + std::to_string(w) + "x" + std::to_string(h) + ".png");
    const auto r = run_command(kExe + " plot --csv " + csv_ + " --columns q1,fy1 --out " + out +
                               " --width " + std::to_string(w) + " --height " + std::to_string(h));
    ASSERT_EQ(r.status, 0) << w << "x" << h << ": " << r.err;
    EXPECT_EQ(r.err, "");
    EXPECT_EQ(r.out, "wrote " + out + "\n");
    const render::Image image = test::read_png(out);
    EXPECT_EQ(image.width, w);
    EXPECT_EQ(image.height, h);
  }
}

// SIGTERM (or SIGINT) once the third frame is being written under its temporary name (in the
// temporary folder beside --out for PNGs): render removes every file it wrote and the folder it
// made, says so on one line and exits 130. At 1000 fps the 99.9 s of hundred.csv are 99 901
// frames, far more than the wait takes.
class CmdRenderInterrupted : public CmdRender {
 protected:
  void SetUp() override {
    CmdRender::SetUp();
    dir_.file("hundred.csv", std::string(kPose) + "0" + kStanding + "99.9" + kStanding);
  }
  // Starts render with ARGS, signals it once FILE appears in an entry of the test's folder
  // whose name starts with PREFIX, and checks what it says.
  void interrupt(const std::string& args, const std::string& prefix, const fs::path& file,
                 int signal) {
    const fs::path err = dir_.path().parent_path() / (dir_.path().filename().string() + ".err");
    const pid_t pid = test::start_command(kExe + " render --csv " + path("hundred.csv") +
                                              " --fps 1000 --width 32 --height 18 " + args,
                                          err);
    ASSERT_TRUE(test::appears_in(dir_.path(), prefix, file));
    ::kill(pid, signal);
    EXPECT_EQ(test::exit_status(pid), 130);
    EXPECT_EQ(test::slurp(err), "biped9: render: interrupted; nothing written\n");
    fs::remove(err);
  }
};

TEST_F(CmdRenderInterrupted, TerminatedMidwayLeavesNoFrameNorItsFolder) {
  const auto before = listing();
  interrupt("--out " + path("frames"), ".frames.tmp-", "frame_00002.png.part", SIGTERM);
  EXPECT_EQ(listing(), before);
}

TEST_F(CmdRenderInterrupted, TerminatedMidwayLeavesAnEarlierFolderAsItWas) {
  ASSERT_EQ(run_command(kExe + " render --csv " + csv_ + " --out " + path("frames") +
                        " --width 32 --height 18 --fps 5")
                .status,
            0);
  const std::string first = test::slurp(path("frames") + "/frame_00000.png");
  interrupt("--out " + path("frames"), ".frames.tmp-", "frame_00002.png.part", SIGTERM);
  EXPECT_EQ(frame_files(),
            (std::vector<std::string>{".biped9-output", "frame_00000.png", "frame_00001.png"}));
  EXPECT_EQ(test::slurp(path("frames") + "/frame_00000.png"), first);
  EXPECT_EQ(listing(), (std::vector<std::string>{"frames", "hundred.csv", "long.csv", "torso.csv",
                                                 "walk.csv"}));
}

TEST_F(CmdRenderInterrupted, InterruptedWebpLeavesNoFile) {
  const auto before = listing();
  interrupt("--format webp --out " + path("walk.webp"), "walk.webp.part", "", SIGINT);
  EXPECT_EQ(listing(), before);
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
                                     {"LONG", path("long.csv")},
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
                "cannot create the folder"},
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
        BadArgs{"RenderTooManyFrames", "render --csv LONG --out OUT --fps 10",
                "biped9: --fps: 10 fps over the 1e+06 s of t in LONG (0 to 1e+06 s) is 10000001 "
                "frames, more than the 100000 render writes\n"},
        BadArgs{"RenderWebpTooManyFrames",
                "render --csv LONG --out OUT.webp --format webp --fps 0.1 --width 64 --height 36",
                "biped9: --fps: 0.1 fps over the 1e+06 s of t in LONG (0 to 1e+06 s) is 100001 "
                "frames, more than the 100000 render writes\n"},
        BadArgs{"RenderEmptyOut", "render --csv CSV --out ''",
                "biped9: --out: is empty, not a file or folder name\n"},
        BadArgs{"RenderEmptyCsv", "render --csv '' --out OUT",
                "biped9: --csv: is empty, not a file or folder name\n"},
        BadArgs{"RenderEmptyGhost", "render --csv CSV --out OUT --ghost ''",
                "biped9: --ghost: is empty, not a file or folder name\n"},
        BadArgs{"RenderEmptyWebpOut", "render --csv CSV --out '' --format webp",
                "biped9: --out: is empty, not a file or folder name\n"},
        BadArgs{"RenderWebpOutOnlyAnExtension", "render --csv CSV --out OUT/.webp --format webp",
                "biped9: --out: 'OUT/.webp' has no name before .webp\n"},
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
        BadArgs{"PlotEmptyOut", "plot --csv CSV --columns q1 --out ''",
                "biped9: --out: is empty, not a file or folder name\n"},
        BadArgs{"PlotEmptyCsv", "plot --csv '' --columns q1 --out OUT.png",
                "biped9: --csv: is empty, not a file or folder name\n"},
        BadArgs{"PlotOutOnlyAnExtension", "plot --csv CSV --columns q1 --out .png",
                "biped9: --out: '.png' has no name before .png\n"},
        BadArgs{"PlotOutOnlyAnUpperCaseExtension", "plot --csv CSV --columns q1 --out OUT/.PNG",
                "biped9: --out: 'OUT/.PNG' has no name before .png\n"},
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
