#include "panels/dialogs.hpp"

#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <filesystem>

#include "state/autosave.hpp"
#include "io/bvh_io.hpp"

namespace sketchmimic::ui {

namespace fs = std::filesystem;

Status MocapDialog::Open(const std::string& path) {
  auto motion = ReadBvh(path);
  if (!motion.ok()) return motion.status();
  if (path != path_) placed_ = false;
  motion_ = std::make_unique<BvhMotion>(std::move(motion).value());
  path_ = path;
  joint_ = std::clamp(joint_, 0, static_cast<int>(motion_->joints.size()) - 1);
  popup_ = true;
  return Status::Ok();
}

void MocapDialog::Draw(EditorState& state, const std::function<std::optional<Eigen::Vector3d>()>& point_position,
                       const std::function<void(const std::string&)>& report) {
  if (!motion_) return;
  if (popup_) {
    ImGui::OpenPopup("Map motion capture");
    popup_ = false;
  }
  if (!ImGui::BeginPopupModal("Map motion capture", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  const Document& doc = state.doc();
  const RobotModel& model = *state.model();
  ImGui::Text("%s: %d frames at %.0f Hz", fs::path(path_).filename().string().c_str(), motion_->num_frames(),
              1.0 / motion_->frame_time);
  const std::string target = doc.active_point >= 0 ? model.links()[doc.points[doc.active_point].point.link].name
                                                   : std::string("(pick a point on the robot first)");
  ImGui::Text("onto the active point: %s", target.c_str());
  if (ImGui::BeginCombo("BVH joint", motion_->joints[joint_].name.c_str())) {
    for (int j = 0; j < static_cast<int>(motion_->joints.size()); ++j) {
      if (ImGui::Selectable(motion_->joints[j].name.c_str(), j == joint_)) joint_ = j;
    }
    ImGui::EndCombo();
  }
  ImGui::SliderInt("first frame", &first_frame_, 0, motion_->num_frames() - 2);
  float scale = static_cast<float>(placement_.scale);
  if (ImGui::InputFloat("metres per unit", &scale, 0.001f, 0.01f, "%.4f") && scale > 0) placement_.scale = scale;
  ImGui::TextDisabled(placed_ ? "placed like the previous import from this file"
                              : "Y-up to Z-up; the joint's first position is put at the point");
  ImGui::BeginDisabled(doc.active_point < 0);
  if (ImGui::Button("Import")) {
    if (!placed_) {
      // Place the motion so this joint starts where the robot point is now.
      const Eigen::Vector3d at = point_position().value_or(Eigen::Vector3d::Zero());
      const Eigen::Vector3d start = motion_->Positions(first_frame_)[joint_];
      placement_.translation = at - placement_.scale * (placement_.rotation * start);
      placed_ = true;
    }
    auto sketch = BvhJointSketch(*motion_, motion_->joints[joint_].name, placement_, first_frame_);
    if (sketch.ok()) {
      Document& edit = state.edit();
      edit.SetStroke(edit.active_point, *sketch);
      state.CommitEdit();
    } else {
      report(sketch.status().message());
    }
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button("Close")) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
}

RestoreChoice DrawRestorePopup(const std::string& autosave_path, bool& open_request) {
  if (open_request) {
    ImGui::OpenPopup("Restore the last session?");
    open_request = false;
  }
  if (!ImGui::BeginPopupModal("Restore the last session?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    return RestoreChoice::kNone;
  }
  std::error_code ec;
  const auto when = fs::last_write_time(autosave_path, ec);
  const std::string closed_by = Autosave::ClosedBy(autosave_path);
  if (closed_by.empty()) {
    ImGui::TextUnformatted("sketchmimic did not close normally last time.");
  } else {
    ImGui::Text("sketchmimic was closed by %s last time, with edits not saved to a scene.", closed_by.c_str());
  }
  if (!ec) {
    const auto age = std::chrono::duration_cast<std::chrono::minutes>(fs::file_time_type::clock::now() - when).count();
    ImGui::Text("Its scene was autosaved %lld minute%s ago.", static_cast<long long>(age), age == 1 ? "" : "s");
  }
  ImGui::TextDisabled("%s", autosave_path.c_str());
  RestoreChoice choice = RestoreChoice::kNone;
  if (ImGui::Button("Restore")) {
    ImGui::CloseCurrentPopup();
    choice = RestoreChoice::kRestore;
  }
  ImGui::SameLine();
  if (ImGui::Button("Discard")) {
    ImGui::CloseCurrentPopup();
    choice = RestoreChoice::kDiscard;
  }
  ImGui::EndPopup();
  return choice;
}

}  // namespace sketchmimic::ui
