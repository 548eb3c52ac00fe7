// The robot in MuJoCo: its MJCF (formats/mjcf.hpp) written to memory, put in a MuJoCo virtual
// file system and compiled by mj_loadXML, so that no file is written; MuJoCo's qpos and qvel are
// biped9's q and q̇ (x, y, ψ_v, q1..q6), in the plane x–y with the hinges about z. The model
// and its data are owned here; the joint torques enter as qfrc_applied (the MJCF has no
// actuators), the toes are its sites toe1, toe2. SI units, Σ0.
#pragma once

#include <array>
#include <memory>
#include <string>

#include "model/robot.hpp"

struct mjModel_;
struct mjData_;

namespace biped9::mujoco_engine {

class MujocoRobot {
 public:
  // Throws std::runtime_error with MuJoCo's message if the MJCF does not compile.
  explicit MujocoRobot(const model::Robot& robot);
  ~MujocoRobot();
  MujocoRobot(const MujocoRobot&) = delete;
  MujocoRobot& operator=(const MujocoRobot&) = delete;

  mjModel_* model() const { return model_; }
  mjData_* data() const { return data_; }
  int torso_body() const { return torso_body_; }
  int toe_site(int leg) const { return toe_site_[std::size_t(leg)]; }

  // "MuJoCo 2.2.2 (mj_version 222), float64": for the outputs.
  static std::string version();

 private:
  mjModel_* model_ = nullptr;
  mjData_* data_ = nullptr;
  int torso_body_ = -1;
  std::array<int, 2> toe_site_{-1, -1};
};

}  // namespace biped9::mujoco_engine
