// Speed colour map shared by strokes, executed paths and the legend.
#pragma once

#include <Eigen/Core>
#include <algorithm>

#include "timing/binding.hpp"

namespace sketchmimic::ui {

/// Blue (slow) -> cyan -> green -> yellow -> red (fast), for v in [0, 1].
inline Eigen::Vector4f SpeedColor(double v, float alpha = 1.0f) {
  const float x = static_cast<float>(std::clamp(v, 0.0, 1.0)) * 4.0f;
  const Eigen::Vector3f stops[5] = {{0.15f, 0.35f, 1.0f}, {0.1f, 0.85f, 0.95f}, {0.2f, 0.9f, 0.3f},
                                    {0.98f, 0.9f, 0.15f}, {1.0f, 0.2f, 0.15f}};
  const int i = std::min(3, static_cast<int>(x));
  const float w = x - i;
  const Eigen::Vector3f c = (1.0f - w) * stops[i] + w * stops[i + 1];
  return Eigen::Vector4f(c.x(), c.y(), c.z(), alpha);
}

/// One colour per kind of binding limit (the executed path's "why slow" colouring).
inline Eigen::Vector4f BindingColor(LimitKind kind, float alpha = 1.0f) {
  switch (kind) {
    case LimitKind::kVelocity: return {0.25f, 0.55f, 1.0f, alpha};
    case LimitKind::kAcceleration: return {0.2f, 0.9f, 0.35f, alpha};
    case LimitKind::kJerk: return {0.95f, 0.35f, 0.95f, alpha};
    case LimitKind::kTorque: return {1.0f, 0.45f, 0.15f, alpha};
    case LimitKind::kBalance: return {0.15f, 0.85f, 0.85f, alpha};
    case LimitKind::kNone: break;
  }
  return {0.6f, 0.6f, 0.6f, alpha};
}

/// A standing robot's balance views: the support polygon on the floor (its
/// shrunk polygon dimmer), the centre of mass and the ZMP (the balance
/// limit's colour).
inline Eigen::Vector4f SupportColor(float alpha = 1.0f) { return {0.65f, 0.95f, 0.55f, alpha}; }
inline Eigen::Vector4f ComColor(float alpha = 1.0f) { return {1.0f, 0.55f, 0.8f, alpha}; }
inline Eigen::Vector4f ZmpColor(float alpha = 1.0f) { return BindingColor(LimitKind::kBalance, alpha); }

/// Distinct colours for mimicked points (marker and ghost).
inline Eigen::Vector4f PointColor(int index) {
  const Eigen::Vector4f palette[6] = {{1.0f, 0.85f, 0.2f, 1}, {0.9f, 0.3f, 0.9f, 1}, {0.3f, 0.9f, 0.9f, 1},
                                      {1.0f, 0.5f, 0.2f, 1},  {0.6f, 1.0f, 0.4f, 1}, {0.9f, 0.9f, 0.9f, 1}};
  return palette[index % 6];
}

}  // namespace sketchmimic::ui
