// The panels: free functions over one PanelContext (panel_context.hpp), each
// drawing its part with ImGui and editing the document through the editor
// state (an edit is committed once, as one undo step). The panels that open
// files and load robots also take the EditorActions App implements. App's
// sidebar (app/app_sidebar.cpp) lays them out.
#pragma once

#include "panels/editor_actions.hpp"
#include "panels/panel_context.hpp"

namespace sketchmimic::ui {

// [SECTION] The sidebar (file_panels.cpp, panels.cpp, panels_collision.cpp, panels_view.cpp, stroke_timing.cpp)
/// The robot menu (robots, a URDF, the examples), undo and redo, the joint sliders.
void PanelRobot(const PanelContext& ctx, EditorActions& app);
/// The mimicked points and their strokes' timing; importing a sketch CSV or a BVH.
void PanelPoints(const PanelContext& ctx, EditorActions& app);
/// Exports (trajectory, path), scenes and screenshots.
void PanelExport(const PanelContext& ctx, EditorActions& app);
/// A folder of the shipped files ("robots", "assets/scenes"): where a file browser's Examples goes.
std::string ShippedDir(const char* sub);
/// The file browser a Files panel's trajectory button opens: `format` csv,
/// json, ros or ros1, sampled at `rate_hz`, written off the UI thread.
void BrowseTrajectoryExport(EditorActions& app, const std::string& format, double rate_hz);
/// The music on the timeline (music_panel.cpp): load, remove, where it starts, the beat grid.
void PanelMusic(const PanelContext& ctx, EditorActions& app);
/// Pose pins of the active point: pin at the playhead (P), each pin's sample,
/// time and outcome, removal (pins_panel.cpp).
void PanelPins(const PanelContext& ctx);
/// Takes of the active point: new, switch, compare, delete (takes_panel.cpp).
void PanelTakes(const PanelContext& ctx);
/// Pins the active point at the playhead (P): a message says what it did or why not.
void PinAtPlayhead(const PanelContext& ctx);
/// The file browser for music: decoded off the UI thread, a file that is not
/// audio refused in the browser, the music put on the timeline once decoded.
void BrowseMusic(EditorActions& app, EditorState& state);
/// The weights, tempo, quality, control points, limit scale and jerk limits; the solve's progress.
void PanelSolver(const PanelContext& ctx);
/// Self-collision, the floor, the margin, the obstacles (new ones at the
/// active point in the pose on screen, `pose`) and the allowed contacts.
void PanelCollision(const PanelContext& ctx, const RobotData& pose);
/// Play, loop, speed and the time slider (red where a pair comes within the margin).
void PanelPlayback(const PanelContext& ctx);
/// A marker named "marker N" at the playhead (M), one undo step.
void AddMarkerAtPlayhead(const PanelContext& ctx);
/// The result's figures, its verdict and its warnings.
void PanelMetrics(const PanelContext& ctx);
/// Plots on or off, the view presets, the projection and the onion skin.
void PanelView(const PanelContext& ctx);
/// The stroke edit toggle, its falloff, the active stroke's timing graph and its timing clean-up.
void PanelStrokeEditing(const PanelContext& ctx);
/// The active stroke's timing smoothed (SmoothStrokeTiming), one undoable edit; false when there is none.
bool SmoothActiveStrokeTiming(EditorState& state, double strength);

// [SECTION] Beside the viewport (panels_view.cpp, timeline.cpp)
/// The plots under the viewport, `height` px tall.
void PanelPlots(const PanelContext& ctx, float height);
/// The timeline strip between the viewport and the plots, `height` px tall.
void PanelTimeline(const PanelContext& ctx, int height);
void PanelMessageLog(const PanelContext& ctx);  ///< F4
void PanelShortcuts(const PanelContext& ctx);   ///< F1
/// Looks from a preset (the 1, 3, 7 and 9 keys); says why not along a plane facing the camera.
void ViewPreset(const PanelContext& ctx, Viewport::Preset preset);

}  // namespace sketchmimic::ui
