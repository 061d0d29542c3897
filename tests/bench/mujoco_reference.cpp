#include "mujoco_reference.hpp"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace lwr::bench {

MujocoModel::MujocoModel(const std::string& urdf_text) {
  char path[] = "/tmp/lwr_mujoco_XXXXXX.urdf";
  const int fd = mkstemps(path, 5);
  if (fd < 0) throw std::runtime_error("cannot create a temporary URDF file");
  close(fd);
  {
    std::ofstream out(path);
    out << urdf_text;
  }
  char error[1000] = "";
  model_ = mj_loadXML(path, nullptr, error, sizeof(error));
  std::remove(path);
  if (!model_) throw std::runtime_error(std::string("MuJoCo could not load the URDF: ") + error);
  model_->opt.disableflags = mjDSBL_CONSTRAINT | mjDSBL_EQUALITY | mjDSBL_FRICTIONLOSS | mjDSBL_LIMIT |
                             mjDSBL_CONTACT | mjDSBL_PASSIVE | mjDSBL_ACTUATION | mjDSBL_SENSOR;
  data_ = mj_makeData(model_);
}

MujocoModel::~MujocoModel() {
  if (data_) mj_deleteData(data_);
  if (model_) mj_deleteModel(model_);
}

void MujocoModel::set_state(const physics::VectorX& q, const physics::VectorX& qd, const physics::VectorX& tau) {
  for (int i = 0; i < model_->nv; ++i) {
    data_->qpos[i] = q[i];
    data_->qvel[i] = qd[i];
    data_->qfrc_applied[i] = tau[i];
  }
}

void MujocoModel::forward() { mj_forward(model_, data_); }

physics::VectorX MujocoModel::qacc() const {
  physics::VectorX a(model_->nv);
  for (int i = 0; i < model_->nv; ++i) a[i] = data_->qacc[i];
  return a;
}

void MujocoModel::inverse(const physics::VectorX& qdd) {
  for (int i = 0; i < model_->nv; ++i) data_->qacc[i] = qdd[i];
  mj_inverse(model_, data_);
}

physics::VectorX MujocoModel::qfrc_inverse() const {
  physics::VectorX f(model_->nv);
  for (int i = 0; i < model_->nv; ++i) f[i] = data_->qfrc_inverse[i];
  return f;
}

void MujocoModel::mass_matrix() {
  mj_kinematics(model_, data_);
  mj_comPos(model_, data_);
  mj_crb(model_, data_);
}

}  // namespace lwr::bench
