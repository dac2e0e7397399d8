// The 3D viewport's controller: camera, hovering and picking the robot, and
// the press-and-drag gesture that draws a point's stroke (paper's interaction).
// It reads ImGui's input but draws nothing; app_render.cpp does.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "state/editor_state.hpp"
#include "platform/input_queue.hpp"
#include "state/playback.hpp"
#include "render/camera.hpp"
#include "state/robot_geometry.hpp"
#include "sketch/sketch.hpp"

namespace sketchmimic::ui {

class Viewport {
 public:
  /// The viewport's rectangle in the window (pixels, y down from the top).
  void SetRect(int x, int width, int height) {
    x_ = x;
    width_ = width;
    height_ = height;
  }
  int x() const { return x_; }
  int width() const { return width_; }
  int height() const { return height_; }

  /// Handles this frame's mouse input over the viewport. `data` holds the
  /// displayed pose (after ForwardKinematics). Drawing edits `state` and
  /// commits when the button is released.
  /// `samples`: the pointer's moves since the last frame, each with its time
  /// (a stroke records all of them, not one point per frame).
  void HandleMouse(EditorState& state, const RobotData& data, Playback& playback, double now, bool& add_point_mode,
                   const std::vector<InputQueue::PointerSample>& samples = {});

  /// Frames the robot (its geometry at `data`), the strokes and the result's motion.
  void Fit(const EditorState& state, const RobotData& data);
  /// Puts the camera where the user had it (a scene, a restored session):
  /// the grid follows the robot as in Fit, and no automatic fit moves the
  /// camera afterwards.
  void Restore(const OrbitCamera& saved, const EditorState& state, const RobotData& data);
  /// Looks at a robot from where it is read best: face on for a planar arm,
  /// from a three-quarter view otherwise; returns the drawing plane that suits it.
  DrawingPlane LookAt(const RobotModel& model, RobotData& data);

  /// View presets (numpad style): front (along +y), right side (along -x),
  /// top (down), or along the drawing plane's normal; target and distance kept.
  enum class Preset { kFront, kSide, kTop, kPlane };
  /// False (camera unchanged) for kPlane when the plane faces the camera.
  bool ViewFrom(Preset preset, DrawingPlane plane);

  /// Screen position (pixels, window coordinates) of a world point; nullopt off screen.
  std::optional<Eigen::Vector2d> Project(const Eigen::Vector3d& world) const;

  OrbitCamera camera;
  /// Stroke editing: a press within a few pixels of the active stroke grabs
  /// its nearest sample, and the drag moves it (and its neighbours, fading
  /// over `falloff` metres of the stroke) in the drawing plane, timing kept.
  bool edit_stroke = false;
  double falloff = 0.15;
  bool drawing() const { return gesture_ == Gesture::kDrawing; }
  bool editing() const { return gesture_ == Gesture::kEditing; }
  /// The obstacle being dragged (obstacle_drag.cpp), or -1.
  int dragged_obstacle() const { return gesture_ == Gesture::kObstacle ? dragged_obstacle_ : -1; }
  /// The sample grabbed (editing), or -1.
  int grabbed_sample() const { return gesture_ == Gesture::kEditing ? grabbed_ : -1; }
  const Sketch& live_stroke() const { return live_stroke_; }
  /// The frame clock's time of the drawn stroke's first sample (its t = 0).
  double stroke_start_time() const { return stroke_start_time_; }
  /// The plane the stroke being drawn lies in (valid while drawing).
  const Eigen::Vector3d& plane_point() const { return plane_point_; }
  const Eigen::Vector3d& plane_normal() const { return plane_normal_; }
  int hover_link() const { return hover_link_; }
  /// Height of the ground grid (below the robot's motion).
  double grid_z() const { return grid_z_; }
  bool camera_moved() const { return camera_moved_; }

 private:
  enum class Gesture { kNone, kOrbit, kPan, kDrawing, kEditing, kObstacle };
  /// The document obstacle (not a plane) whose bounding sphere the ray meets
  /// first, nearer than `before`; -1: none.
  int ObstacleUnderRay(const EditorState& state, const Ray& ray, double before) const;
  void StartObstacleDrag(EditorState& state, int obstacle, const Ray& ray);
  /// Where the drag goes on from: in the plane, or with Ctrl along its normal.
  void AnchorObstacleDrag(const EditorState& state, const Ray& ray);
  void ContinueObstacleDrag(EditorState& state, const Ray& ray);
  /// The active stroke's sample nearest the pointer on screen, within 10 px; -1 if none.
  int NearestStrokeSample(const EditorState& state, double mx, double my) const;
  /// The point whose marker is within a few pixels of (mx, my), nearest first; -1: none.
  int NearestPointMarker(const EditorState& state, const RobotData& data, double mx, double my) const;
  template <typename At>
  int NearestOnScreen(int n, const At& at, double mx, double my, double reach) const;
  void ContinueEdit(EditorState& state, const Ray& ray);
  /// The drawing plane's point under `ray` at `time` joins the live stroke
  /// (when it moved and is later than the last sample).
  void AddStrokeSample(const Ray& ray, double time);
  void StartStroke(EditorState& state, int link, const Eigen::Vector3d& world, const Eigen::Vector3d& offset,
                   double now, bool& add_point_mode);
  void ContinueGesture(EditorState& state, const Ray& ray, Playback& playback, double now);

  int x_ = 0, width_ = 1, height_ = 1;
  Gesture gesture_ = Gesture::kNone;
  bool frame_sample_ = true;  ///< This frame adds the pointer's own sample (HandleMouse).
  Sketch live_stroke_;
  Eigen::Vector3d plane_point_ = Eigen::Vector3d::Zero(), plane_normal_ = Eigen::Vector3d::UnitY();
  double stroke_start_time_ = 0.0;
  int hover_link_ = -1;
  bool camera_moved_ = false;  ///< The user moved the camera since the last fit.
  double grid_z_ = 0.0;
  int grabbed_ = -1;
  Sketch edit_original_;        ///< The stroke as it was when grabbed.
  Eigen::Vector3d grab_point_ = Eigen::Vector3d::Zero();
  int dragged_obstacle_ = -1;
  bool along_normal_ = false;   ///< Ctrl was held at the last anchor.
  bool normal_by_line_ = false; ///< The normal is followed on screen (else: it points at the eye, up the screen moves it).
  Eigen::Vector3d obstacle_original_ = Eigen::Vector3d::Zero(), anchor_centre_ = Eigen::Vector3d::Zero(),
                  anchor_hit_ = Eigen::Vector3d::Zero();
  double anchor_u_ = 0.0, anchor_y_ = 0.0, metres_per_pixel_ = 0.0;
};

/// The normal of the plane strokes are drawn (and obstacles dragged) in.
Eigen::Vector3d PlaneNormal(DrawingPlane plane, const OrbitCamera& camera);
/// Where a ray meets a plane; nullopt if parallel or behind its origin.
std::optional<Eigen::Vector3d> RayPlane(const Ray& ray, const Eigen::Vector3d& point, const Eigen::Vector3d& normal);

}  // namespace sketchmimic::ui
