// Orbit camera around a target point, z up (the robots' convention).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace sketchmimic::ui {

struct Ray {
  Eigen::Vector3d origin;
  Eigen::Vector3d direction;  ///< Unit length.
};

struct OrbitCamera {
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  double distance = 5.0;
  double yaw = -1.5707963267948966;  ///< Around z; -pi/2 looks along +y (the XZ plane face on).
  double pitch = 0.25;               ///< Elevation above the horizon.
  double fov_y = 0.7;                ///< Radians.
  /// Parallel projection: the view shows a window of the height a perspective
  /// view has at the target (so toggling keeps the target's scale).
  bool orthographic = false;

  Eigen::Vector3d Eye() const;
  Eigen::Vector3d Forward() const;  ///< Unit vector from the eye to the target.
  Eigen::Matrix4f View() const;
  Eigen::Matrix4f Projection(double aspect) const;
  /// Ray through a pixel (x right, y down, in [0, width) x [0, height)).
  Ray PixelRay(double x, double y, int width, int height) const;
  /// Projects a world point to pixels; z is NDC depth, negative w means behind.
  Eigen::Vector3d Project(const Eigen::Vector3d& world, int width, int height) const;

  void Orbit(double dx_pixels, double dy_pixels);
  void Pan(double dx_pixels, double dy_pixels, int height);
  void Zoom(double wheel_steps);
  /// Frames a bounding sphere, keeping the viewing direction.
  void Fit(const Eigen::Vector3d& centre, double radius);
  /// Looks along `direction` (need not be unit), keeping target and distance.
  void LookAlong(const Eigen::Vector3d& direction);
};

}  // namespace sketchmimic::ui
