// The exported MJCF, loaded by MuJoCo (mj_loadXML), has biped9's dynamics: MuJoCo's joint-space
// inertia (mj_fullM) is H_T and its bias force (qfrc_bias: Coriolis, centrifugal and gravity
// forces) is C_T q̇ + g_T, entry by entry, at random states, for Table II and for robots whose
// every parameter differs (links of unequal lengths, CoMs off their midpoints, the torso's CoM
// off its axis, another gravity), so that a length, a mass or a CoM written in the wrong place
// or a joint of the wrong sign shows. And the toe sites are where biped9's toes are.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <array>
#include <memory>
#include <random>
#include <string>

#include "formats/mjcf.hpp"
#include "model/terms.hpp"
#include "support/random_state.hpp"
#include "support/temp_dir.hpp"
#include "support/varied_robot.hpp"

namespace biped9 {
namespace {

// Two evaluations of the same terms in double precision by different algorithms (biped9's
// recursive Jacobians, MuJoCo's composite rigid bodies and RNE); the largest entries are
// ~100 kg·m² and ~1000 N, so rounding is ~1e-13; the files' numbers read back exactly.
constexpr double kTermsTol = 1e-10;  // kg, kg·m, kg·m² (H); N, N·m (C q̇ + g)
// The toe sites' world positions: ~1 m of kinematics in double precision.
constexpr double kToeTol = 1e-12;  // m

struct MujocoModel {
  std::unique_ptr<mjModel, decltype(&mj_deleteModel)> model{nullptr, mj_deleteModel};
  std::unique_ptr<mjData, decltype(&mj_deleteData)> data{nullptr, mj_deleteData};
};

MujocoModel load(const model::Robot& robot) {
  const test::TempDir dir;
  const std::string file = dir.file("robot.xml", formats::mjcf_of(robot));
  std::array<char, 1000> error{};
  MujocoModel m;
  m.model.reset(mj_loadXML(file.c_str(), nullptr, error.data(), error.size()));
  EXPECT_NE(m.model, nullptr) << error.data();
  if (m.model) m.data.reset(mj_makeData(m.model.get()));
  return m;
}

void expect_mujoco_terms(const model::Robot& robot, std::mt19937& rng) {
  const MujocoModel m = load(robot);
  ASSERT_NE(m.model, nullptr);
  ASSERT_EQ(m.model->nq, model::kNq);
  ASSERT_EQ(m.model->nv, model::kNq);
  for (int trial = 0; trial < 20; ++trial) {
    const test::State s = test::random_state(rng);
    for (int i = 0; i < model::kNq; ++i) {
      m.data->qpos[i] = s.q(i);
      m.data->qvel[i] = s.qd(i);
    }
    mj_forward(m.model.get(), m.data.get());
    Eigen::Matrix<double, model::kNq, model::kNq, Eigen::RowMajor> H_mujoco;
    mj_fullM(m.model.get(), H_mujoco.data(), m.data->qM);
    const Eigen::Map<const model::VectorQ> bias_mujoco(m.data->qfrc_bias);

    model::Data d;
    model::compute_terms(robot, s.q, s.qd, d);
    EXPECT_LE((d.H - H_mujoco).cwiseAbs().maxCoeff(), kTermsTol) << d.H << "\n\n" << H_mujoco;
    EXPECT_LE((d.C_qd + d.g - bias_mujoco).cwiseAbs().maxCoeff(), kTermsTol)
        << (d.C_qd + d.g).transpose() << "\n"
        << bias_mujoco.transpose();
    for (int leg = 0; leg < model::kNlegs; ++leg) {
      const std::string name = "toe" + std::to_string(leg + 1);
      const int site = mj_name2id(m.model.get(), mjOBJ_SITE, name.c_str());
      ASSERT_GE(site, 0) << name;
      const double* at = m.data->site_xpos + 3 * site;
      EXPECT_NEAR(at[0], d.leg[leg].toe.p.x(), kToeTol) << name;
      EXPECT_NEAR(at[1], d.leg[leg].toe.p.y(), kToeTol) << name;
      EXPECT_EQ(at[2], 0.0) << name;
    }
  }
}

TEST(MjcfMujoco, Table2HasBiped9sInertiaAndBiasForces) {
  std::mt19937 rng(30);
  expect_mujoco_terms(model::Robot::table2(), rng);
}

TEST(MjcfMujoco, VariedRobotsHaveBiped9sInertiaAndBiasForces) {
  std::mt19937 rng(31);
  for (int robot = 0; robot < 5; ++robot) expect_mujoco_terms(test::varied_robot(rng), rng);
}

}  // namespace
}  // namespace biped9
