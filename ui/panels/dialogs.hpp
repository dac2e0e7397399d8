// The editor's modal dialogs: mapping a motion-capture joint onto a mimicked
// point, and offering to restore a session that did not exit cleanly.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "state/editor_state.hpp"
#include "sketch/mocap.hpp"

namespace sketchmimic::ui {

/// BVH import: the file, the joint mapped, its first frame and the placement.
class MocapDialog {
 public:
  /// Reads a BVH file and opens the dialog; the reader's message on failure.
  Status Open(const std::string& path);
  /// Draws the dialog while open. `point_position` gives the active point's
  /// world position now (where an unplaced motion starts). Errors go to `report`.
  void Draw(EditorState& state, const std::function<std::optional<Eigen::Vector3d>()>& point_position,
            const std::function<void(const std::string&)>& report);

 private:
  std::unique_ptr<BvhMotion> motion_;
  std::string path_;
  BvhPlacement placement_;
  bool placed_ = false;  ///< Translation fixed by a first import from this file.
  int joint_ = 0, first_frame_ = 1;
  bool popup_ = false;
};

/// "Restore the last session?": Restore or Discard an orphaned autosave.
/// Returns which the user chose, if any, this frame.
enum class RestoreChoice { kNone, kRestore, kDiscard };
RestoreChoice DrawRestorePopup(const std::string& autosave_path, bool& open_request);

}  // namespace sketchmimic::ui
