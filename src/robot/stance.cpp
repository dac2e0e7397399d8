#include "robot/stance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "core/text.hpp"
#include "robot/contact_split.hpp"
#include "robot/kinematics.hpp"

namespace sketchmimic {

Status ValidateStanceSettings(const StanceSettings& s) {
  if (!(std::isfinite(s.friction) && s.friction > 0.0 && s.friction <= 10.0)) {
    return InvalidInput("the friction (--friction) must be in (0, 10], got " + FormatNumber(s.friction));
  }
  if (!(std::isfinite(s.margin) && s.margin >= 0.0 && s.margin <= 0.5)) {
    return InvalidInput("the ZMP margin (--zmp-margin) must be in [0, 0.5] m, got " + FormatNumber(s.margin));
  }
  std::set<std::string> seen;
  for (const std::string& l : s.links) {
    if (l.empty()) return InvalidInput("--stance names an empty link");
    if (!seen.insert(l).second) return InvalidInput("--stance names link '" + l + "' twice");
  }
  return Status::Ok();
}

namespace {

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// Andrew's monotone chain: the hull counter-clockwise, collinear points dropped.
std::vector<Eigen::Vector2d> Hull(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (p.size() < 3) return p;
  std::vector<Eigen::Vector2d> h(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && Cross(h[k - 1] - h[k - 2], p[i] - h[k - 2]) <= 1e-12) --k;
    h[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && Cross(h[k - 1] - h[k - 2], p[i] - h[k - 2]) <= 1e-12) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

double Area(const std::vector<Eigen::Vector2d>& poly) {
  double a = 0.0;
  for (size_t i = 0; i < poly.size(); ++i) a += Cross(poly[i], poly[(i + 1) % poly.size()]);
  return 0.5 * a;
}

// The convex polygon's half-planes moved inwards by `margin`, intersected:
// an edge whose shifted line no longer bounds the region is dropped.
std::vector<Eigen::Vector2d> Shrink(const std::vector<Eigen::Vector2d>& poly, double margin) {
  struct Line {
    Eigen::Vector2d n;  // outward unit normal
    double d;           // n . p <= d
  };
  std::vector<Line> lines;
  for (size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d e = poly[(i + 1) % poly.size()] - poly[i];
    const Eigen::Vector2d n = Eigen::Vector2d(e.y(), -e.x()).normalized();
    lines.push_back({n, n.dot(poly[i]) - margin});
  }
  // Intersect by clipping a big square against every half-plane (Sutherland-Hodgman).
  const double big = 1e3;
  std::vector<Eigen::Vector2d> out = {{-big, -big}, {big, -big}, {big, big}, {-big, big}};
  for (const Line& l : lines) {
    std::vector<Eigen::Vector2d> next;
    for (size_t i = 0; i < out.size(); ++i) {
      const Eigen::Vector2d& a = out[i];
      const Eigen::Vector2d& b = out[(i + 1) % out.size()];
      const double da = l.n.dot(a) - l.d, db = l.n.dot(b) - l.d;
      if (da <= 0.0) next.push_back(a);
      if ((da < 0.0 && db > 0.0) || (da > 0.0 && db < 0.0)) next.push_back(a + (b - a) * (da / (da - db)));
    }
    out = std::move(next);
    if (out.empty()) break;
  }
  return Hull(out);
}

// The soles on the floor and the legs' joint axes at the standing pose
// (the Stance's fields for robot/contact_split).
Status PoseTheLegs(const RobotModel& model, Stance& s) {
  RobotData data(model);
  SM_RETURN_IF_ERROR(ForwardKinematics(model, data, s.standing_pose));
  const int n = model.nq();
  s.dof_axis.assign(n, Eigen::Vector3d::Zero());
  s.dof_point.assign(n, Eigen::Vector3d::Zero());
  s.dof_prismatic.assign(n, false);
  for (int b = 1; b < static_cast<int>(model.bodies().size()); ++b) {
    if (!s.chain[b - 1]) continue;
    const Transform& pose = data.world_from_body[b];
    s.dof_axis[b - 1] = pose.rotation * model.bodies()[b].axis;
    s.dof_point[b - 1] = pose.translation;
    s.dof_prismatic[b - 1] = model.bodies()[b].type == JointType::kPrismatic;
  }
  s.sole.clear();
  s.contact_dofs.clear();
  for (size_t c = 0; c < s.contacts.size(); ++c) {
    const Eigen::Vector3d d = s.points[c] - s.origin;
    s.sole.emplace_back(d.dot(s.t1), d.dot(s.t2));
    std::vector<int> dofs;
    for (int b = model.links()[s.contacts[c].link].body; b > 0; b = model.bodies()[b].parent) dofs.push_back(b - 1);
    s.contact_dofs.push_back(std::move(dofs));
  }
  return Status::Ok();
}

}  // namespace

Expected<Stance> MakeStance(const RobotModel& model, const StanceSettings& settings, std::vector<int> links,
                            std::vector<StanceContact> contacts, std::vector<Eigen::Vector3d> points,
                            const Eigen::Vector3d& normal) {
  SM_RETURN_IF_ERROR(ValidateStanceSettings(settings));
  Stance s;
  s.settings = settings;
  s.links = std::move(links);
  s.contacts = std::move(contacts);
  s.points = std::move(points);
  s.normal = normal.normalized();
  const Eigen::Vector3d any = std::abs(s.normal.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  s.t1 = (any - any.dot(s.normal) * s.normal).normalized();
  s.t2 = s.normal.cross(s.t1);
  s.weight = model.TotalMass() * model.gravity().norm();
  s.standing_pose = model.NeutralConfiguration();
  s.chain.assign(model.nq(), false);
  for (int link : s.links) {
    for (int b = model.links()[link].body; b > 0; b = model.bodies()[b].parent) s.chain[b - 1] = true;
  }
  const std::string names = Join(settings.links, ", ");
  if (!(s.weight > 0.0)) {
    return InvalidInput(model.name() + ": a stance needs mass and gravity (the robot weighs nothing)");
  }
  if (s.points.empty()) return InvalidInput("the stance links (" + names + ") have no sole on the floor");
  // The floor through the lowest contact; the polygon of their projections.
  double height = std::numeric_limits<double>::infinity();
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : s.points) {
    height = std::min(height, p.dot(s.normal));
    mean += p;
  }
  mean /= static_cast<double>(s.points.size());
  const Eigen::Vector3d base = mean - (mean.dot(s.normal) - height) * s.normal;
  std::vector<Eigen::Vector2d> flat;
  for (const Eigen::Vector3d& p : s.points) flat.emplace_back((p - base).dot(s.t1), (p - base).dot(s.t2));
  std::vector<Eigen::Vector2d> hull = Hull(flat);
  if (hull.size() < 3 || Area(hull) < 1e-8) {
    return InvalidInput("the stance links (" + names + ") touch the floor along a line or at a point: no support "
                        "polygon (stand on more of a sole, or on two feet)");
  }
  std::vector<Eigen::Vector2d> shrunk = Shrink(hull, settings.margin);
  if (shrunk.size() < 3 || Area(shrunk) < 1e-10) {
    return InvalidInput("the support polygon of " + names + " is narrower than twice the margin " +
                        FormatNumber(settings.margin) + " m: nothing is left for the ZMP (lower --zmp-margin)");
  }
  // O: the shrunk polygon's vertex centroid (inside it: it is convex).
  Eigen::Vector2d o = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : shrunk) o += p;
  o /= static_cast<double>(shrunk.size());
  s.origin = base + o.x() * s.t1 + o.y() * s.t2;
  for (Eigen::Vector2d& p : hull) p -= o;
  for (Eigen::Vector2d& p : shrunk) p -= o;
  s.polygon = std::move(hull);
  s.shrunk = std::move(shrunk);
  for (size_t i = 0; i < s.shrunk.size(); ++i) {
    const Eigen::Vector2d e = s.shrunk[(i + 1) % s.shrunk.size()] - s.shrunk[i];
    const Eigen::Vector2d n = Eigen::Vector2d(e.y(), -e.x()).normalized();
    s.edge_normal.push_back(n);
    s.edge_offset.push_back(n.dot(s.shrunk[i]));
  }
  SM_RETURN_IF_ERROR(PoseTheLegs(model, s));
  return s;
}

ContactWrench AboutOrigin(const Stance& stance, const BaseWrench& base, const Eigen::Vector3d& base_origin) {
  ContactWrench w;
  w.force = base.force;
  w.moment = base.torque + (base_origin - stance.origin).cross(base.force);
  return w;
}

void BalanceRows(const Stance& stance, const ContactWrench& w, Eigen::Ref<Eigen::VectorXd> rows) {
  const double fn = w.force.dot(stance.normal);
  const double f1 = w.force.dot(stance.t1), f2 = w.force.dot(stance.t2);
  const double m1 = w.moment.dot(stance.t1), m2 = w.moment.dot(stance.t2);
  const double inv = 1.0 / stance.weight;
  const int ne = static_cast<int>(stance.edge_normal.size());
  for (int i = 0; i < ne; ++i) {
    const Eigen::Vector2d& e = stance.edge_normal[i];
    rows[i] = ((e.x() * -m2 + e.y() * m1) / stance.edge_offset[i] - fn) * inv;
  }
  const double mu = stance.settings.friction * std::cos(M_PI / 8.0);
  for (int k = 0; k < Stance::kFrictionRows; ++k) {
    const double th = k * M_PI / 4.0;
    rows[ne + k] = (f1 * std::cos(th) + f2 * std::sin(th) - mu * fn) * inv;
  }
}

Eigen::Vector2d Zmp(const Stance& stance, const ContactWrench& w) {
  const double fn = w.force.dot(stance.normal);
  if (!(fn > 0.0)) return Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
  return Eigen::Vector2d(-w.moment.dot(stance.t2), w.moment.dot(stance.t1)) / fn;
}

double BalanceRatio(const Stance& stance, const ContactWrench& w) {
  thread_local ContactSplit split;
  return SplitContactWrench(stance, w, split);
}

double ZmpFrictionRatio(const Stance& stance, const ContactWrench& w) {
  const double fn = w.force.dot(stance.normal);
  if (!(fn > 0.0)) return std::numeric_limits<double>::infinity();
  const Eigen::Vector2d p = Zmp(stance, w);
  double gauge = 0.0;
  for (size_t i = 0; i < stance.edge_normal.size(); ++i) {
    gauge = std::max(gauge, stance.edge_normal[i].dot(p) / stance.edge_offset[i]);
  }
  const double ft = std::hypot(w.force.dot(stance.t1), w.force.dot(stance.t2));
  return std::max(gauge, ft / (stance.settings.friction * fn));
}

double ShrunkMargin(const Stance& stance, const Eigen::Vector2d& p) {
  double inside = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < stance.edge_normal.size(); ++i) {
    inside = std::min(inside, stance.edge_offset[i] - stance.edge_normal[i].dot(p));
  }
  return inside;
}

Eigen::Vector3d FloorPoint(const Stance& stance, const Eigen::Vector2d& p) {
  return stance.origin + p.x() * stance.t1 + p.y() * stance.t2;
}

std::vector<bool> StanceChainJoints(const RobotModel& model) {
  if (!model.stance() || static_cast<int>(model.stance()->chain.size()) != model.nq()) {
    return std::vector<bool>(model.nq(), false);
  }
  return model.stance()->chain;
}

RobotModel WithStance(const RobotModel& model, std::shared_ptr<const Stance> stance) {
  RobotDescription d = model.description();
  d.stance = std::move(stance);
  return RobotModel(std::move(d));
}

Status StanceWrench(const RobotModel& model, RobotData& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                    const Eigen::Ref<const Eigen::VectorXd>& qd, const Eigen::Ref<const Eigen::VectorXd>& qdd,
                    ContactWrench& wrench, Eigen::VectorXd* tau) {
  if (!model.stance()) return Internal("StanceWrench: the model is not standing");
  BaseMotion base;  // the root held where the plan has it: the world's frame
  BaseWrench w;
  Eigen::VectorXd local;
  Eigen::VectorXd& out = tau ? *tau : local;
  out.resize(model.nq());
  SM_RETURN_IF_ERROR(FloatingInverseDynamics(model, data, base, q, qd, qdd, w, out));
  wrench = AboutOrigin(*model.stance(), w, Eigen::Vector3d::Zero());
  if (tau) {
    thread_local ContactSplit split;
    SplitContactWrench(*model.stance(), wrench, split);
    AddSoleForces(*model.stance(), split, *tau);
  }
  return Status::Ok();
}

}  // namespace sketchmimic
