// The sidebar's widgets with the house's rules (issue 27, items 3 and 6):
// sliders over document values that type a value on double-click without
// jumping it, and layout helpers that keep every panel inside the sidebar
// and say what a frame cut off. Also where scripts find a widget on screen.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "state/editor_state.hpp"

namespace sketchmimic::ui {

class Widgets {
 public:
  /// What a document slider did this frame: moved by a drag (a live
  /// preview), or an edit to commit (released after a drag, or typed).
  struct SliderEdit {
    bool moved = false, committed = false;
  };
  /// A panel's header; `view panels open` (OpenAllPanels) opens every one next frame.
  bool PanelHeader(const char* label, bool default_open);
  void OpenAllPanels() { open_all_panels_ = true; }
  /// A button that goes on the line of the one before when it fits there (else on the next).
  bool FlowButton(const char* label, bool first, bool small = false);
  /// The label to give a combo showing `preview`: its own where the choice
  /// fits beside it; else the label goes on a line of its own above a combo
  /// as wide as the panel (`storage` holds the hidden label).
  const char* FitCombo(const char* label, const char* preview, std::string& storage);
  /// A slider over a document value. A click's value is committed once the
  /// double-click time has passed (CommitPendingClick), unless a second click
  /// makes the slider a text field (the clicks' jump undone). The slider
  /// shows value * scale (lo, hi and format in those units: mm for m, say);
  /// the value taken back by a double-click is the document's own, exactly.
  SliderEdit EditSlider(const char* label, double& value, float lo, float hi, const char* format, int flags = 0,
                        double scale = 1.0);
  /// Commits a click's value once no second click came.
  void CommitPendingClick(EditorState& state);

  /// Records the last ImGui item's rectangle under `label` (WidgetRect).
  void Remember(const char* label);
  void Remember(const std::string& label, const Eigen::Vector4d& rect) { rects_[label] = rect; }
  /// Screen rectangle (pixels) of the widget drawn last whose label starts
  /// with `prefix`; false if none was drawn.
  bool Rect(const std::string& prefix, Eigen::Vector4d* rect) const;

  /// What this frame cut off (panels past the sidebar's edge, combos too narrow for their choice).
  std::vector<std::string>& clipped() { return clipped_; }
  const std::vector<std::string>& clipped() const { return clipped_; }
  /// The start of a frame's sidebar: nothing cut off yet; the end: panels open as they were.
  void BeginSidebar() { clipped_.clear(); }
  void EndSidebar() { open_all_panels_ = false; }

 private:
  bool open_all_panels_ = false;
  std::vector<std::string> clipped_;
  std::map<std::string, Eigen::Vector4d> rects_;
  // Sliders are told apart by their ImGui ids (0: none).
  struct Clicks {
    unsigned pressed = 0;        ///< The slider pressed last,
    double pressed_time = -1e9;  ///< when (ImGui time),
    double pressed_value = 0.0;  ///< and its value before that press.
    unsigned pending = 0;        ///< A click's edit waiting for the double-click time,
    double pending_until = 0.0;  ///< until then.
    unsigned typing = 0;         ///< The slider being typed into (Ctrl+click or double-click).
    unsigned type_into = 0;      ///< The slider to open as a text field next frame.
  } clicks_;
};

}  // namespace sketchmimic::ui
