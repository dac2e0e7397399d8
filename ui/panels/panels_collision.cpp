// The Collisions panel: self-collision, the floor, the margin and the user's
// obstacles (boxes, spheres, cylinders, planes with numeric fields); the
// obstacles drawn in the viewport and the links within the margin in red.
#include <imgui.h>

#include <algorithm>
#include <cmath>

#include "panels/panels.hpp"
#include "collision/collision_world.hpp"
#include "collision/stance_contacts.hpp"
#include "core/text.hpp"
#include "solve/collision_check.hpp"
#include "robot/kinematics.hpp"

namespace sketchmimic::ui {

namespace {

Obstacle NewObstacle(CollisionShape::Kind kind, const std::vector<Obstacle>& existing, const Eigen::Vector3d& at) {
  Obstacle o;
  o.shape.kind = kind;
  o.shape.frame_from_shape.translation = at;
  switch (kind) {
    case CollisionShape::Kind::kBox: o.shape.box_size = Eigen::Vector3d(0.5, 0.5, 0.5); break;
    case CollisionShape::Kind::kSphere: o.shape.radius = 0.2; break;
    case CollisionShape::Kind::kCylinder: o.shape.radius = 0.15; o.shape.length = 0.5; break;
    case CollisionShape::Kind::kPlane: o.shape.normal = Eigen::Vector3d::UnitZ(); o.shape.offset = at.z(); break;
    default: break;
  }
  for (int n = 1;; ++n) {
    o.name = std::string(ShapeKindName(kind)) + " " + std::to_string(n);
    if (std::none_of(existing.begin(), existing.end(), [&](const Obstacle& e) { return e.name == o.name; })) break;
  }
  return o;
}

// A float3 field editing a double vector; true when an edit is committed.
bool Vector3Field(const char* label, Eigen::Vector3d& v, double min_value) {
  float f[3] = {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())};
  if (ImGui::InputFloat3(label, f, "%.3f")) {
    for (int i = 0; i < 3; ++i) v[i] = std::max(static_cast<double>(f[i]), min_value);
  }
  return ImGui::IsItemDeactivatedAfterEdit();
}

bool ScalarField(const char* label, double& v, double min_value) {
  float f = static_cast<float>(v);
  if (ImGui::InputFloat(label, &f, 0.0f, 0.0f, "%.3f")) v = std::max(static_cast<double>(f), min_value);
  return ImGui::IsItemDeactivatedAfterEdit();
}

bool EditObstacle(Obstacle& o, int index, double scene_margin) {
  using Kind = CollisionShape::Kind;
  bool changed = false;
  ImGui::PushID(index);
  ImGui::TextUnformatted(o.name.c_str());
  ImGui::SameLine();
  ImGui::TextDisabled("(%s)", ShapeKindName(o.shape.kind));
  if (o.shape.kind == Kind::kPlane) {
    Eigen::Vector3d n = o.shape.normal;
    if (Vector3Field("normal", n, -1e9) && n.norm() > 1e-9) {
      o.shape.normal = n.normalized();
      changed = true;
    } else if (n.norm() > 1e-9) {
      o.shape.normal = n.normalized();
    }
    changed |= ScalarField("offset (m)", o.shape.offset, -1e4);
  } else {
    changed |= Vector3Field("position (m)", o.shape.frame_from_shape.translation, -1e4);
    if (o.shape.kind == Kind::kBox) changed |= Vector3Field("size (m)", o.shape.box_size, 1e-3);
    if (o.shape.kind == Kind::kSphere || o.shape.kind == Kind::kCylinder || o.shape.kind == Kind::kCapsule) {
      changed |= ScalarField("radius (m)", o.shape.radius, 1e-3);
    }
    if (o.shape.kind == Kind::kCylinder || o.shape.kind == Kind::kCapsule) {
      changed |= ScalarField("length (m)", o.shape.length, 1e-3);
    }
  }
  // A margin of its own instead of the scene's (a glass case, a workpiece).
  bool own = o.margin.has_value();
  if (ImGui::Checkbox("own margin", &own)) {
    o.margin = own ? std::optional<double>(scene_margin) : std::nullopt;
    changed = true;
  }
  if (own) {
    ImGui::SameLine();
    ImGui::SetNextItemWidth(90);
    float mm = static_cast<float>(*o.margin * 1e3);
    if (ImGui::InputFloat("mm##margin", &mm, 0.0f, 0.0f, "%.0f")) o.margin = std::clamp(mm, 0.0f, 1000.0f) * 1e-3;
    changed |= ImGui::IsItemDeactivatedAfterEdit();
  }
  ImGui::PopID();
  return changed;
}

// Contacts the scene allows (a pen on its board, two hands on one club):
// listed with remove, and a new one from two names (links with collision
// geometry, the floor, the obstacles).
bool EditAllowedContacts(const PanelContext& ctx, CollisionSettings& c) {
  const RobotCollision* robot = ctx.state.robot_collision();
  const RobotModel* model = ctx.state.model();
  char header[64];
  std::snprintf(header, sizeof(header), "allowed contacts (%zu)###allowed", c.allowed.size());
  if (!robot || !model || !ImGui::TreeNode(header)) return false;
  bool changed = false;
  int remove = -1;
  for (size_t i = 0; i < c.allowed.size(); ++i) {
    ImGui::PushID(static_cast<int>(i));
    ImGui::Text("%s / %s", c.allowed[i].link_a.c_str(), c.allowed[i].link_b.c_str());
    ImGui::SameLine();
    if (ImGui::SmallButton("remove")) remove = static_cast<int>(i);
    ImGui::PopID();
  }
  if (remove >= 0) {
    ctx.messages.Set("checking " + c.allowed[remove].link_a + " / " + c.allowed[remove].link_b + " again (Ctrl+Z undoes)", false);
    c.allowed.erase(c.allowed.begin() + remove);
    changed = true;
  }
  std::vector<std::string> names;
  for (const LinkShapes& l : robot->shapes) names.push_back(model->links()[l.link].name);
  if (c.floor) names.push_back("floor");
  for (const Obstacle& o : c.obstacles) names.push_back(o.name);
  ctx.memory.allow_a = std::clamp(ctx.memory.allow_a, 0, std::max(0, static_cast<int>(names.size()) - 1));
  ctx.memory.allow_b = std::clamp(ctx.memory.allow_b, 0, std::max(0, static_cast<int>(names.size()) - 1));
  const auto combo = [&](const char* id, int& index) {
    ImGui::SetNextItemWidth(110);
    if (ImGui::BeginCombo(id, names.empty() ? "" : names[index].c_str())) {
      for (int k = 0; k < static_cast<int>(names.size()); ++k) {
        if (ImGui::Selectable(names[k].c_str(), k == index)) index = k;
      }
      ImGui::EndCombo();
    }
  };
  combo("##allow_a", ctx.memory.allow_a);
  ImGui::SameLine();
  combo("##allow_b", ctx.memory.allow_b);
  ImGui::SameLine();
  if (ImGui::SmallButton("allow") && !names.empty() && ctx.memory.allow_a != ctx.memory.allow_b) {
    c.allowed.push_back({names[ctx.memory.allow_a], names[ctx.memory.allow_b], "scene"});
    ctx.messages.Set(names[ctx.memory.allow_a] + " / " + names[ctx.memory.allow_b] + " may touch (not checked)", false);
    changed = true;
  }
  ImGui::TreePop();
  return changed;
}

// What the robot stands on (issue 29): the stance links, added from those
// with collision geometry ("feet" names the links resting on the floor), the
// soles' friction, the margin the ZMP keeps inside the support polygon, and
// whether stage 2 holds the balance rows. The polygon is drawn on the floor
// once the collision world has found the soles.
bool EditStance(const PanelContext& ctx, CollisionSettings& c) {
  const RobotCollision* robot = ctx.state.robot_collision();
  const RobotModel* model = ctx.state.model();
  StanceSettings& s = c.stance;
  char header[96];
  if (s.enabled()) {
    std::snprintf(header, sizeof(header), "standing on %zu link%s###stance", s.links.size(), s.links.size() == 1 ? "" : "s");
  } else {
    std::snprintf(header, sizeof(header), "standing: no (the root is fixed)###stance");
  }
  if (!robot || !model) return false;
  const bool open = ImGui::TreeNode(header);
  ctx.widgets.Remember("standing");
  if (!open) return false;
  bool changed = false;
  int remove = -1;
  for (size_t i = 0; i < s.links.size(); ++i) {
    ImGui::PushID(static_cast<int>(i));
    ImGui::TextUnformatted(s.links[i].c_str());
    ImGui::SameLine();
    if (ImGui::SmallButton("remove")) remove = static_cast<int>(i);
    ImGui::PopID();
  }
  if (remove >= 0) {
    ctx.messages.Set("no longer standing on " + s.links[remove] + " (Ctrl+Z undoes)", false);
    s.links.erase(s.links.begin() + remove);
    changed = true;
  }
  std::vector<std::string> names;
  for (const LinkShapes& l : robot->shapes) {
    const std::string& name = model->links()[l.link].name;
    if (l.link != model->root_link() && std::find(s.links.begin(), s.links.end(), name) == s.links.end()) {
      names.push_back(name);
    }
  }
  int& pick = ctx.memory.stance_link;
  pick = std::clamp(pick, 0, std::max(0, static_cast<int>(names.size()) - 1));
  // As wide as its longest name, leaving room for the two buttons beside it.
  const ImGuiStyle& style = ImGui::GetStyle();
  float widest = 120.0f;
  for (const std::string& n : names) {
    widest = std::max(widest, ImGui::CalcTextSize(n.c_str()).x + ImGui::GetFrameHeight() + 2.0f * style.FramePadding.x);
  }
  const float buttons = ImGui::CalcTextSize("stand on feet").x + 4.0f * style.FramePadding.x + 2.0f * style.ItemSpacing.x;
  ImGui::SetNextItemWidth(std::min(widest, std::max(120.0f, ImGui::GetContentRegionAvail().x - buttons)));
  if (ImGui::BeginCombo("##stance_link", names.empty() ? "" : names[pick].c_str())) {
    for (int k = 0; k < static_cast<int>(names.size()); ++k) {
      if (ImGui::Selectable(names[k].c_str(), k == pick)) pick = k;
    }
    ImGui::EndCombo();
  }
  ImGui::SameLine();
  if (ImGui::SmallButton("stand on") && !names.empty()) {
    s.links.push_back(names[pick]);
    changed = true;
  }
  ImGui::SameLine();
  const bool feet_pressed = ImGui::SmallButton("feet");
  ctx.widgets.Remember("feet");
  if (feet_pressed) {
    const std::vector<std::string> feet = LinksOnFloor(*model, robot->shapes, FloorObstacle(*model, robot->shapes));
    if (feet.empty()) {
      ctx.messages.Set("no link but the root rests on the floor in the neutral pose: nothing to stand on", true);
    } else if (feet != s.links) {
      s.links = feet;
      ctx.messages.Set("standing on " + Join(feet, ", ") + " (Ctrl+Z undoes)", false);
      changed = true;
    }
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("stand on the links that rest on the floor in the neutral pose");
  if (s.enabled()) {
    changed |= ScalarField("friction", s.friction, 0.01);
    s.friction = std::min(s.friction, 10.0);
    double mm = s.margin * 1e3;  // edited in place as the other fields are, committed when the field is left
    changed |= ScalarField("ZMP margin (mm)", mm, 0.0);
    s.margin = std::min(mm, 500.0) * 1e-3;
    changed |= ImGui::Checkbox("balance rows", &s.balance);
    if (ImGui::IsItemHovered()) {
      ImGui::SetTooltip("stage 2 keeps the ZMP inside the shrunk polygon and the soles' force in its friction cone;\n"
                        "off, the result is still judged on them (and is not feasible where they break)");
    }
  }
  ImGui::TreePop();
  return changed;
}

}  // namespace

void PanelCollision(const PanelContext& ctx, const RobotData& pose) {
  if (!ctx.widgets.PanelHeader("Collisions", true)) return;
  Document& doc = ctx.state.edit();
  CollisionSettings& c = doc.collision;
  bool changed = ImGui::Checkbox("self-collision", &c.self);
  ImGui::SameLine();
  changed |= ImGui::Checkbox("floor", &c.floor);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("the plane through the robot's base, perpendicular to gravity");
  changed |= ctx.widgets.EditSlider("margin (mm)", c.margin, 0.0f, 100.0f, "%.0f", 0, 1e3).committed;
  c.margin = std::clamp(c.margin, 0.0, 0.1);
  int remove = -1;
  for (size_t i = 0; i < c.obstacles.size(); ++i) {
    changed |= EditObstacle(c.obstacles[i], static_cast<int>(i), c.margin);
    ImGui::PushID(static_cast<int>(i));
    if (ImGui::SmallButton("remove")) remove = static_cast<int>(i);
    ImGui::PopID();
    ImGui::Separator();
  }
  if (remove >= 0) {
    const std::string name = c.obstacles[remove].name;
    ctx.messages.Set("removed " + name + " (Ctrl+Z brings it back)", false);
    c.obstacles.erase(c.obstacles.begin() + remove);
    std::erase_if(c.allowed, [&](const DisabledPair& p) { return p.link_a == name || p.link_b == name; });
    changed = true;
  }
  // New obstacles appear in front of the robot, at the active point when there is one.
  Eigen::Vector3d at(1.0, 0.0, 0.5);
  if (doc.active_point >= 0 && doc.active_point < static_cast<int>(doc.points.size())) {
    at = PointPosition(*ctx.state.model(), pose, doc.points[doc.active_point].point);
  }
  using Kind = CollisionShape::Kind;
  bool first = true;
  for (auto [label, kind] : {std::pair<const char*, Kind>{"+ box", Kind::kBox}, {"+ sphere", Kind::kSphere},
                             {"+ cylinder", Kind::kCylinder}, {"+ plane", Kind::kPlane}}) {
    if (ctx.widgets.FlowButton(label, first, /*small=*/true)) {
      c.obstacles.push_back(NewObstacle(kind, c.obstacles, at));
      changed = true;
    }
    first = false;
  }
  changed |= EditAllowedContacts(ctx, c);
  changed |= EditStance(ctx, c);
  const std::string error = ctx.state.collision_error();
  if (!error.empty()) ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "collisions unavailable: %s", error.c_str());
  if (changed) ctx.state.CommitEdit();
  const ResultView* view = ctx.state.view();
  if (view && view->result.metrics.clearance.checked) {
    const ClearanceReport& r = view->result.metrics.clearance;
    ImGui::PushStyleColor(ImGuiCol_Text, r.clear() ? ImVec4(0.5f, 0.9f, 0.5f, 1) : ImVec4(1, 0.4f, 0.4f, 1));
    ImGui::TextWrapped("%s", DescribeClearance(r).c_str());
    ImGui::PopStyleColor();
  }
}

}  // namespace sketchmimic::ui
