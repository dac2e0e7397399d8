// A standing robot's balance in the viewport (issue 29): the support polygon
// on the floor and the polygon the ZMP keeps inside (dashed), the planned
// centre of mass (on the floor, under the robot) and ZMP over the motion,
// and both where the playhead is: the centre of mass at the shown pose with
// a drop line to the floor, the ZMP at the shown time.
#include <algorithm>
#include <cmath>

#include "app/app.hpp"
#include "panels/colors.hpp"
#include "render/gl.hpp"
#include "robot/kinematics.hpp"

namespace sketchmimic::ui {

namespace {

// Lifted off the floor so that the lines are not lost in it.
constexpr double kLift = 0.002;

std::vector<LinePoint> FloorLoop(const Stance& stance, const std::vector<Eigen::Vector2d>& polygon,
                                 const Eigen::Vector4f& color) {
  std::vector<LinePoint> line;
  for (const Eigen::Vector2d& p : polygon) {
    line.push_back({(FloorPoint(stance, p) + kLift * stance.normal).cast<float>(), color});
  }
  if (!line.empty()) line.push_back(line.front());
  return line;
}

// Dashes of about 1.5 cm along a closed loop, as segment pairs.
std::vector<LinePoint> Dashed(const std::vector<LinePoint>& loop) {
  std::vector<LinePoint> dashes;
  constexpr float kDash = 0.015f;
  for (size_t i = 0; i + 1 < loop.size(); ++i) {
    const Eigen::Vector3f a = loop[i].position, b = loop[i + 1].position;
    const int n = std::max(1, static_cast<int>((b - a).norm() / kDash));
    for (int k = 0; k < n; k += 2) {
      dashes.push_back({a + (b - a) * (static_cast<float>(k) / n), loop[i].color});
      dashes.push_back({a + (b - a) * (static_cast<float>(k + 1) / n), loop[i].color});
    }
  }
  return dashes;
}

// A trace over the motion, broken where it is undefined (a ZMP where the feet
// would lift), `to_floor` dropping each point onto the floor.
void DrawTrace(Renderer& renderer, const Stance& stance, const std::vector<Eigen::Vector3f>& points, bool to_floor,
               const Eigen::Vector4f& color) {
  std::vector<LinePoint> line;
  const Eigen::Vector3f n = stance.normal.cast<float>(), o = stance.origin.cast<float>();
  const auto flush = [&] {
    if (line.size() >= 2) renderer.DrawPolyline(line, 2.0f);
    line.clear();
  };
  for (const Eigen::Vector3f& p : points) {
    if (!p.allFinite()) {
      flush();
      continue;
    }
    const Eigen::Vector3f at = to_floor ? Eigen::Vector3f(p - n * n.dot(p - o)) : p;
    line.push_back({at + static_cast<float>(kLift) * n, color});
  }
  flush();
}

// The view's sample at time t (the last at or before it).
size_t SampleAt(const std::vector<float>& times, double t) {
  const auto it = std::upper_bound(times.begin(), times.end(), static_cast<float>(t));
  return it == times.begin() ? 0 : static_cast<size_t>(it - times.begin()) - 1;
}

}  // namespace

// The stance of the shown result, else the one the collision world found
// for the document (the polygon appears once the feet are named).
const Stance* App::ShownStance() const {
  if (const ResultView* view = state_.view(); view && view->stance) return view->stance.get();
  const std::shared_ptr<const CollisionWorld> world = state_.collision_world();
  return world && world->stance() ? world->stance().get() : nullptr;
}

void App::DrawStance(const RobotModel& model, const RobotData& data, double shown) {
  const Stance* stance = ShownStance();
  if (!view_.show_balance || !stance) return;
  renderer_.DrawPolyline(FloorLoop(*stance, stance->polygon, SupportColor(0.9f)), 2.5f);
  renderer_.DrawSegments(Dashed(FloorLoop(*stance, stance->shrunk, SupportColor(0.6f))), 1.5f);
  const float scale = static_cast<float>(0.008 * viewport_.camera.distance);
  const auto marker = [&](const Eigen::Vector3d& at, const Eigen::Vector4f& color, float size) {
    Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
    m.topLeftCorner<3, 3>() *= scale * size;
    m.topRightCorner<3, 1>() = at.cast<float>();
    renderer_.DrawMesh(marker_mesh_, m, color);
  };
  const ResultView* view = state_.view();
  const bool traced = view && view->stance.get() == stance && !view->com.empty();
  if (traced) {
    const float alpha = has_current_result() ? 0.9f : 0.4f;
    DrawTrace(renderer_, *stance, view->com, /*to_floor=*/true, ComColor(alpha));
    DrawTrace(renderer_, *stance, view->zmp, /*to_floor=*/false, ZmpColor(alpha));
    const size_t k = SampleAt(view->t, shown);
    if (k < view->zmp.size() && view->zmp[k].allFinite()) {
      marker(view->zmp[k].cast<double>() + kLift * stance->normal, ZmpColor(), 1.0f);
    }
  }
  // The centre of mass where the robot is drawn, and straight below it.
  if (model.TotalMass() <= 0.0) return;
  const Eigen::Vector3d com = CentreOfMass(model, data);
  const Eigen::Vector3d below = com - stance->normal * stance->normal.dot(com - stance->origin);
  marker(com, ComColor(), 1.2f);
  marker(below + kLift * stance->normal, ComColor(), 0.8f);
  renderer_.DrawSegments({{com.cast<float>(), ComColor(0.7f)}, {below.cast<float>(), ComColor(0.7f)}}, 1.5f);
}

}  // namespace sketchmimic::ui
