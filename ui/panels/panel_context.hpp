// What the panels draw from and edit: the editor state, the view settings,
// what the panels remember between frames, the widgets with their rules, the
// message line, playback and the viewport. Panels are free functions over
// one PanelContext (panels.hpp); App builds it once per frame.
#pragma once

#include <cstdint>
#include <vector>

#include "panels/widgets.hpp"
#include "robot/robot_data.hpp"
#include "sketch/sketch.hpp"
#include "state/editor_state.hpp"
#include "state/messages.hpp"
#include "state/music_player.hpp"
#include "state/playback.hpp"
#include "state/reach_shells.hpp"
#include "state/result_view.hpp"
#include "viewport/viewport.hpp"

namespace sketchmimic::ui {

/// How the user looks at the result: the editor's choices outside the
/// document (neither undone nor saved in a scene).
struct ViewSettings {
  bool show_plots = true;
  bool color_by_binding = false;      ///< Executed paths coloured by the binding limit instead of speed.
  bool phase_plane = false;           ///< First plot: the phase plane instead of the tip speed.
  bool clearance_plot = false;        ///< First plot: the closest pair's distance against time.
  bool speed_at_sketch_tempo = true;  ///< The speed plot's robot speeds scaled to the sketch's duration.
  bool joint_derivatives = false;     ///< Joint plots: acceleration and jerk instead of position and velocity.
  int joint_plot = 0;                 ///< The joint the plots show,
  bool joint_plot_chosen = false;     ///< picked by the user (else: the one that moves most).
  bool show_balance = true;           ///< A standing robot's support polygon, centre of mass and ZMP.
  bool balance_plot = false;          ///< First plot: the ZMP's margin against time (a standing robot).
  bool onion_skin = false;            ///< Ghosted poses at regular times along the motion.
  int onion_poses = 6;
  bool show_shortcuts = false;    ///< The shortcut list (F1).
  bool show_timings = false;      ///< Frame time and solve latency (F3).
  bool show_message_log = false;  ///< The message log (F4).
  float export_rate_hz = 250.0f;
  /// Trajectory exports and videos cover the loop range only (when one is set).
  bool export_range_only = false;
  /// The music plays from its start on the sketch's clock while a stroke is drawn.
  bool music_while_drawing = true;
};

/// What panels keep between frames that is neither a document value nor a view setting.
struct PanelMemory {
  bool add_point = false;                       ///< The next press on the robot adds a point.
  const ResultView* auto_joint_view = nullptr;  ///< The result the plotted joint was last chosen for,
  uint64_t auto_joint_revision = 0;             ///< and its revision.
  char joint_filter[64] = "";                   ///< The joint combo's filter.
  int allow_a = 0, allow_b = 0;  ///< The Collisions panel's new allowed contact (indices into its name list).
  int stance_link = 0;           ///< Its link to stand on next (an index into the links not stood on).
  float smooth_timing = 0.3f;    ///< The stroke timing clean-up's strength.
  bool snap_pins = true;         ///< A pin made at the playhead lands on the nearest beat (with a beat grid).
  /// The stroke timing editor's drag: the stroke and its handles when it began.
  struct Retime {
    int handle = 0;  ///< The handle dragged (1..8), 0: none.
    Sketch original;
    std::vector<double> from, to;
  } retime;
};

struct PanelContext {
  EditorState& state;
  ViewSettings& view;
  PanelMemory& memory;
  Widgets& widgets;
  MessageBoard& messages;
  Playback& playback;
  Viewport& viewport;
  ReachShells& reach;
  Eigen::VectorXd& hand_pose;  ///< The joint sliders: the pose shown without a result.
  const MusicPlayer& music;    ///< The music's sound: its device, or why there is none.
};

}  // namespace sketchmimic::ui
