// MuJoCo (libmujoco-dev) loading the same URDF, as a peer in the benchmarks: its forward
// dynamics with everything but the rigid-body dynamics switched off (no contacts, limits,
// passive forces or constraints), so that it computes what aba() computes.
#pragma once

#include <mujoco/mujoco.h>

#include <string>

#include "lwr/physics/dynamics.hpp"

namespace lwr::bench {

class MujocoModel {
 public:
  /// Loads a URDF document (written to a temporary file, as mj_loadXML reads files only).
  explicit MujocoModel(const std::string& urdf_text);
  ~MujocoModel();
  MujocoModel(const MujocoModel&) = delete;
  MujocoModel& operator=(const MujocoModel&) = delete;

  int dof() const { return model_->nv; }
  mjModel* model() { return model_; }
  mjData* data() { return data_; }

  void set_state(const physics::VectorX& q, const physics::VectorX& qd, const physics::VectorX& tau);
  /// qacc of mj_forward with the dynamics-only flags.
  void forward();
  physics::VectorX qacc() const;
  /// mj_inverse: qfrc_inverse for the current qacc.
  void inverse(const physics::VectorX& qdd);
  physics::VectorX qfrc_inverse() const;
  /// Mass matrix (mj_kinematics, mj_comPos, mj_crb).
  void mass_matrix();

 private:
  mjModel* model_ = nullptr;
  mjData* data_ = nullptr;
};

}  // namespace lwr::bench
