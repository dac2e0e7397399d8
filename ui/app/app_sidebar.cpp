// The sidebar: its frame (a draggable edge, panels kept inside it) laying
// out the panels (free functions, panels/panels.hpp), and the EditorActions
// the file-opening panels ask of the editor.
#include <imgui.h>
#include <imgui_internal.h>

#include <algorithm>
#include <functional>

#include "app/app.hpp"
#include "core/text.hpp"
#include "panels/panels.hpp"

namespace sketchmimic::ui {

void App::PanelSidebar() {
  // The sidebar's right edge can be dragged (its width is kept while the
  // window is resized); labels get a share of it, at least 130 px.
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(vp->Pos);
  ImGui::SetNextWindowSize(ImVec2(static_cast<float>(sidebar_width_), vp->Size.y));
  ImGui::SetNextWindowSizeConstraints(ImVec2(240.0f, vp->Size.y), ImVec2(std::max(240.0f, 0.5f * vp->Size.x), vp->Size.y));
  // The scrollbar is always there: the panels' width (and so their wrapping)
  // does not change when a result makes them taller than the window.
  ImGui::Begin("sketchmimic", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_AlwaysVerticalScrollbar);
  const int width = static_cast<int>(ImGui::GetWindowWidth());
  if (width != sidebar_width_) {
    sidebar_width_ = width;
    sidebar_chosen_ = true;
  }
  ImGui::PushItemWidth(-std::max(130.0f, 0.38f * sidebar_width_));
  // A panel whose widgets reach past the sidebar's edge is cut off there.
  widgets_.BeginSidebar();
  const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
  const PanelContext ctx = Context();
  const auto panel = [&](const char* name, const std::function<void()>& draw) {
    ImGuiWindow* window = ImGui::GetCurrentWindow();
    const float before = window->DC.CursorMaxPos.x;
    window->DC.CursorMaxPos.x = window->DC.CursorStartPos.x;
    draw();
    if (window->DC.CursorMaxPos.x > right + 0.5f) {
      widgets_.clipped().push_back(StrFormat("the %s panel runs %.0f px past the sidebar's edge", name,
                                   window->DC.CursorMaxPos.x - right));
    }
    window->DC.CursorMaxPos.x = std::max(before, window->DC.CursorMaxPos.x);
  };
  panel("Robot", [&] { PanelRobot(ctx, *this); });
  if (state_.model()) {
    panel("Mimicked points", [&] { PanelPoints(ctx, *this); });
    panel("Optimizer", [&] { PanelSolver(ctx); });
    panel("Collisions", [&] { PanelCollision(ctx, ShownPose()); });
    panel("Playback", [&] { PanelPlayback(ctx); });
    panel("Music", [&] { PanelMusic(ctx, *this); });
    panel("Pins", [&] { PanelPins(ctx); });
    panel("Takes", [&] { PanelTakes(ctx); });
    panel("Result", [&] { PanelMetrics(ctx); });
    panel("View", [&] { PanelView(ctx); });
    panel("Files", [&] { PanelExport(ctx, *this); });
  }
  widgets_.EndSidebar();
  ImGui::PopItemWidth();
  ImGui::End();
  PanelPlots(ctx, static_cast<float>(plots_height_));
  if (state_.model()) {
    mocap_.Draw(state_, [this] { return PointWorld(state_.doc().active_point); },
                [this](const std::string& m) { SetMessage(m, true); });
  }
}

void App::LoadRobotInBackground(const std::string& urdf_path) { StartLoad(library_.LoadRobot(urdf_path, "")); }

void App::LoadSceneInBackground(const std::string& path) { StartLoad(library_.LoadScene(path)); }

std::string App::Loading() const { return library_.Busy(); }

void App::BrowseScene(bool save) {
  if (save) {
    browser_.Open("Save scene", "scene", ShippedDir("assets/scenes"), {".scene.json"}, true, "sketch.scene.json",
                  [this](const std::string& p) {
                    const Status s = SaveScene(p);
                    SetMessage(s.ok() ? "saved " + p : s.message(), !s.ok());
                    return s;
                  });
    return;
  }
  browser_.Open("Open scene", "scene", ShippedDir("assets/scenes"), {".scene.json"}, false, "",
                [this](const std::string& p) {
                  StartLoad(library_.LoadScene(p));  // loads in the background; its errors come as a message
                  return Status::Ok();
                });
}

}  // namespace sketchmimic::ui
