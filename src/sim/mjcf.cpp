#include "sim/mjcf.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <algorithm>
#include <map>
#include <sstream>

#include "core/text.hpp"
#include "robot/stance.hpp"

namespace sketchmimic {

namespace {

std::string Num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

std::string Vec(const Eigen::Vector3d& v) { return Num(v.x()) + " " + Num(v.y()) + " " + Num(v.z()); }

std::string Pose(const Transform& t) {
  const Eigen::Quaterniond q(t.rotation);
  return "pos=\"" + Vec(t.translation) + "\" quat=\"" + Num(q.w()) + " " + Num(q.x()) + " " + Num(q.y()) + " " +
         Num(q.z()) + "\"";
}

std::string Escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

// <inertial> with the principal axes computed here in double precision
// (MuJoCo's own fullinertia decomposition is iterative: 1.7e-7 relative
// torque error on the G1, 2e-15 with this).
std::string Inertial(const MassProperties& mp) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(0.5 * (mp.inertia_com + mp.inertia_com.transpose()));
  Eigen::Matrix3d axes = eig.eigenvectors();
  if (axes.determinant() < 0.0) axes.col(2) *= -1.0;
  const Eigen::Quaterniond q(axes);
  const Eigen::Vector3d principal = eig.eigenvalues().cwiseMax(0.0);
  return "<inertial pos=\"" + Vec(mp.com) + "\" quat=\"" + Num(q.w()) + " " + Num(q.x()) + " " + Num(q.y()) + " " +
         Num(q.z()) + "\" mass=\"" + Num(mp.mass) + "\" diaginertia=\"" + Vec(principal) + "\"/>\n";
}

// A plane's frame: z along its normal, the origin on it.
Transform PlaneFrame(const CollisionShape& s) {
  Transform t;
  t.rotation = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), s.normal.normalized()).toRotationMatrix();
  t.translation = s.normal.normalized() * s.offset;
  return t;
}

struct Builder {
  const RobotModel& model;
  const CollisionWorld& world;
  double margin;
  std::ostringstream assets, contacts, world_geoms;  // world_geoms: the obstacles'
  std::vector<std::ostringstream> body_geoms;  // per body: its links' geoms' XML
  Mjcf out;

  // One geom for shape `k` of object `o`, placed in its body's frame.
  void AddGeom(int o, int k) {
    const CollisionWorld::Object& obj = world.objects()[o];
    const CollisionShape& s = obj.shapes[k];
    const int id = static_cast<int>(out.geoms.size());
    out.geoms.push_back({o, k});
    Transform place = s.frame_from_shape;
    if (obj.link >= 0) {
      const Transform& body_from_link = model.links()[obj.link].body_from_link;
      place = body_from_link * s.frame_from_shape;
    }
    std::ostringstream g;
    g << "<geom name=\"g" << id << "\" contype=\"0\" conaffinity=\"0\" group=\"3\" ";
    switch (s.kind) {
      case CollisionShape::Kind::kSphere: g << "type=\"sphere\" size=\"" << Num(s.radius) << "\" "; break;
      case CollisionShape::Kind::kBox: g << "type=\"box\" size=\"" << Vec(0.5 * s.box_size) << "\" "; break;
      case CollisionShape::Kind::kCylinder:
        g << "type=\"cylinder\" size=\"" << Num(s.radius) << " " << Num(0.5 * s.length) << "\" ";
        break;
      case CollisionShape::Kind::kCapsule:
        g << "type=\"capsule\" size=\"" << Num(s.radius) << " " << Num(0.5 * s.length) << "\" ";
        break;
      case CollisionShape::Kind::kConvex: {
        assets << "<mesh name=\"m" << id << "\" vertex=\"";
        for (const Eigen::Vector3d& v : s.vertices) assets << Vec(v) << " ";
        assets << "\"/>\n";
        g << "type=\"mesh\" mesh=\"m" << id << "\" ";
        break;
      }
      case CollisionShape::Kind::kPlane:
        place = PlaneFrame(s);
        g << "type=\"plane\" size=\"0 0 1\" ";
        break;
    }
    g << Pose(place) << "/>\n";
    (obj.link < 0 ? world_geoms : body_geoms[obj.body]) << g.str();
  }

  void WriteBody(std::ostringstream& xml, int b, const std::vector<std::vector<int>>& children) {
    const Body& body = model.bodies()[b];
    const int dof = b - 1;
    const Joint& joint = model.joints()[body.joint];
    const DofLimits& l = model.limits()[dof];
    xml << "<body name=\"" << Escape(model.links()[joint.child_link].name) << "\" " << Pose(body.parent_from_joint)
        << ">\n";
    xml << Inertial(body.mass_properties);
    const bool slide = body.type == JointType::kPrismatic;
    const bool limited = body.type != JointType::kContinuous && std::isfinite(l.lower) && std::isfinite(l.upper);
    xml << "<joint name=\"" << Escape(model.DofName(dof)) << "\" type=\"" << (slide ? "slide" : "hinge")
        << "\" axis=\"" << Vec(body.axis) << "\" limited=\"" << (limited ? "true" : "false") << "\"";
    if (limited) xml << " range=\"" << Num(l.lower) << " " << Num(l.upper) << "\"";
    xml << " damping=\"" << Num(joint.damping) << "\" frictionloss=\"" << Num(joint.friction)
        << "\" armature=\"" << Num(l.armature) << "\"/>\n";
    xml << body_geoms[b].str();
    for (int c : children[b]) WriteBody(xml, c, children);
    xml << "</body>\n";
  }
};

// A checked pair of a stance link and the floor (a support plane).
bool IsSolePair(const RobotModel& model, const CollisionWorld& world, const Stance& stance,
                const CollisionWorld::Pair& pair) {
  const auto stance_link = [&](int o) {
    const int link = world.objects()[o].link;
    return link >= 0 && std::find(stance.links.begin(), stance.links.end(), link) != stance.links.end();
  };
  const auto floor = [&](int o) { return world.objects()[o].link < 0 && world.objects()[o].name == "floor"; };
  return (stance_link(pair.a) && floor(pair.b)) || (stance_link(pair.b) && floor(pair.a));
}

// The soles: a small sphere on each contact point, touching the stance's
// floor, colliding with it alone, with the stance's friction.
void AddSoles(const RobotModel& model, const Stance& stance, std::vector<std::ostringstream>& body_geoms,
              std::ostringstream& world_geoms, std::ostringstream& contacts) {
  Transform floor;
  floor.rotation.col(0) = stance.t1;
  floor.rotation.col(1) = stance.t2;
  floor.rotation.col(2) = stance.normal;
  floor.translation = stance.origin;
  world_geoms << "<geom name=\"stance_floor\" type=\"plane\" size=\"0 0 1\" contype=\"0\" conaffinity=\"0\" "
              << Pose(floor) << "/>\n";
  const double mu = stance.settings.friction;
  for (size_t k = 0; k < stance.contacts.size(); ++k) {
    const StanceContact& c = stance.contacts[k];
    const Link& link = model.links()[c.link];
    // The sphere's centre above the contact point, along the floor's normal at the standing pose.
    const Eigen::Vector3d centre = link.body_from_link * (c.offset + kSoleRadius * c.up);
    body_geoms[link.body] << "<geom name=\"sole" << k << "\" type=\"sphere\" size=\"" << Num(kSoleRadius)
                          << "\" contype=\"0\" conaffinity=\"0\" pos=\"" << Vec(centre) << "\"/>\n";
    contacts << "<pair geom1=\"sole" << k << "\" geom2=\"stance_floor\" condim=\"3\" solref=\"0.004 1\" friction=\"" << Num(mu)
             << " " << Num(mu) << " 0.005 0.0001 0.0001\"/>\n";
  }
}

}  // namespace

Expected<Mjcf> BuildMjcf(const RobotModel& model, const CollisionWorld& world, const MjcfOptions& options) {
  if (options.floating_base && !(model.bodies()[0].mass_properties.mass > 0.0)) {
    return InvalidInput(model.name() + ": the root link " + model.links()[model.root_link()].name +
                        " has no mass: it cannot float");
  }
  if (!model.has_inertials()) {
    return InvalidInput(model.name() + ": the robot has no <inertial> elements: there are no dynamics to simulate");
  }
  if (!(options.contact_margin >= 0.0 && options.contact_margin <= 1.0)) {
    return InvalidInput("the contact margin must be in [0, 1] m, got " + FormatNumber(options.contact_margin));
  }
  const bool pd = !options.kp.empty();
  if (pd && (static_cast<int>(options.kp.size()) != model.nq() || options.kd.size() != options.kp.size())) {
    return Internal("BuildMjcf: one kp and kd per degree of freedom");
  }
  if (!(options.timestep > 0.0 && options.timestep <= 0.1)) {
    return InvalidInput("the simulator's time step must be in (0, 0.1] s, got " + FormatNumber(options.timestep));
  }
  const Stance* stance = options.stance ? model.stance() : nullptr;
  if (options.stance && (!stance || !options.floating_base)) {
    return InvalidInput(model.name() + ": standing needs the robot's stance and a floating base");
  }
  const int nb = static_cast<int>(model.bodies().size());
  Builder b{model, world, options.contact_margin, {}, {}, {}, std::vector<std::ostringstream>(nb), {}};
  for (int o = 0; o < static_cast<int>(world.objects().size()); ++o) {
    for (int k = 0; k < static_cast<int>(world.objects()[o].shapes.size()); ++k) b.AddGeom(o, k);
  }
  // Explicit contact pairs: exactly the checked pairs, shape by shape.
  std::map<int, std::vector<int>> geoms_of;
  for (int g = 0; g < static_cast<int>(b.out.geoms.size()); ++g) geoms_of[b.out.geoms[g].object].push_back(g);
  for (int p = 0; p < static_cast<int>(world.pairs().size()); ++p) {
    const CollisionWorld::Pair& pair = world.pairs()[p];
    if (!options.floating_base && world.objects()[pair.a].body == 0 && world.objects()[pair.b].body == 0) {
      ++b.out.static_pairs;
      continue;
    }
    if (stance && IsSolePair(model, world, *stance, pair)) {
      ++b.out.sole_pairs;
      continue;
    }
    for (int ga : geoms_of[pair.a]) {
      for (int gb : geoms_of[pair.b]) {
        b.contacts << "<pair geom1=\"g" << ga << "\" geom2=\"g" << gb << "\" margin=\"" << Num(options.contact_margin)
                   << "\"/>\n";
        b.out.pairs.push_back({{std::min(ga, gb), std::max(ga, gb)}, p});
      }
    }
  }
  std::sort(b.out.pairs.begin(), b.out.pairs.end());
  if (stance) AddSoles(model, *stance, b.body_geoms, b.world_geoms, b.contacts);
  std::vector<std::vector<int>> children(nb);
  for (int i = 1; i < nb; ++i) children[model.bodies()[i].parent].push_back(i);
  std::ostringstream xml;
  const Eigen::Vector3d g = model.gravity();
  xml << "<mujoco model=\"" << Escape(model.name()) << "\">\n"
      << "<compiler angle=\"radian\" inertiafromgeom=\"false\" balanceinertia=\"false\" "
         // A massless body between two joints (a wrist's middle link) is legal URDF; MuJoCo wants mass in each.
         "boundmass=\"1e-9\" boundinertia=\"1e-12\"/>\n"
      << "<option timestep=\"" << Num(options.timestep) << "\" gravity=\"" << Vec(g) << "\""
      << (pd ? " integrator=\"implicit\"" : "") << "/>\n"
      << "<asset>\n" << b.assets.str() << "</asset>\n<worldbody>\n" << b.world_geoms.str();
  if (options.floating_base) {
    // The root link and what it carries on six free degrees of freedom.
    const int root_link = model.root_link();
    xml << "<body name=\"" << Escape(model.links()[root_link].name) << "\">\n<freejoint name=\"" << kFloatingBase
        << "\"/>\n" << Inertial(model.bodies()[0].mass_properties);
  }
  xml << b.body_geoms[0].str();
  for (int c : children[0]) b.WriteBody(xml, c, children);
  if (options.floating_base) xml << "</body>\n";
  xml << "</worldbody>\n<contact>\n" << b.contacts.str() << "</contact>\n<actuator>\n";
  for (int dof = 0; dof < model.nq(); ++dof) {
    const double e = model.limits()[dof].effort;
    if (pd) {
      xml << "<general name=\"" << Escape(model.DofName(dof)) << "\" joint=\"" << Escape(model.DofName(dof))
          << "\" gear=\"1\" gaintype=\"fixed\" gainprm=\"1\" biastype=\"affine\" biasprm=\"0 "
          << Num(-options.kp[dof]) << " " << Num(-options.kd[dof]) << "\"";
      if (std::isfinite(e)) xml << " forcelimited=\"true\" forcerange=\"" << Num(-e) << " " << Num(e) << "\"";
      xml << "/>\n";
      continue;
    }
    xml << "<motor name=\"" << Escape(model.DofName(dof)) << "\" joint=\"" << Escape(model.DofName(dof))
        << "\" gear=\"1\"";
    if (std::isfinite(e)) xml << " ctrllimited=\"true\" ctrlrange=\"" << Num(-e) << " " << Num(e) << "\"";
    xml << "/>\n";
  }
  xml << "</actuator>\n</mujoco>\n";
  b.out.xml = xml.str();
  return std::move(b.out);
}

MjcfPairs::MjcfPairs(const Mjcf& mjcf, const std::vector<std::string>& geom_names)
    : mjcf_(mjcf), index_(geom_names.size(), -1) {
  for (size_t g = 0; g < geom_names.size(); ++g) {
    const std::string& n = geom_names[g];
    if (n.size() < 2 || n[0] != 'g') continue;
    char* end = nullptr;
    const long k = std::strtol(n.c_str() + 1, &end, 10);
    if (end && *end == '\0' && k >= 0 && k < static_cast<long>(mjcf.geoms.size())) index_[g] = static_cast<int>(k);
  }
}

int MjcfPairs::Pair(int geom1, int geom2) const {
  const int n = static_cast<int>(index_.size());
  if (geom1 < 0 || geom2 < 0 || geom1 >= n || geom2 >= n || index_[geom1] < 0 || index_[geom2] < 0) return -1;
  const std::pair<int, int> key{std::min(index_[geom1], index_[geom2]), std::max(index_[geom1], index_[geom2])};
  const auto it = std::lower_bound(mjcf_.pairs.begin(), mjcf_.pairs.end(), std::make_pair(key, -1));
  return it != mjcf_.pairs.end() && it->first == key ? it->second : -1;
}

}  // namespace sketchmimic
