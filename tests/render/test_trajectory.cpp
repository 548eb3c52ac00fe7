// Reading trajectories: values between rows are the linear interpolation of the neighbours, the
// phase is the last row's at or before t, stances are the runs of contact rows, footprints lie
// where the model puts the stance foot, and malformed CSVs are refused with the reason.
#include <gtest/gtest.h>

#include "io/input_error.hpp"
#include "model/kinematics.hpp"
#include "render/figure.hpp"
#include "render/trajectory.hpp"

namespace biped9 {
namespace {

const std::string kHeader = "t,phase,x,y,psi,q1,q2,q3,q4,q5,q6,fx1,fy1,n1,fx2,fy2,n2\n";

render::Trajectory parse(const std::string& rows, const std::string& header = kHeader) {
  return render::Trajectory::from_table(io::CsvTable::parse(header + rows, "test.csv"));
}

TEST(Trajectory, InterpolatesLinearlyBetweenRows) {
  const render::Trajectory tr = parse(
      "0,single1,0,1,0,0.5,0,0,0,0,0,10,800,-8,0,0,0\n"
      "0.5,double,1,1.5,0.25,0.75,-1,2,4,8,16,20,400,-4,2,400,-6\n"
      "1,single2,2,1,0,0,0,0,0,0,0,0,0,0,4,800,-12\n");
  EXPECT_EQ(tr.t_begin(), 0.0);
  EXPECT_EQ(tr.t_end(), 1.0);

  const render::TrajectoryPoint s = tr.at(0.125);  // a quarter of the way from row 0 to row 1
  EXPECT_EQ(s.t, 0.125);
  EXPECT_EQ(s.q(0), 0.25);
  EXPECT_EQ(s.q(1), 1.125);
  EXPECT_EQ(s.q(3), 0.5625);
  EXPECT_EQ(s.q(8), 4.0);
  EXPECT_EQ(*s.phase, render::Phase::single1);
  EXPECT_EQ((*s.wrench)[0].fx, 12.5);
  EXPECT_EQ((*s.wrench)[0].fy, 700.0);
  EXPECT_EQ((*s.wrench)[1].n, -1.5);

  // At a row: that row exactly; beyond the ends: the end rows.
  EXPECT_EQ(tr.at(0.5).q(6), 4.0);
  EXPECT_EQ(*tr.at(0.5).phase, render::Phase::double_support);
  EXPECT_EQ(*tr.at(0.75).phase, render::Phase::double_support);
  EXPECT_EQ(tr.at(-1).q(0), 0.0);
  EXPECT_EQ(tr.at(7).q(0), 2.0);
  EXPECT_EQ(*tr.at(7).phase, render::Phase::single2);
}

// A push is a step in time: between rows the row before's force, not a ramp; none without
// the columns.
TEST(Trajectory, PushIsTheRowsBeforeAndAbsentWithoutItsColumns) {
  const std::string header = "t,x,y,psi,q1,q2,q3,q4,q5,q6,push_fx,push_fy\n";
  const render::Trajectory tr = render::Trajectory::from_table(io::CsvTable::parse(
      header + "0,0,1,0,0,0,0,0,0,0,0,0\n1,0,1,0,0,0,0,0,0,0,40,-30\n2,0,1,0,0,0,0,0,0,0,0,0\n",
      "test.csv"));
  EXPECT_EQ(*tr.at(0.75).push, model::Vector2(0, 0));
  EXPECT_EQ(*tr.at(1.0).push, model::Vector2(40, -30));
  EXPECT_EQ(*tr.at(1.99).push, model::Vector2(40, -30));
  EXPECT_EQ(*tr.at(2.0).push, model::Vector2(0, 0));
  EXPECT_FALSE(parse("0,single1,0,1,0,0,0,0,0,0,0,0,0,0,0,0,0\n").at(0).push);
  // has_push: a nonzero force at some row; zero forces or no columns are none.
  EXPECT_TRUE(tr.has_push());
  EXPECT_FALSE(render::Trajectory::from_table(
                   io::CsvTable::parse(header + "0,0,1,0,0,0,0,0,0,0,0,0\n", "test.csv"))
                   .has_push());
  EXPECT_FALSE(parse("0,single1,0,1,0,0,0,0,0,0,0,0,0,0,0,0,0\n").has_push());
}

TEST(Trajectory, StancesAreRunsOfContactRows) {
  const std::string zeros = ",0,1,0,0,0,0,0,0,0,0,0,0,0,0,0\n";
  const render::Trajectory tr =
      parse("0,flight" + zeros + "1,single1" + zeros + "2,single1" + zeros + "3,double" + zeros +
            "4,single2" + zeros + "5,flight" + zeros + "6,single1" + zeros);
  const std::vector<render::Stance> s = tr.stances();
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s[0].leg, 0);
  EXPECT_EQ(s[0].t_begin, 1.0);
  EXPECT_EQ(s[0].t_end, 3.0);
  EXPECT_EQ(s[1].leg, 1);
  EXPECT_EQ(s[1].t_begin, 3.0);
  EXPECT_EQ(s[1].t_end, 4.0);
  EXPECT_EQ(s[2].leg, 0);
  EXPECT_EQ(s[2].t_begin, 6.0);
}

TEST(Trajectory, FootprintsAreTheStanceFootAtTouchdown) {
  const render::Trajectory tr = parse(
      "0,flight,0.1,1.1,0.05,0.2,-0.3,0.1,-0.2,-0.4,0.3,0,0,0,0,0,0\n"
      "0.5,single2,0.2,1.0,0.02,0.3,-0.2,0.2,-0.1,-0.5,0.6,0,0,0,0,880,0\n");
  const model::Robot robot = model::Robot::table2();
  const std::vector<render::Footprint> prints = render::footprints(robot, tr);
  ASSERT_EQ(prints.size(), 1u);
  model::Data d;
  d.q = tr.at(0.5).q;
  model::forward_kinematics(robot, d);
  EXPECT_EQ(prints[0].leg, 1);
  EXPECT_EQ(prints[0].t, 0.5);
  EXPECT_EQ(prints[0].heel, d.leg[1].r_joint[2]);
  EXPECT_EQ(prints[0].toe, d.leg[1].r_joint[3]);
}

TEST(Trajectory, PhaseAndForcesAreOptional) {
  const render::Trajectory tr = parse("0,0,1,0,0,0,0,0,0,0\n", "t,x,y,psi,q1,q2,q3,q4,q5,q6\n");
  EXPECT_FALSE(tr.at(0).phase.has_value());
  EXPECT_FALSE(tr.at(0).wrench.has_value());
  EXPECT_TRUE(tr.stances().empty());
}

TEST(Trajectory, SuffixSelectsAnotherSetOfColumns) {
  // biped9 compare's CSV: the model's q, then the ragdoll's with the suffix _b2d.
  const std::string header =
      "t,x,y,psi,q1,q2,q3,q4,q5,q6,x_b2d,y_b2d,psi_b2d,q1_b2d,q2_b2d,q3_b2d,q4_b2d,q5_b2d,q6_b2d\n";
  const render::Trajectory tr = render::Trajectory::from_table(
      io::CsvTable::parse(header + "0,1,2,3,4,5,6,7,8,9,10,20,30,40,50,60,70,80,90\n", "c.csv"),
      "_b2d");
  for (int k = 0; k < 9; ++k) EXPECT_EQ(tr.at(0).q(k), 10.0 * (k + 1)) << k;
}

void expect_refused(const std::string& rows, const std::string& header, const std::string& what) {
  try {
    parse(rows, header);
    ADD_FAILURE() << "accepted: " << what;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

TEST(Trajectory, MalformedCsvIsRefusedWithTheReason) {
  const std::string row = "0,flight,0,1,0,0,0,0,0,0,0,0,0,0,0,0,0\n";
  expect_refused("0,0,1,0,0,0,0,0,0\n", "t,x,y,psi,q1,q2,q3,q4,q5\n",
                 "test.csv: column 'q6': not in the header");
  expect_refused("", kHeader, "test.csv: has no rows, only the header");
  expect_refused(row + row, kHeader,
                 "test.csv: line 3: column 't': 0 is not greater than 0 on line 2 (rows out of "
                 "order)");
  expect_refused("0,walking,0,1,0,0,0,0,0,0,0,0,0,0,0,0,0\n", kHeader,
                 "test.csv: line 2: column 'phase': 'walking' is not");
}

}  // namespace
}  // namespace biped9
