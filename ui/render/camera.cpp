#include "render/camera.hpp"

#include <algorithm>
#include <cmath>

namespace sketchmimic::ui {

Eigen::Vector3d OrbitCamera::Forward() const {
  return -Eigen::Vector3d(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw), std::sin(pitch));
}

Eigen::Vector3d OrbitCamera::Eye() const { return target - distance * Forward(); }

Eigen::Matrix4f OrbitCamera::View() const {
  const Eigen::Vector3d f = Forward();
  Eigen::Vector3d right = f.cross(Eigen::Vector3d::UnitZ());
  if (right.norm() < 1e-9) right = Eigen::Vector3d::UnitX();
  right.normalize();
  const Eigen::Vector3d up = right.cross(f);
  const Eigen::Vector3d eye = Eye();
  Eigen::Matrix4d v = Eigen::Matrix4d::Identity();
  v.block<1, 3>(0, 0) = right.transpose();
  v.block<1, 3>(1, 0) = up.transpose();
  v.block<1, 3>(2, 0) = -f.transpose();
  v(0, 3) = -right.dot(eye);
  v(1, 3) = -up.dot(eye);
  v(2, 3) = f.dot(eye);
  return v.cast<float>();
}

Eigen::Matrix4f OrbitCamera::Projection(double aspect) const {
  const double near_plane = std::max(1e-3, distance * 0.01), far_plane = distance * 100.0 + 100.0;
  const double f = 1.0 / std::tan(0.5 * fov_y);
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  if (orthographic) {
    // Depth from behind the eye too: nothing near the target is clipped.
    const double h = distance / f, n = -far_plane, d = far_plane;
    p(0, 0) = 1.0 / (h * aspect);
    p(1, 1) = 1.0 / h;
    p(2, 2) = -2.0 / (d - n);
    p(2, 3) = -(d + n) / (d - n);
    p(3, 3) = 1.0;
    return p.cast<float>();
  }
  p(0, 0) = f / aspect;
  p(1, 1) = f;
  p(2, 2) = (far_plane + near_plane) / (near_plane - far_plane);
  p(2, 3) = 2.0 * far_plane * near_plane / (near_plane - far_plane);
  p(3, 2) = -1.0;
  return p.cast<float>();
}

Ray OrbitCamera::PixelRay(double x, double y, int width, int height) const {
  const double aspect = static_cast<double>(width) / std::max(1, height);
  const double ndc_x = 2.0 * (x + 0.5) / width - 1.0;
  const double ndc_y = 1.0 - 2.0 * (y + 0.5) / height;
  const double t = std::tan(0.5 * fov_y);
  const Eigen::Vector3d f = Forward();
  Eigen::Vector3d right = f.cross(Eigen::Vector3d::UnitZ());
  if (right.norm() < 1e-9) right = Eigen::Vector3d::UnitX();
  right.normalize();
  const Eigen::Vector3d up = right.cross(f);
  if (orthographic) {
    // Parallel rays, from far behind the eye so that nothing is missed.
    const Eigen::Vector3d across = distance * t * (right * (ndc_x * aspect) + up * ndc_y);
    return Ray{Eye() + across - f * (distance * 100.0), f};
  }
  const Eigen::Vector3d dir = (f + right * (ndc_x * t * aspect) + up * (ndc_y * t)).normalized();
  return Ray{Eye(), dir};
}

Eigen::Vector3d OrbitCamera::Project(const Eigen::Vector3d& world, int width, int height) const {
  const Eigen::Matrix4f vp = Projection(static_cast<double>(width) / std::max(1, height)) * View();
  const Eigen::Vector4f c = vp * Eigen::Vector4f(static_cast<float>(world.x()), static_cast<float>(world.y()),
                                                 static_cast<float>(world.z()), 1.0f);
  const double w = c.w();
  if (w <= 1e-9) return Eigen::Vector3d(-1e9, -1e9, -1.0);
  return Eigen::Vector3d((c.x() / w * 0.5 + 0.5) * width, (0.5 - c.y() / w * 0.5) * height, c.z() / w);
}

void OrbitCamera::Orbit(double dx, double dy) {
  yaw -= dx * 0.008;
  pitch = std::clamp(pitch + dy * 0.008, -1.55, 1.55);
}

void OrbitCamera::Pan(double dx, double dy, int height) {
  const Eigen::Vector3d f = Forward();
  Eigen::Vector3d right = f.cross(Eigen::Vector3d::UnitZ());
  if (right.norm() < 1e-9) right = Eigen::Vector3d::UnitX();
  right.normalize();
  const Eigen::Vector3d up = right.cross(f);
  const double scale = 2.0 * distance * std::tan(0.5 * fov_y) / std::max(1, height);
  target += (-dx * right + dy * up) * scale;
}

void OrbitCamera::Zoom(double steps) { distance = std::clamp(distance * std::pow(0.88, steps), 0.05, 500.0); }

void OrbitCamera::LookAlong(const Eigen::Vector3d& direction) {
  const Eigen::Vector3d f = direction.normalized();
  pitch = std::clamp(std::asin(std::clamp(-f.z(), -1.0, 1.0)), -1.5707, 1.5707);
  if (std::hypot(f.x(), f.y()) > 1e-9) yaw = std::atan2(-f.y(), -f.x());
}

void OrbitCamera::Fit(const Eigen::Vector3d& centre, double radius) {
  target = centre;
  distance = std::max(0.1, radius / std::sin(0.5 * fov_y) * 1.05);
}

}  // namespace sketchmimic::ui
