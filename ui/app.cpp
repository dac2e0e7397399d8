#include "app.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <filesystem>

#include "io/robot_loader.hpp"
#include "render/gl.hpp"
#include "robot/kinematics.hpp"

namespace sketchmimic::ui {

namespace fs = std::filesystem;

App::App(AppOptions options) : options_(std::move(options)) {
  if (options_.robots_dir.empty()) options_.robots_dir = std::string(SKETCHMIMIC_SOURCE_DIR) + "/robots";
  if (options_.robot_path.empty()) options_.robot_path = options_.robots_dir + "/planar4.urdf";
}

std::string App::Init() {
  const std::string err = renderer_.Init();
  if (!err.empty()) return err;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(options_.robots_dir, ec)) {
    if (entry.path().extension() == ".urdf") robot_paths_.push_back(entry.path().string());
  }
  std::sort(robot_paths_.begin(), robot_paths_.end());
  if (!OpenRobot(options_.robot_path)) return message_;
  return {};
}

void App::Shutdown() { view_.Release(renderer_); }

bool App::OpenRobot(const std::string& urdf_path) {
  auto loaded = LoadRobot(urdf_path);
  if (!loaded.ok()) {
    message_ = loaded.status().message();
    message_is_error_ = true;
    return false;
  }
  model_ = *loaded;
  data_ = std::make_unique<RobotData>(*model_);
  geometry_ = std::make_unique<RobotGeometry>(LoadRobotGeometry(*model_));
  view_.Upload(renderer_, *geometry_);
  q_ = model_->NeutralConfiguration();
  message_.clear();
  for (const auto& w : model_->warnings) message_ += "warning: " + w + "\n";
  for (const auto& w : geometry_->warnings) message_ += "warning: " + w + "\n";
  message_is_error_ = false;
  // A planar robot (all joint axes parallel) is viewed face on; others from a 3/4 view.
  (void)ForwardKinematics(*model_, *data_, q_);
  std::optional<Eigen::Vector3d> common_axis;
  bool planar = model_->nq() > 0;
  for (int b = 1; b < static_cast<int>(model_->bodies.size()); ++b) {
    const Eigen::Vector3d axis = data_->world_from_body[b].rotation * model_->bodies[b].axis;
    if (!common_axis) common_axis = axis;
    planar = planar && model_->bodies[b].type != JointType::kPrismatic && std::abs(axis.dot(*common_axis)) > 1 - 1e-9;
  }
  if (planar && std::abs(common_axis->z()) < 0.9) {
    // Look along the axis, choosing its sign so that +x points right on screen when it can.
    Eigen::Vector3d f = *common_axis;
    if (f.y() < -1e-9 || (std::abs(f.y()) <= 1e-9 && f.x() > 0)) f = -f;
    camera_.yaw = std::atan2(-f.y(), -f.x());
    camera_.pitch = 0.15;
  } else {
    camera_.yaw = -2.2;
    camera_.pitch = 0.35;
  }
  FitView();
  return true;
}

void App::FitView() {
  if (!model_) return;
  (void)ForwardKinematics(*model_, *data_, q_);
  // Bounding sphere of the link origins and the part meshes' bounds.
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = Eigen::Vector3d::Constant(-1e9);
  for (const auto& part : geometry_->parts) {
    const auto [mlo, mhi] = part.mesh->Bounds();
    const Transform pose = LinkPose(*model_, *data_, part.link) * part.link_from_part;
    for (int corner = 0; corner < 8; ++corner) {
      const Eigen::Vector3d c((corner & 1) ? mhi.x() : mlo.x(), (corner & 2) ? mhi.y() : mlo.y(),
                              (corner & 4) ? mhi.z() : mlo.z());
      const Eigen::Vector3d w = pose * c;
      lo = lo.cwiseMin(w);
      hi = hi.cwiseMax(w);
    }
  }
  for (int l = 0; l < static_cast<int>(model_->links.size()); ++l) {
    const Eigen::Vector3d p = LinkPose(*model_, *data_, l).translation;
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  camera_.Fit(0.5 * (lo + hi), std::max(0.1, 0.5 * (hi - lo).norm()));
}

void App::Layout(int width, int height) {
  sidebar_width_ = std::clamp(width / 4, 240, 340);
  viewport_x_ = std::min(sidebar_width_, width - 1);
  viewport_width_ = std::max(1, width - viewport_x_);
  viewport_height_ = std::max(1, height);
}

void App::Frame(int width, int height) {
  Layout(width, height);
  PanelRobot();
  PanelMessages();
  HandleViewportInput();
}

// [SECTION] Panels

void App::PanelRobot() {
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(vp->Pos);
  ImGui::SetNextWindowSize(ImVec2(static_cast<float>(sidebar_width_), vp->Size.y));
  ImGui::Begin("sketchmimic", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  ImGui::PushItemWidth(-110);
  const std::string current = model_ ? fs::path(model_->source_path).stem().string() : "(none)";
  if (ImGui::BeginCombo("robot", current.c_str())) {
    for (const auto& path : robot_paths_) {
      const std::string name = fs::path(path).stem().string();
      if (ImGui::Selectable(name.c_str(), model_ && model_->source_path == path)) OpenRobot(path);
    }
    ImGui::EndCombo();
  }
  if (model_) {
    ImGui::Text("%d joints, %.1f kg", model_->nq(), model_->TotalMass());
    if (ImGui::Button("Fit view")) FitView();
    ImGui::SameLine();
    if (ImGui::Button("Zero pose")) q_ = model_->NeutralConfiguration();
    ImGui::Separator();
    for (int i = 0; i < model_->nq(); ++i) {
      const DofLimits& l = model_->limits[i];
      float value = static_cast<float>(q_[i]);
      const float lo = static_cast<float>(std::isfinite(l.lower) ? l.lower : -M_PI);
      const float hi = static_cast<float>(std::isfinite(l.upper) ? l.upper : M_PI);
      if (ImGui::SliderFloat(model_->DofName(i).c_str(), &value, lo, hi, "%.3f")) q_[i] = value;
    }
  }
  ImGui::PopItemWidth();
  ImGui::End();
}

void App::PanelMessages() {
  if (message_.empty()) return;
  ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(vp->Pos.x + viewport_x_ + viewport_width_ * 0.5f, vp->Pos.y + vp->Size.y - 10),
                          ImGuiCond_Always, ImVec2(0.5f, 1.0f));
  ImGui::SetNextWindowBgAlpha(0.8f);
  ImGui::Begin("##messages", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings |
                   ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav);
  ImGui::PushStyleColor(ImGuiCol_Text, message_is_error_ ? ImVec4(1.0f, 0.45f, 0.4f, 1) : ImVec4(1.0f, 0.85f, 0.4f, 1));
  ImGui::TextUnformatted(message_.c_str());
  ImGui::PopStyleColor();
  if (ImGui::SmallButton("dismiss")) message_.clear();
  ImGui::End();
}

// [SECTION] Viewport

void App::HandleViewportInput() {
  const int height = viewport_height_;
  ImGuiIO& io = ImGui::GetIO();
  if (!io.WantCaptureMouse) {
    const ImVec2 d = io.MouseDelta;
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Left) && io.KeyShift) {
      camera_.Pan(d.x, d.y, height);
    } else if (ImGui::IsMouseDragging(ImGuiMouseButton_Left) && io.KeyAlt) {
      camera_.Orbit(d.x, d.y);
    } else if (ImGui::IsMouseDragging(ImGuiMouseButton_Right)) {
      camera_.Orbit(d.x, d.y);
    } else if (ImGui::IsMouseDragging(ImGuiMouseButton_Middle)) {
      camera_.Pan(d.x, d.y, height);
    }
    if (io.MouseWheel != 0.0f) camera_.Zoom(io.MouseWheel);
  }
  if (!io.WantCaptureKeyboard) {
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Home)) || ImGui::IsKeyPressed('F')) FitView();
  }
}

void App::RenderScene(int width, int height) {
  Layout(width, height);
  renderer_.BeginFrame(viewport_x_, 0, viewport_width_, viewport_height_, camera_);
  const double extent = std::max(2.0, camera_.distance);
  renderer_.DrawGrid(std::ceil(extent), extent > 8 ? 1.0 : 0.25);
  if (model_) {
    (void)ForwardKinematics(*model_, *data_, q_);
    view_.Draw(renderer_, *model_, *data_);
  }
}

}  // namespace sketchmimic::ui
