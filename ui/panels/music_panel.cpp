// The Music panel (issue 27, item 8): load a sound file onto the timeline,
// where it starts, and the beat grid a typed tempo makes.
#include <imgui.h>

#include <algorithm>
#include <filesystem>
#include <future>

#include "panels/panels.hpp"

namespace sketchmimic::ui {

// Decodes off the UI thread; the browser stays open with the error when the
// file is not audio, and the document changes only once it decoded.
void BrowseMusic(EditorActions& app, EditorState& state) {
  auto decoded = std::make_shared<std::shared_ptr<const DecodedAudio>>();
  app.browser().OpenAsync(
      "Load music", "audio", ShippedDir("assets/audio"), {".wav", ".flac", ".ogg", ".opus", ".aiff", ".mp3"}, false,
      "",
      [decoded](const std::string& path) {
        return std::async(std::launch::async, [decoded, path]() -> Status {
                 auto d = DecodeAudio(path);
                 if (!d.ok()) return d.status();
                 *decoded = std::move(*d);
                 return Status::Ok();
               }).share();
      },
      [decoded, &state](const std::string& path, const Status& s) {
        if (s.ok()) state.SetAudio(path, *decoded);
      });
}

void PanelMusic(const PanelContext& ctx, EditorActions& app) {
  if (!ctx.widgets.PanelHeader("Music", false)) return;
  EditorState& state = ctx.state;
  const SceneAudio& audio = state.doc().audio;
  const AudioTrack& track = state.audio();
  if (audio.file_resolved.empty()) {
    ImGui::TextDisabled("no music on the timeline");
  } else {
    const std::string name = std::filesystem::path(audio.file_resolved).filename().string();
    if (const DecodedAudio* a = track.audio()) {
      ImGui::TextWrapped("%s: %.1f s, %d Hz, %d ch", name.c_str(), a->clip.duration(), a->clip.sample_rate,
                         a->clip.channels);
    } else if (!track.error().empty()) {
      ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1, 0.45f, 0.4f, 1));
      ImGui::TextWrapped("%s", track.error().c_str());
      ImGui::PopStyleColor();
    } else {
      ImGui::TextDisabled("%s: decoding...", name.c_str());
    }
  }
  if (!audio.file_resolved.empty()) {
    if (!ctx.music.error().empty()) {
      ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1, 0.45f, 0.4f, 1));
      ImGui::TextWrapped("%s", ctx.music.error().c_str());
      ImGui::PopStyleColor();
    } else {
      ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
      if (ctx.music.sounding()) {
        ImGui::TextWrapped("sound: %s; the music sets the robot's clock", ctx.music.device().c_str());
      } else {
        ImGui::TextWrapped("plays with the robot at x1 (silent at other speeds)");
      }
      ImGui::PopStyleColor();
    }
  }
  if (ctx.widgets.FlowButton(audio.file_resolved.empty() ? "Load music..." : "Other music...", true)) {
    BrowseMusic(app, state);
  }
  ctx.widgets.Remember("load music");
  if (!audio.file_resolved.empty() && ctx.widgets.FlowButton("Remove music", false)) state.SetAudio("", nullptr);
  // Where it starts, and the beat grid: typed or dragged, one undo step each.
  Document& doc = state.edit();
  bool commit = false;
  float offset = static_cast<float>(doc.audio.offset);
  ImGui::SetNextItemWidth(std::max(60.0f, ImGui::GetContentRegionAvail().x * 0.45f));
  if (ImGui::DragFloat("starts at (s)", &offset, 0.01f, -600.0f, 600.0f, "%.3f")) doc.audio.offset = offset;
  commit |= ImGui::IsItemDeactivatedAfterEdit();
  ctx.widgets.Remember("music starts at");
  float bpm = static_cast<float>(doc.audio.beats.bpm);
  ImGui::SetNextItemWidth(std::max(60.0f, ImGui::GetContentRegionAvail().x * 0.45f));
  if (ImGui::InputFloat("beats/min (0: off)", &bpm, 0.0f, 0.0f, "%.2f")) {
    doc.audio.beats.bpm = bpm <= 0.0f ? 0.0 : std::clamp(static_cast<double>(bpm), 1.0, 1000.0);
  }
  commit |= ImGui::IsItemDeactivatedAfterEdit();
  ctx.widgets.Remember("beats per minute");
  if (doc.audio.beats.on()) {
    float phase = static_cast<float>(doc.audio.beats.phase);
    ImGui::SetNextItemWidth(std::max(60.0f, ImGui::GetContentRegionAvail().x * 0.45f));
    if (ImGui::DragFloat("a beat at (s)", &phase, 0.005f, -600.0f, 600.0f, "%.3f")) doc.audio.beats.phase = phase;
    commit |= ImGui::IsItemDeactivatedAfterEdit();
    ctx.widgets.Remember("beat phase");
  }
  if (commit) state.CommitEdit();
  if (!audio.file_resolved.empty()) {
    ImGui::Checkbox("play while drawing", &ctx.view.music_while_drawing);
    ctx.widgets.Remember("play while drawing");
    if (ImGui::IsItemHovered()) {
      ImGui::SetTooltip("while you draw a stroke the music plays from the timeline's start: draw to the beat");
    }
  }
}

}  // namespace sketchmimic::ui
