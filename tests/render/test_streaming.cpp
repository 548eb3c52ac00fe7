// Reading what is needed only: a CSV read for some columns holds those alone (rows × columns
// cells) with the same numbers as the whole read; a trajectory read for frame times holds only
// the rows those times fall between, and gives at every frame time exactly what the whole
// trajectory gives (the same rows, the same interpolation), with the same stances and push flag.
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "io/csv.hpp"
#include "model/robot.hpp"
#include "render/animation.hpp"
#include "render/trajectory.hpp"
#include "sim/run.hpp"
#include "sim/scenario.hpp"
#include "support/temp_dir.hpp"

namespace biped9 {
namespace {

// The walk's CSV (1 ms rows), written once into `dir`.
std::string walk_csv(const test::TempDir& dir) {
  const model::Robot robot = model::Robot::table2();
  const std::string path = (dir.path() / "walk.csv").string();
  std::ofstream(path) << sim::csv_text(sim::run_scenario(sim::find_scenario("walk"), robot));
  return path;
}

TEST(Streaming, SelectedColumnsHoldOnlyThemWithTheWholeReadsNumbers) {
  const test::TempDir dir;
  const std::string file = walk_csv(dir);
  const io::CsvTable whole = io::CsvTable::read(file);
  const io::CsvTable some = io::CsvTable::read(file, std::vector<std::string>{"q2", "t", "nope"});
  EXPECT_EQ(some.columns(), (std::vector<std::string>{"t", "q2"}));  // in the file's order
  EXPECT_EQ(some.rows(), whole.rows());
  EXPECT_EQ(some.cells(), 2 * whole.rows());
  EXPECT_EQ(whole.cells(), whole.columns().size() * whole.rows());
  EXPECT_EQ(some.numbers("t"), whole.numbers("t"));
  EXPECT_EQ(some.numbers("q2"), whole.numbers("q2"));
  EXPECT_FALSE(some.has("q1"));
}

void expect_same_point(const render::TrajectoryPoint& a, const render::TrajectoryPoint& b) {
  EXPECT_EQ(a.t, b.t);
  EXPECT_EQ(a.q, b.q) << "t = " << a.t;
  EXPECT_EQ(a.phase, b.phase) << "t = " << a.t;
  ASSERT_EQ(a.wrench.has_value(), b.wrench.has_value());
  for (int leg = 0; a.wrench && leg < 2; ++leg) {
    EXPECT_EQ((*a.wrench)[leg].fx, (*b.wrench)[leg].fx);
    EXPECT_EQ((*a.wrench)[leg].fy, (*b.wrench)[leg].fy);
    EXPECT_EQ((*a.wrench)[leg].n, (*b.wrench)[leg].n);
  }
  EXPECT_EQ(a.push, b.push);
}

TEST(Streaming, TrajectoryReadForFramesHoldsTheirRowsAndSamplesAsTheWhole) {
  const test::TempDir dir;
  const std::string file = walk_csv(dir);
  const render::Trajectory whole = render::Trajectory::read(file);
  for (const double fps : {0.5, 2.0, 10.0, 30.0, 333.0, 1000.0}) {
    const render::Trajectory framed =
        render::Trajectory::read(file, "", render::FrameTimes{fps, {}});
    const std::size_t n = render::frame_count(whole.t_end() - whole.t_begin(), fps);
    EXPECT_LE(framed.rows(), std::min(2 * n + 2, whole.rows())) << fps << " fps";
    EXPECT_EQ(framed.t_begin(), whole.t_begin());
    EXPECT_EQ(framed.t_end(), whole.t_end());
    EXPECT_EQ(framed.has_push(), whole.has_push());
    ASSERT_EQ(framed.stances().size(), whole.stances().size());
    for (std::size_t i = 0; i < whole.stances().size(); ++i) {
      EXPECT_EQ(framed.stances()[i].t_begin, whole.stances()[i].t_begin);
      EXPECT_EQ(framed.stances()[i].t_end, whole.stances()[i].t_end);
      EXPECT_EQ(framed.stances()[i].q_begin, whole.stances()[i].q_begin);
    }
    for (std::size_t k = 0; k < n; ++k) {
      const double t = whole.t_begin() + static_cast<double>(k) / fps;
      expect_same_point(framed.at(t), whole.at(t));
    }
  }
  // Frames from another origin (a ghost's, from the main trajectory's first time): before its
  // first row and after its last, the clamped first and last rows.
  const render::Trajectory ghost =
      render::Trajectory::read(file, "", render::FrameTimes{4.0, whole.t_begin() - 1.3});
  for (int k = 0; k < 40; ++k) {
    const double t = whole.t_begin() - 1.3 + k / 4.0;
    expect_same_point(ghost.at(t), whole.at(t));
  }
  EXPECT_LT(ghost.rows(), 2 * 40u);
}

}  // namespace
}  // namespace biped9
