// The MJCF text goes into a MuJoCo VFS file of that size (mj_makeEmptyFileVFS, then its bytes),
// which mj_loadXML finds by name before it looks on disk. The VFS (2000 file slots, 2 MB) is
// on the heap and freed (mj_deleteVFS) once the model is compiled. MuJoCo 2.2 does not document
// mj_loadXML as thread-safe: the report's threads call it one at a time.
#include "mujoco_engine/mujoco_robot.hpp"

#include <mujoco/mujoco.h>

#include <cstring>
#include <memory>
#include <mutex>
#include <stdexcept>

#include "formats/mjcf.hpp"

namespace biped9::mujoco_engine {
namespace {

constexpr const char* kFileName = "biped9.xml";  // the VFS file's name, nothing on disk

mjModel* compile(const std::string& mjcf) {
  const auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), kFileName, int(mjcf.size())) != 0)
    throw std::runtime_error("MuJoCo: the MJCF did not fit in a virtual file");
  const int index = mj_findFileVFS(vfs.get(), kFileName);
  std::memcpy(vfs->filedata[index], mjcf.data(), mjcf.size());
  char error[1000] = "";
  static std::mutex loading;
  mjModel* model = nullptr;
  {
    const std::lock_guard<std::mutex> lock(loading);
    model = mj_loadXML(kFileName, vfs.get(), error, sizeof error);
  }
  mj_deleteVFS(vfs.get());
  if (!model) throw std::runtime_error(std::string("MuJoCo refused the robot's MJCF: ") + error);
  return model;
}

}  // namespace

MujocoRobot::MujocoRobot(const model::Robot& robot)
    : model_(compile(formats::mjcf_of(robot))), data_(mj_makeData(model_)) {
  // The toes' wrenches are the run's, given: MuJoCo adds no contact or constraint force.
  model_->opt.disableflags |= mjDSBL_CONTACT | mjDSBL_CONSTRAINT;
  torso_body_ = model_->jnt_bodyid[mj_name2id(model_, mjOBJ_JOINT, "x")];
  for (int leg = 0; leg < 2; ++leg)
    toe_site_[std::size_t(leg)] =
        mj_name2id(model_, mjOBJ_SITE, ("toe" + std::to_string(leg + 1)).c_str());
}

MujocoRobot::~MujocoRobot() {
  mj_deleteData(data_);
  mj_deleteModel(model_);
}

std::string MujocoRobot::version() {
  return "MuJoCo (mj_version " + std::to_string(mj_version()) + "), float64";
}

}  // namespace biped9::mujoco_engine
