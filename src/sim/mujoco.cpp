// MuJoCo through its plug-in (sim/mujoco_plugin.cpp, loaded on first use).
#include "sim/mujoco.hpp"

#include "core/plugin.hpp"

namespace sketchmimic {

namespace {

struct MujocoPlugin {
  using Load = void*(const std::string&, const std::string&, MujocoInfo&, std::string&) noexcept;
  using Free = void(void*) noexcept;
  using Inverse = void(void*, const std::vector<double>&, const std::vector<double>&, const std::vector<double>&, bool,
                       std::vector<double>&) noexcept;
  using Reset = void(void*, const std::vector<double>&, const std::vector<double>&) noexcept;
  using Step = void(void*, const std::vector<double>&, MujocoState&) noexcept;
  using Contacts = void(void*, const std::vector<double>&, std::vector<MujocoContact>&) noexcept;
  Status status;
  Load* load = nullptr;
  Free* free = nullptr;
  Inverse* inverse = nullptr;
  Reset* reset = nullptr;
  Step* step = nullptr;
  Contacts* contacts = nullptr;
};

template <typename F>
bool Resolve(MujocoPlugin& p, const char* symbol, F*& out) {
  auto f = PluginFunction<F>("mujoco", symbol);
  if (!f.ok()) {
    if (p.status.ok()) p.status = f.status();
    return false;
  }
  out = *f;
  return true;
}

const MujocoPlugin& Mujoco() {
  static const MujocoPlugin plugin = [] {
    MujocoPlugin p;
    Resolve(p, "sketchmimic_mujoco_load", p.load) && Resolve(p, "sketchmimic_mujoco_free", p.free) &&
        Resolve(p, "sketchmimic_mujoco_inverse", p.inverse) && Resolve(p, "sketchmimic_mujoco_reset", p.reset) &&
        Resolve(p, "sketchmimic_mujoco_step", p.step) && Resolve(p, "sketchmimic_mujoco_contacts", p.contacts);
    return p;
  }();
  return plugin;
}

}  // namespace

Expected<std::unique_ptr<MujocoModel>> MujocoModel::Load(const std::string& text, const std::string& file_name,
                                                          const std::string& source) {
  const MujocoPlugin& mj = Mujoco();
  if (!mj.status.ok()) return mj.status;
  std::unique_ptr<MujocoModel> model(new MujocoModel);
  std::string error;
  model->handle_ = mj.load(text, file_name, model->info_, error);
  if (!model->handle_) return InvalidInput(source + ": MuJoCo cannot load the model: " + error);
  return model;
}

MujocoModel::~MujocoModel() {
  if (handle_) Mujoco().free(handle_);
}

std::vector<double> MujocoModel::Inverse(const std::vector<double>& qpos, const std::vector<double>& qvel,
                                         const std::vector<double>& qacc, bool rigid_only) {
  std::vector<double> qfrc;
  Mujoco().inverse(handle_, qpos, qvel, qacc, rigid_only, qfrc);
  return qfrc;
}

void MujocoModel::Reset(const std::vector<double>& qpos, const std::vector<double>& qvel) {
  Mujoco().reset(handle_, qpos, qvel);
}

void MujocoModel::Step(const std::vector<double>& ctrl, MujocoState& state) { Mujoco().step(handle_, ctrl, state); }

std::vector<MujocoContact> MujocoModel::Contacts(const std::vector<double>& qpos) {
  std::vector<MujocoContact> out;
  Mujoco().contacts(handle_, qpos, out);
  return out;
}

}  // namespace sketchmimic
