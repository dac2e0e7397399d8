// The MuJoCo plug-in (core/plugin.hpp): loads a model from text through a
// virtual file system, and steps it. The only file that includes MuJoCo.
#include <mujoco/mujoco.h>

#include <cstring>
#include <string>

#include "core/plugin.hpp"
#include "sim/mujoco.hpp"

namespace {

struct Handle {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  ~Handle() {
    if (d) mj_deleteData(d);
    if (m) mj_deleteModel(m);
  }
};

std::string Name(const mjModel* m, mjtObj type, int id) {
  const char* name = mj_id2name(m, type, id);
  return name ? name : "";
}

void ReadContacts(const mjModel* m, const mjData* d, std::vector<sketchmimic::MujocoContact>& out) {
  out.clear();
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    sketchmimic::MujocoContact k;
    k.geom1 = c.geom1;
    k.geom2 = c.geom2;
    k.dist = c.dist;
    for (int a = 0; a < 3; ++a) k.pos[a] = c.pos[a];
    out.push_back(k);
  }
}

void SetState(const mjModel* m, mjData* d, const std::vector<double>& qpos, const std::vector<double>& qvel) {
  for (int i = 0; i < m->nq && i < static_cast<int>(qpos.size()); ++i) d->qpos[i] = qpos[i];
  for (int i = 0; i < m->nv && i < static_cast<int>(qvel.size()); ++i) d->qvel[i] = qvel[i];
}

}  // namespace

SKETCHMIMIC_PLUGIN_EXPORT void* sketchmimic_mujoco_load(const std::string& text, const std::string& file_name,
                                                        sketchmimic::MujocoInfo& info, std::string& error) noexcept {
  try {
    mjVFS vfs;
    mj_defaultVFS(&vfs);
    if (mj_makeEmptyFileVFS(&vfs, file_name.c_str(), static_cast<int>(text.size())) != 0) {
      error = "MuJoCo's virtual file system refused the model text";
      mj_deleteVFS(&vfs);
      return nullptr;
    }
    const int file = mj_findFileVFS(&vfs, file_name.c_str());
    std::memcpy(vfs.filedata[file], text.data(), text.size());
    char message[1000] = "";
    mjModel* m = mj_loadXML(file_name.c_str(), &vfs, message, sizeof message);
    mj_deleteVFS(&vfs);
    if (!m) {
      error = message[0] ? message : "MuJoCo could not load the model";
      return nullptr;
    }
    auto* h = new Handle;
    h->m = m;
    h->d = mj_makeData(m);
    info.timestep = m->opt.timestep;
    info.nq = m->nq;
    info.nv = m->nv;
    info.nu = m->nu;
    for (int j = 0; j < m->njnt; ++j) {
      info.joints.push_back(Name(m, mjOBJ_JOINT, j));
      info.joint_qpos.push_back(m->jnt_qposadr[j]);
      info.joint_dof.push_back(m->jnt_dofadr[j]);
    }
    for (int g = 0; g < m->ngeom; ++g) info.geoms.push_back(Name(m, mjOBJ_GEOM, g));
    for (int u = 0; u < m->nu; ++u) {
      info.actuators.push_back(Name(m, mjOBJ_ACTUATOR, u));
      info.actuator_joint.push_back(m->actuator_trntype[u] == mjTRN_JOINT ? m->actuator_trnid[2 * u] : -1);
    }
    return h;
  } catch (const std::exception& e) {
    error = e.what();
    return nullptr;
  }
}

SKETCHMIMIC_PLUGIN_EXPORT void sketchmimic_mujoco_free(void* handle) noexcept { delete static_cast<Handle*>(handle); }

SKETCHMIMIC_PLUGIN_EXPORT void sketchmimic_mujoco_inverse(void* handle, const std::vector<double>& qpos,
                                                          const std::vector<double>& qvel,
                                                          const std::vector<double>& qacc, bool rigid_only,
                                                          std::vector<double>& qfrc) noexcept {
  auto* h = static_cast<Handle*>(handle);
  mjModel* m = h->m;
  mjData* d = h->d;
  const int flags = m->opt.disableflags;
  if (rigid_only) m->opt.disableflags |= mjDSBL_CONTACT | mjDSBL_LIMIT | mjDSBL_PASSIVE | mjDSBL_FRICTIONLOSS;
  SetState(m, d, qpos, qvel);
  for (int i = 0; i < m->nv && i < static_cast<int>(qacc.size()); ++i) d->qacc[i] = qacc[i];
  mj_inverse(m, d);
  m->opt.disableflags = flags;
  qfrc.assign(d->qfrc_inverse, d->qfrc_inverse + m->nv);
}

SKETCHMIMIC_PLUGIN_EXPORT void sketchmimic_mujoco_reset(void* handle, const std::vector<double>& qpos,
                                                        const std::vector<double>& qvel) noexcept {
  auto* h = static_cast<Handle*>(handle);
  mj_resetData(h->m, h->d);
  SetState(h->m, h->d, qpos, qvel);
  mj_forward(h->m, h->d);
}

SKETCHMIMIC_PLUGIN_EXPORT void sketchmimic_mujoco_step(void* handle, const std::vector<double>& ctrl,
                                                       sketchmimic::MujocoState& state) noexcept {
  auto* h = static_cast<Handle*>(handle);
  const mjModel* m = h->m;
  mjData* d = h->d;
  for (int u = 0; u < m->nu && u < static_cast<int>(ctrl.size()); ++u) d->ctrl[u] = ctrl[u];
  const int bad_before = d->warning[mjWARN_BADQACC].number;
  mj_step(m, d);
  state.unstable = d->warning[mjWARN_BADQACC].number != bad_before;
  state.time = d->time;
  state.qpos.assign(d->qpos, d->qpos + m->nq);
  state.qvel.assign(d->qvel, d->qvel + m->nv);
  state.actuator_force.assign(d->actuator_force, d->actuator_force + m->nu);
  ReadContacts(m, d, state.contacts);
}

SKETCHMIMIC_PLUGIN_EXPORT void sketchmimic_mujoco_contacts(void* handle, const std::vector<double>& qpos,
                                                           std::vector<sketchmimic::MujocoContact>& out) noexcept {
  auto* h = static_cast<Handle*>(handle);
  SetState(h->m, h->d, qpos, {});
  mj_fwdPosition(h->m, h->d);  // kinematics, then collision detection
  ReadContacts(h->m, h->d, out);
}
