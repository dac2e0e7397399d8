// Replays input events through the real window (or the headless context) for
// tests: mouse moves, presses and drags with their own timestamps, keys,
// waits for the solver, screenshots and exports. One command per line:
//
//   wait SECONDS                      move X Y            down|up [left|right|middle]
//   drag X1 Y1 X2 Y2 SECONDS          key NAME            a tap: down and up within one frame
//                                     (space, enter, f, delete, escape, home, ctrl+z, ctrl+shift+z, ctrl+y)
//   hold NAME SECONDS                 the key held down for SECONDS (then released)
//   frame_rate FPS                    frames of 1/FPS s of virtual time from now on (default 60)
//   stroke LINK SECONDS DX DY [DX DY ...]   press on LINK's origin on screen, move through
//                                     the offsets (pixels from there) over SECONDS, release
//   wait_solve [TIMEOUT_SECONDS]      set alpha|beta|gamma|control_points|limit_scale|jerk_limits VALUE
//   view color speed|binding   view plot speed|phase|clearance   view joints position|acceleration
//   pause_at SECONDS                  playback paused at that time (screenshots independent of solve speed)
//   screenshot FILE                   export FILE [csv|json|ros|ros1] [RATE_HZ]     export_path FILE
//   save_scene FILE   open_scene FILE   open_robot FILE   expect_result   quit
//   point LINK [X Y Z]   (adds a mimicked point)     import_sketch FILE   (stroke of the active point)
//   expect_smooth_solve          during the last wait_solve at least two frames were drawn and
//                                none took half the wait (the UI did not block on the solver)
//   expect_fails open_scene|import_sketch|open_bvh|open_robot|export FILE TEXT...
//                                the operation fails with TEXT in its message, the document unchanged
//   expect alpha|beta|gamma|control_points|limit_scale|jerk_limits|playing|shortcuts VALUE    a setting,
//                                or playback (0 or 1); expect jerk_limited 0|1 (the result), expect
//                                max_velocity VALUE (the result's worst velocity ratio is at most VALUE)
//   expect_robot NAME   expect_status TEXT...|none (the solve state line)   undo
//   expect_message TEXT...            the message box contains TEXT
//   expect_points N   expect_restore_offer   expect_no_restore_offer   restore_autosave   discard_autosave
//   drag_slider NAME FROM TO SECONDS [held]  drag the slider whose label starts with NAME (alpha, beta,
//                                     gamma) from FROM to TO (fractions of its width) with the left button;
//                                     held: the button stays down (the next drag_slider goes on, up ends it)
//   wait_previews N [TIMEOUT]         frames go on until N live results were shown since the press
//   expect_previews N                 at least N live results were shown during the last drag_slider
//                                     (prints how many per second of real time)
//   expect_timeline TEMPO ALIGN longest|shortest   the document's tempo (relative|sketch) and
//                                     alignment (hold|stretch|trim), and the result's sketch lasts as
//                                     long as the longest or the shortest drawn stroke
//   expect_view front|side|top|any perspective|orthographic   the camera looks along +y, -x or down
//   set onion N                       onion skin with N poses (0: off)
//   set export_range 0|1              exports and videos of the loop range only (Files panel)
//   video FILE [plots]                Files > Video...: frames go on until it is written
//   expect_time T|inrange|sketch F [IN OUT|none]   the robot is shown at T s (1e-4), inside the loop
//                                     range, or where the sketch's clock is at F of its length (1 %);
//                                     the loop range is [IN, OUT] (none: no range)
//   key left|right                    the arrow keys (frame stepping on the timeline)
//   set edit_stroke 0|1               stroke editing   grab_stroke FRACTION DX DY SECONDS  drag the active
//                                     stroke by its sample at FRACTION of its length
//   drag_handle K DX SECONDS          drag the timing graph's handle K (1..8) sideways by DX pixels
//   expect_grown 0|1                  the result's stage 1 started from an earlier path
//   expect_plot TEXT|moving           the plotted joint's name contains TEXT, or it moves most
//   expect_stroke_samples N           the active point's stroke has at least N samples (drags report
//                                     the pointer every 8 ms of virtual time, as a mouse does)
//   take new|use NAME|compare NAME|off|delete NAME   the Takes panel's buttons (the active point's takes)
//   expect_takes N [ACTIVE]           the active point has N takes, ACTIVE shown   expect_compare
//   set simulate 0|1                  replay each certified result in MuJoCo (the Result panel's toggle)
//   expect_replay tracked|rejected|none   the shown result's replay: tracked, not tracked, or none
//                                     (prints its summary; wait_solve waits for it)
//
// Time is virtual (1/60 s per frame unless frame_rate says otherwise; ImGui's
// frame time follows it), so strokes and key repeats happen the same on any
// machine; waiting for the solver uses real time. Keys go through the same
// InputQueue as the window's events.
#pragma once

#include <deque>
#include <sstream>
#include <string>
#include <vector>

#include "core/status.hpp"
#include "platform/input_queue.hpp"

struct ImGuiIO;

namespace sketchmimic::ui {

class App;

class ScriptPlayer {
 public:
  static Expected<ScriptPlayer> Load(const std::string& path);
  /// Where the script's key events go (the platform's queue).
  void set_input(InputQueue* input) { input_ = input; }

  /// Applies this frame's input to io and runs any commands due. Call after
  /// the platform's ImGui frame setup and before ImGui::NewFrame.
  void BeforeFrame(App& app, ImGuiIO& io);
  /// The virtual clock (seconds); the real one (the input queue's) after real_input.
  double now() const { return real_input_ && input_ ? input_->Now() : now_; }
  /// After the frame: sleeps out frame_sleep, then steps the virtual clock.
  void AdvanceClock() {
    SleepOutTheFrame();
    now_ = real_input_ && input_ ? input_->Now() : now_ + frame_step_;
  }
  bool finished() const { return finished_; }
  /// Non-empty if a command failed; the process should exit non-zero.
  const std::string& error() const { return error_; }

 private:
  struct Command {
    int line = 0;
    std::string text;
  };
  /// Runs one command; false if it spans frames (the next ones wait).
  bool Step(App& app, ImGuiIO& io, const Command& c);
  void Fail(const Command& c, const std::string& why);
  void Report(const Command& c, const Status& s);
  // One handler per command (script.cpp's table maps the words to them).
  bool CmdWait(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdMove(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdDown(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdDrag(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdStroke(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdKey(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdHold(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdFrameRate(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdExpect(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdExpectRobot(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdExpectStatus(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdUndo(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  /// The GLFW codes of "ctrl+shift+z" (modifiers first); empty if a name is unknown.
  std::vector<int> KeyCodes(const ImGuiIO& io, const std::string& name) const;
  bool CmdWaitSolve(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdSet(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdView(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdObstacle(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdExpectMessage(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdExpectNoMessage(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdPauseAt(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdScreenshot(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdExport(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdExportPath(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdSaveScene(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdOpenScene(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdOpenRobot(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdPoint(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdImportSketch(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdExpectSmoothSolve(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdExpectFails(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdExpectRestoreOffer(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdExpectNoRestoreOffer(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdRestoreAutosave(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdDiscardAutosave(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdExpectPoints(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdExpectNoClipping(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdExpectResult(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdExpectMusicSync(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdSmoothTiming(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdPin(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdDragObstacle(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdExpectObstacle(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdExpectPin(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdQuit(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  // script_takes.cpp
  bool CmdTake(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdExpectTakes(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdExpectCompare(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdExpectReplay(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdVideo(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  // script_stance.cpp
  bool CmdStance(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdExpectBalance(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  // script_real.cpp: input from outside (xdotool under Xvfb).
  bool CmdRealInput(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdFrameSleep(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdWriteLinkPosition(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdWriteWidgetPosition(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdWriteStrokePosition(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdWaitFile(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool WaitingFile();  ///< A wait_file still waiting (fails the script at its timeout).
  bool WaitingVideo(App& app);  ///< A video still recording (fails the script if it was not written).
  bool WaitingInput();  ///< A wait_input still waiting (fails the script at its timeout).
  bool CmdWaitInput(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  void SleepOutTheFrame();
  // script_live.cpp: the live slider.
  bool CmdDragSlider(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdExpectPreviews(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdWaitPreviews(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool WaitingPreviews(App& app);  ///< A wait_previews still waiting (fails the script at its timeout).
  bool CmdExpectDrawingFits(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdMoveToSlider(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdType(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdDialog(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdDialogChoose(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdExpectDialog(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdExpectStrokeSamples(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdExpectTimeline(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdExpectView(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdExpectTime(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdGrabStroke(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdDragHandle(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdExpectGrown(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdExpectTimeAware(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdWaitStatus(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  bool CmdExpectPlot(App& app, ImGuiIO& io, const Command& c, std::istringstream& in);
  /// set tempo 0|1 (relative, sketch), set align 0|1|2 (hold, stretch, trim); false for other names.
  bool SetTimeline(App& app, const std::string& name, double value);
  std::pair<float, float> MotionAt(double t) const;  ///< Position along the drag's waypoints.
  void PushPointerSamples();                         ///< The drag's moves since the last frame.
  double last_pointer_time_ = -1.0;
  int previews_at_drag_ = 0;
  int previews_wanted_ = 0;  // wait_previews
  int waiting_previews_line_ = 0;
  std::string status_wanted_;  // wait_status
  double drag_real_start_ = 0.0;

  std::string source_;
  std::deque<Command> commands_;
  double now_ = 0.0;
  int video_line_ = 0;  ///< The video command being recorded (0: none).
  bool real_input_ = false;          ///< real_input: the pointer and the clock are the real ones.
  double frame_sleep_ms_ = 0.0;      ///< frame_sleep: the least a frame lasts.
  double frame_started_real_ = 0.0;  ///< Steady clock at BeforeFrame.
  std::string waited_file_;          ///< wait_file's file, while it waits.
  double file_deadline_ = 0.0;
  int waited_file_line_ = 0;
  double input_deadline_ = -1.0;     ///< wait_input: until the input queue is empty, or this (steady clock).
  int waited_input_line_ = 0;
  // Mouse state applied every frame.
  float mouse_x_ = -1, mouse_y_ = -1;
  bool down_[3] = {false, false, false};
  InputQueue* input_ = nullptr;
  std::vector<std::pair<double, std::vector<int>>> releases_;  // held keys and when they go up
  double frame_step_ = 1.0 / 60.0;
  // Multi-frame commands.
  double wait_until_ = -1;
  double real_deadline_ = -1;
  bool waiting_solve_ = false;
  double last_frame_real_ = -1;
  double solve_max_frame_ms_ = 0;
  int solve_frames_ = 0;
  double solve_wait_start_ = 0;  // real seconds
  double solve_wait_ms_ = 0;
  std::vector<std::pair<double, std::pair<float, float>>> motion_;  // timed waypoints of a drag
  double motion_start_ = 0;
  bool release_after_motion_ = false;
  bool finished_ = false;
  std::string error_;
};

}  // namespace sketchmimic::ui
