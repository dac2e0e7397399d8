// MuJoCo 2.2.2 (Debian's libmujoco-dev) through its plug-in
// (sim/mujoco_plugin.cpp, loaded on first use, the only file that sees
// MuJoCo's headers): a model loaded from MJCF or URDF text, its inverse
// dynamics, and stepping it with actuator commands while reading the state
// and the contacts back.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/status.hpp"

namespace sketchmimic {

/// What a loaded model holds, by MuJoCo's ids.
struct MujocoInfo {
  double timestep = 0.0;
  int nq = 0, nv = 0, nu = 0;
  std::vector<std::string> joints;    ///< By joint id.
  std::vector<int> joint_qpos, joint_dof;
  std::vector<std::string> geoms;     ///< By geom id ("" for an unnamed geom).
  std::vector<std::string> actuators; ///< By actuator id.
  std::vector<int> actuator_joint;    ///< Joint id each actuator drives (-1: not a joint).
};

/// One contact MuJoCo's collision detection found.
struct MujocoContact {
  int geom1 = -1, geom2 = -1;
  double dist = 0.0;          ///< Negative: penetration depth.
  double pos[3] = {0, 0, 0};  ///< World frame, midway between the geoms.
};

/// The state after a step.
struct MujocoState {
  double time = 0.0;
  std::vector<double> qpos, qvel;
  std::vector<double> actuator_force;  ///< What each actuator applied (after its force range).
  std::vector<MujocoContact> contacts;
  bool unstable = false;               ///< MuJoCo reset a diverging simulation (its warning).
};

/// A MuJoCo model and its data. Not thread-safe: one per thread.
class MujocoModel {
 public:
  /// Loads `text`, an MJCF model (file_name "*.xml") or a URDF ("*.urdf"),
  /// from memory; mesh files are looked up where its <compiler meshdir>
  /// says. The error is MuJoCo's, prefixed with `source` (a file to name).
  static Expected<std::unique_ptr<MujocoModel>> Load(const std::string& text, const std::string& file_name,
                                                      const std::string& source);
  ~MujocoModel();
  MujocoModel(const MujocoModel&) = delete;
  MujocoModel& operator=(const MujocoModel&) = delete;

  const MujocoInfo& info() const { return info_; }

  /// The generalized forces that produce qacc at (qpos, qvel) (mj_inverse),
  /// with no contacts, joint limits or passive forces when `rigid_only`:
  /// what M(q) qdd + C(q, qd) + G(q) gives.
  std::vector<double> Inverse(const std::vector<double>& qpos, const std::vector<double>& qvel,
                              const std::vector<double>& qacc, bool rigid_only);
  /// Puts the simulation at time 0 in (qpos, qvel) at rest otherwise.
  void Reset(const std::vector<double>& qpos, const std::vector<double>& qvel);
  /// Sets the actuators' controls (clipped to their ranges by MuJoCo) and
  /// steps once; `state` gets the result.
  void Step(const std::vector<double>& ctrl, MujocoState& state);
  /// The contacts at (qpos) without stepping (mj_forward's collision).
  std::vector<MujocoContact> Contacts(const std::vector<double>& qpos);

 private:
  MujocoModel() = default;
  void* handle_ = nullptr;
  MujocoInfo info_;
};

}  // namespace sketchmimic
