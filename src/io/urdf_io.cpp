#include "io/urdf_io.hpp"

#include <console_bridge/console.h>
#include <Eigen/Eigenvalues>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>
#include <set>

#include "core/guard.hpp"
#include "core/text.hpp"

namespace sketchmimic {

namespace fs = std::filesystem;

namespace {

// Collects what urdfdom reports through console_bridge while it parses.
class CapturingOutputHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) {
      if (!errors.empty()) errors += "; ";
      errors += text;
    }
  }
  std::string errors;
};

std::mutex& UrdfdomMutex() {
  static std::mutex mutex;
  return mutex;
}

Transform ToTransform(const urdf::Pose& pose) {
  Transform t;
  const Eigen::Quaterniond quat(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z);
  t.rotation = quat.normalized().toRotationMatrix();
  t.translation = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return t;
}

bool PoseFinite(const urdf::Pose& pose) {
  return std::isfinite(pose.position.x) && std::isfinite(pose.position.y) && std::isfinite(pose.position.z) &&
         std::isfinite(pose.rotation.x) && std::isfinite(pose.rotation.y) && std::isfinite(pose.rotation.z) &&
         std::isfinite(pose.rotation.w);
}

// Document order and line numbers of elements, from a first tinyxml2 pass.
struct XmlIndex {
  std::map<std::string, int> joint_order;
  std::map<std::string, int> joint_line;
  std::map<std::string, int> link_line;
};

// A readable description of a tinyxml2 error, e.g. "mismatched closing tag (element <link>)".
std::string DescribeXmlError(const tinyxml2::XMLDocument& doc) {
  std::string what;
  switch (doc.ErrorID()) {
    case tinyxml2::XML_ERROR_MISMATCHED_ELEMENT: what = "mismatched closing tag"; break;
    case tinyxml2::XML_ERROR_PARSING_ELEMENT: what = "malformed or unclosed element"; break;
    case tinyxml2::XML_ERROR_PARSING_ATTRIBUTE: what = "malformed attribute"; break;
    case tinyxml2::XML_ERROR_PARSING_TEXT: what = "malformed text"; break;
    case tinyxml2::XML_ERROR_PARSING_CDATA: what = "malformed CDATA"; break;
    case tinyxml2::XML_ERROR_PARSING_COMMENT: what = "unterminated comment"; break;
    case tinyxml2::XML_ERROR_PARSING_DECLARATION: what = "malformed declaration"; break;
    case tinyxml2::XML_ERROR_PARSING_UNKNOWN: what = "unknown markup"; break;
    case tinyxml2::XML_ERROR_EMPTY_DOCUMENT: what = "no XML content"; break;
    case tinyxml2::XML_ERROR_PARSING: what = "malformed XML"; break;
    default: what = doc.ErrorName(); break;
  }
  // tinyxml2's own text ends with the element it was in, e.g. "XMLElement name=link".
  const std::string full = doc.ErrorStr() ? doc.ErrorStr() : "";
  const size_t name = full.find("name=");
  if (name != std::string::npos) what += " (element <" + full.substr(name + 5) + ">)";
  return what;
}

// Numeric attributes URDF defines, by element: each must hold finite numbers
// (urdfdom drops some unparsable values silently, e.g. a mass of 1e400).
Status CheckNumbers(const tinyxml2::XMLElement* e, const std::string& source_name) {
  static const std::map<std::string, std::vector<const char*>> kNumeric = {
      {"mass", {"value"}},
      {"inertia", {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"}},
      {"origin", {"xyz", "rpy"}},
      {"axis", {"xyz"}},
      {"limit", {"lower", "upper", "velocity", "effort"}},
      {"dynamics", {"damping", "friction"}},
      {"box", {"size"}},
      {"cylinder", {"radius", "length"}},
      {"sphere", {"radius"}},
      {"mesh", {"scale"}},
  };
  for (; e; e = e->NextSiblingElement()) {
    const auto it = kNumeric.find(e->Name());
    if (it != kNumeric.end()) {
      for (const char* attr : it->second) {
        const char* text = e->Attribute(attr);
        if (!text) continue;
        const char* p = text;
        int count = 0;
        while (true) {
          while (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r') ++p;
          if (!*p) break;
          char* end = nullptr;
          errno = 0;
          const double v = std::strtod(p, &end);
          const std::string token(p, end && end > p ? end : p + std::strcspn(p, " \t\r\n"));
          if (end == p || !std::isfinite(v) || errno == ERANGE ||
              (*end && *end != ' ' && *end != '\t' && *end != '\n' && *end != '\r')) {
            return InvalidInput(source_name + ":" + std::to_string(e->GetLineNum()) + ": <" + e->Name() + " " + attr +
                                "=\"" + text + "\">: '" + token + "' is not a finite number");
          }
          p = end;
          ++count;
        }
        if (count == 0) {
          return InvalidInput(source_name + ":" + std::to_string(e->GetLineNum()) + ": <" + e->Name() + " " + attr +
                              "> is empty");
        }
      }
    }
    SM_RETURN_IF_ERROR(CheckNumbers(e->FirstChildElement(), source_name));
  }
  return Status::Ok();
}

Expected<XmlIndex> IndexXml(const std::string& xml, const std::string& source_name) {
  tinyxml2::XMLDocument doc;
  if (xml.find_first_not_of(" \t\r\n") == std::string::npos) return InvalidInput(source_name + ": file is empty");
  if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS) {
    return InvalidInput(source_name + ":" + std::to_string(doc.ErrorLineNum()) + ": XML error: " + DescribeXmlError(doc));
  }
  const tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
  if (!robot) return InvalidInput(source_name + ": no <robot> element (is this a URDF file?)");
  XmlIndex index;
  int order = 0;
  std::set<std::string> seen_links, seen_joints;
  std::map<std::string, std::pair<std::string, int>> child_of;  // link -> (joint, line)
  std::map<std::string, std::string> parent_of;                  // link -> parent link
  struct Use {
    std::string link;
    int line;
    std::string joint;
  };
  std::vector<Use> links_used;
  for (const tinyxml2::XMLElement* e = robot->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string tag = e->Name();
    const char* name = e->Attribute("name");
    if (tag == "joint") {
      if (!name) return InvalidInput(source_name + ":" + std::to_string(e->GetLineNum()) + ": <joint> has no name");
      if (!seen_joints.insert(name).second) {
        return InvalidInput(source_name + ":" + std::to_string(e->GetLineNum()) + ": duplicate joint name '" + name + "'");
      }
      index.joint_order[name] = order++;
      index.joint_line[name] = e->GetLineNum();
      const tinyxml2::XMLElement* parent = e->FirstChildElement("parent");
      const tinyxml2::XMLElement* child = e->FirstChildElement("child");
      const char* parent_link = parent ? parent->Attribute("link") : nullptr;
      const char* child_link = child ? child->Attribute("link") : nullptr;
      const std::string where = source_name + ":" + std::to_string(e->GetLineNum()) + ": joint '" + name + "'";
      if (!parent_link || !child_link) return InvalidInput(where + ": needs <parent link=...> and <child link=...>");
      if (std::string(parent_link) == child_link) {
        return InvalidInput(where + ": link '" + std::string(child_link) + "' is its own parent");
      }
      const auto [it, fresh] = child_of.emplace(child_link, std::make_pair(std::string(name), e->GetLineNum()));
      if (!fresh) {
        return InvalidInput(where + ": link '" + std::string(child_link) + "' is already the child of joint '" +
                            it->second.first + "' (line " + std::to_string(it->second.second) +
                            "); a URDF must be a tree (no link with two parents, no loops)");
      }
      parent_of[child_link] = parent_link;
      links_used.push_back({parent_link, e->GetLineNum(), name});
      links_used.push_back({child_link, e->GetLineNum(), name});
    } else if (tag == "link") {
      if (!name) return InvalidInput(source_name + ":" + std::to_string(e->GetLineNum()) + ": <link> has no name");
      if (!seen_links.insert(name).second) {
        return InvalidInput(source_name + ":" + std::to_string(e->GetLineNum()) + ": duplicate link name '" + name + "'");
      }
      index.link_line[name] = e->GetLineNum();
    }
  }
  if (seen_links.empty()) return InvalidInput(source_name + ": the robot has no <link>");
  SM_RETURN_IF_ERROR(CheckNumbers(robot->FirstChildElement(), source_name));
  for (const Use& u : links_used) {
    if (!seen_links.count(u.link)) {
      return InvalidInput(source_name + ":" + std::to_string(u.line) + ": joint '" + u.joint + "' refers to link '" +
                          u.link + "', which is not defined");
    }
  }
  // With one parent per link, a loop is a cycle of links without a root:
  // walk up from each link, colouring links done once they reach a root.
  std::map<std::string, int> state;  // 1: on the current walk, 2: reaches a root
  for (const auto& start : child_of) {
    std::vector<std::string> walk;
    std::string link = start.first;
    while (true) {
      int& st = state[link];
      if (st == 2) break;
      if (st == 1) {
        const auto& joint = child_of.at(link);
        return InvalidInput(source_name + ":" + std::to_string(joint.second) + ": joint '" + joint.first +
                            "' closes a loop through link '" + link + "'; a URDF must be a tree");
      }
      st = 1;
      walk.push_back(link);
      const auto up = parent_of.find(link);
      if (up == parent_of.end()) break;
      link = up->second;
    }
    for (const std::string& l : walk) state[l] = 2;
  }
  return index;
}

std::string Where(const std::string& source_name, const std::map<std::string, int>& lines, const std::string& name) {
  const auto it = lines.find(name);
  return it == lines.end() ? source_name : source_name + ":" + std::to_string(it->second);
}

Expected<Geometry> ConvertGeometry(const urdf::GeometrySharedPtr& geometry, const urdf::Pose& origin,
                                   const std::string& base_dir, const std::string& where) {
  if (!geometry) return InvalidInput(where + ": geometry missing");
  if (!PoseFinite(origin)) return InvalidInput(where + ": geometry origin is not finite");
  Geometry out;
  out.link_from_geometry = ToTransform(origin);
  switch (geometry->type) {
    case urdf::Geometry::MESH: {
      const auto* mesh = static_cast<const urdf::Mesh*>(geometry.get());
      out.kind = Geometry::Kind::kMesh;
      out.mesh_uri = mesh->filename;
      out.mesh_path = ResolveMeshUri(mesh->filename, base_dir);
      out.mesh_scale = Eigen::Vector3d(mesh->scale.x, mesh->scale.y, mesh->scale.z);
      if (!out.mesh_scale.allFinite()) return InvalidInput(where + ": mesh scale is not finite");
      break;
    }
    case urdf::Geometry::BOX: {
      const auto* box = static_cast<const urdf::Box*>(geometry.get());
      out.kind = Geometry::Kind::kBox;
      out.box_size = Eigen::Vector3d(box->dim.x, box->dim.y, box->dim.z);
      if (!out.box_size.allFinite() || (out.box_size.array() < 0.0).any()) {
        return InvalidInput(where + ": box size must be finite and non-negative");
      }
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto* cyl = static_cast<const urdf::Cylinder*>(geometry.get());
      out.kind = Geometry::Kind::kCylinder;
      out.radius = cyl->radius;
      out.length = cyl->length;
      if (!std::isfinite(out.radius) || !std::isfinite(out.length) || out.radius < 0.0 || out.length < 0.0) {
        return InvalidInput(where + ": cylinder radius and length must be finite and non-negative");
      }
      break;
    }
    case urdf::Geometry::SPHERE: {
      const auto* sphere = static_cast<const urdf::Sphere*>(geometry.get());
      out.kind = Geometry::Kind::kSphere;
      out.radius = sphere->radius;
      if (!std::isfinite(out.radius) || out.radius < 0.0) {
        return InvalidInput(where + ": sphere radius must be finite and non-negative");
      }
      break;
    }
  }
  return out;
}

Status ConvertInertial(const urdf::Inertial& inertial, const std::string& where, MassProperties& out) {
  const double values[] = {inertial.mass, inertial.ixx, inertial.ixy, inertial.ixz,
                           inertial.iyy, inertial.iyz, inertial.izz};
  for (double v : values) {
    if (!std::isfinite(v)) return InvalidInput(where + ": inertial has a non-finite value");
  }
  if (!PoseFinite(inertial.origin)) return InvalidInput(where + ": inertial origin is not finite");
  if (inertial.mass < 0.0) return InvalidInput(where + ": mass " + FormatNumber(inertial.mass) + " must be >= 0");
  Eigen::Matrix3d inertia;
  inertia << inertial.ixx, inertial.ixy, inertial.ixz, inertial.ixy, inertial.iyy, inertial.iyz, inertial.ixz,
      inertial.iyz, inertial.izz;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(inertia);
  const double scale = std::max(1e-12, inertia.cwiseAbs().maxCoeff());
  if (eig.eigenvalues().minCoeff() < -1e-9 * scale) {
    return InvalidInput(where + ": inertia tensor is not positive semi-definite (smallest eigenvalue " +
                        FormatNumber(eig.eigenvalues().minCoeff()) + ")");
  }
  const Transform frame = ToTransform(inertial.origin);
  out.mass = inertial.mass;
  out.com = frame.translation;
  out.inertia_com = frame.rotation * inertia * frame.rotation.transpose();
  return Status::Ok();
}

// A link of the URDF with its inertial and geometry (no body yet).
Expected<Link> ConvertLink(const urdf::Link& ulink, const std::string& where, const std::string& base_dir,
                           std::vector<std::string>& warnings) {
  Link link;
  link.name = ulink.name;
  if (ulink.inertial) {
    SM_RETURN_IF_ERROR(ConvertInertial(*ulink.inertial, where + ": link '" + ulink.name + "'", link.mass_properties));
    link.has_inertial = true;
  }
  for (const auto& visual : ulink.visual_array) {
    if (!visual) continue;
    auto geometry = ConvertGeometry(visual->geometry, visual->origin, base_dir, where + ": visual of link '" + ulink.name + "'");
    if (!geometry.ok()) return geometry.status();
    if (visual->material && visual->material->color.a > 0.0) {
      const urdf::Color& c = visual->material->color;
      geometry->rgba = Eigen::Vector4d(c.r, c.g, c.b, c.a);
      if (!geometry->rgba->allFinite()) geometry->rgba.reset();
    }
    link.visuals.push_back(*geometry);
  }
  for (const auto& collision : ulink.collision_array) {
    if (!collision) continue;
    auto geometry = ConvertGeometry(collision->geometry, collision->origin, base_dir,
                                    where + ": collision of link '" + ulink.name + "'");
    if (!geometry.ok()) return geometry.status();
    link.collisions.push_back(*geometry);
  }
  for (const Geometry& g : link.visuals) {
    if (g.kind == Geometry::Kind::kMesh && g.mesh_path.empty()) {
      std::error_code ec;
      const fs::path plain = fs::path(g.mesh_uri).is_absolute() ? fs::path(g.mesh_uri) : fs::path(base_dir) / g.mesh_uri;
      const bool folder = fs::is_directory(plain, ec);
      warnings.push_back("mesh '" + g.mesh_uri + "' of link '" + ulink.name + "' " +
                         (folder ? "is a directory, not a mesh file" : "not found"));
    }
  }
  return link;
}

// A joint of the URDF: type, placement, axis and (for movable joints) limits.
Status ConvertJoint(const urdf::Joint& ujoint, const std::string& where, Joint& joint, DofLimits& limits) {
  joint.name = ujoint.name;
  if (!PoseFinite(ujoint.parent_to_joint_origin_transform)) return InvalidInput(where + ": origin is not finite");
  joint.parent_from_joint = ToTransform(ujoint.parent_to_joint_origin_transform);
  switch (ujoint.type) {
    case urdf::Joint::REVOLUTE: joint.type = JointType::kRevolute; break;
    case urdf::Joint::CONTINUOUS: joint.type = JointType::kContinuous; break;
    case urdf::Joint::PRISMATIC: joint.type = JointType::kPrismatic; break;
    case urdf::Joint::FIXED: joint.type = JointType::kFixed; break;
    case urdf::Joint::FLOATING: return Unsupported(where + ": floating joints are not supported");
    case urdf::Joint::PLANAR: return Unsupported(where + ": planar joints are not supported");
    default: return Unsupported(where + ": unknown joint type");
  }
  if (joint.type == JointType::kFixed) return Status::Ok();
  if (ujoint.mimic) return Unsupported(where + ": mimic joints are not supported");
  const Eigen::Vector3d axis(ujoint.axis.x, ujoint.axis.y, ujoint.axis.z);
  if (!axis.allFinite() || axis.norm() < 1e-9) return InvalidInput(where + ": axis must be a finite non-zero vector");
  joint.axis = axis.normalized();
  if (ujoint.dynamics) {
    const double damping = ujoint.dynamics->damping, friction = ujoint.dynamics->friction;
    if (!(damping >= 0.0) || !(friction >= 0.0)) {
      return InvalidInput(where + ": <dynamics> damping and friction must be >= 0");
    }
    joint.damping = damping;
    joint.friction = friction;
  }
  if (!ujoint.limits) return InvalidInput(where + ": no <limit> with velocity and effort");
  const urdf::JointLimits& l = *ujoint.limits;
  if (joint.type != JointType::kContinuous) {
    if (!std::isfinite(l.lower) || !std::isfinite(l.upper)) return InvalidInput(where + ": position limits must be finite");
    if (l.lower > l.upper) {
      return InvalidInput(where + ": lower limit " + FormatNumber(l.lower) + " is above upper limit " +
                          FormatNumber(l.upper));
    }
    limits.lower = l.lower;
    limits.upper = l.upper;
  }
  if (std::isnan(l.velocity) || l.velocity <= 0.0) {
    return InvalidInput(where + ": velocity limit " + FormatNumber(l.velocity) + " must be > 0");
  }
  limits.velocity = l.velocity;
  if (std::isnan(l.effort) || l.effort < 0.0) {
    return InvalidInput(where + ": effort limit " + FormatNumber(l.effort) + " must be > 0");
  }
  // Effort 0 is validated after loading (allowed only without inertials).
  limits.effort = l.effort;
  return Status::Ok();
}

// Walks the URDF tree depth-first from the root, children in document order
// so that the dof order follows the file for serial chains and stays stable
// for trees. Links joined by fixed joints share a body.
class TreeBuilder {
 public:
  TreeBuilder(const urdf::ModelInterface& urdf, const XmlIndex& index, const std::string& source,
              const std::string& base_dir)
      : urdf_(urdf), index_(index), source_(source), base_dir_(base_dir) {}

  Expected<RobotDescription> Build() {
    d_.name = urdf_.getName();
    d_.bodies.emplace_back();  // root body
    stack_.push_back({urdf_.getRoot(), -1, -1});
    while (!stack_.empty()) {
      const Pending item = stack_.back();
      stack_.pop_back();
      SM_RETURN_IF_ERROR(Visit(item));
    }
    if (d_.links.size() != urdf_.links_.size()) {
      return InvalidInput(source_ + ": " + std::to_string(urdf_.links_.size() - d_.links.size()) +
                          " link(s) are not connected to the root link '" + urdf_.getRoot()->name + "'");
    }
    // Dofs were numbered by body creation order, which is the order limits were
    // pushed in only for a serial chain; re-order limits by dof.
    std::vector<int> dof_of_push;  // limits were pushed in joint order
    for (const Joint& j : d_.joints) {
      if (j.dof >= 0) dof_of_push.push_back(j.dof);
    }
    std::vector<DofLimits> by_dof(limits_in_push_order_.size());
    for (size_t k = 0; k < limits_in_push_order_.size(); ++k) by_dof[dof_of_push[k]] = limits_in_push_order_[k];
    d_.limits = std::move(by_dof);
    return std::move(d_);
  }

 private:
  struct Pending {
    urdf::LinkConstSharedPtr link;
    int parent_link;
    int joint;
  };

  Status Visit(const Pending& item) {
    const urdf::Link& ulink = *item.link;
    const std::string where = Where(source_, index_.link_line, ulink.name);
    auto link = ConvertLink(ulink, where, base_dir_, d_.warnings);
    if (!link.ok()) return link.status();
    link->parent_joint = item.joint;
    const int link_index = static_cast<int>(d_.links.size());
    if (item.joint >= 0) AttachToParent(item, link_index, *link);
    d_.links.push_back(std::move(link).value());
    // Children, pushed in reverse document order so the first is visited first.
    std::vector<urdf::JointSharedPtr> child_joints = ulink.child_joints;
    std::sort(child_joints.begin(), child_joints.end(), [this](const auto& a, const auto& b) {
      const auto ia = index_.joint_order.find(a->name), ib = index_.joint_order.find(b->name);
      const int oa = ia == index_.joint_order.end() ? 0 : ia->second;
      const int ob = ib == index_.joint_order.end() ? 0 : ib->second;
      return oa > ob;
    });
    for (const auto& ujoint : child_joints) {
      const std::string joint_where = Where(source_, index_.joint_line, ujoint->name) + ": joint '" + ujoint->name + "'";
      Joint joint;
      joint.parent_link = link_index;
      DofLimits limits;
      SM_RETURN_IF_ERROR(ConvertJoint(*ujoint, joint_where, joint, limits));
      if (joint.type != JointType::kFixed) limits_in_push_order_.push_back(limits);
      d_.joints.push_back(joint);
      stack_.push_back({ujoint->child_link_name.empty() ? nullptr : urdf_.getLink(ujoint->child_link_name), link_index,
                        static_cast<int>(d_.joints.size()) - 1});
      if (!stack_.back().link) return InvalidInput(joint_where + ": child link '" + ujoint->child_link_name + "' not found");
    }
    return Status::Ok();
  }

  // The link joins its parent's body (fixed joint) or starts a new body.
  void AttachToParent(const Pending& item, int link_index, Link& link) {
    Joint& joint = d_.joints[item.joint];
    joint.child_link = link_index;
    const Link& parent = d_.links[item.parent_link];
    const Transform body_from_joint = parent.body_from_link * joint.parent_from_joint;
    if (joint.type == JointType::kFixed) {
      link.body = parent.body;
      link.body_from_link = body_from_joint;
      return;
    }
    Body body;
    body.parent = parent.body;
    body.joint = item.joint;
    body.type = joint.type;
    body.parent_from_joint = body_from_joint;
    body.axis = joint.axis;
    joint.dof = static_cast<int>(d_.bodies.size()) - 1;
    link.body = static_cast<int>(d_.bodies.size());
    d_.bodies.push_back(body);
  }

  const urdf::ModelInterface& urdf_;
  const XmlIndex& index_;
  const std::string& source_;
  const std::string& base_dir_;
  RobotDescription d_;
  std::vector<Pending> stack_;
  std::vector<DofLimits> limits_in_push_order_;  // one per movable joint, in joint order
};

// urdfdom's parse, with what it logs through console_bridge captured.
Expected<urdf::ModelInterfaceSharedPtr> ParseWithUrdfdom(const std::string& xml, const std::string& source_name) {
  urdf::ModelInterfaceSharedPtr urdf_model;
  std::string urdf_errors;
  {
    std::lock_guard<std::mutex> lock(UrdfdomMutex());
    CapturingOutputHandler handler;
    console_bridge::useOutputHandler(&handler);
    try {
      urdf_model = urdf::parseURDF(xml);
    } catch (const std::exception& e) {
      handler.errors += e.what();
      urdf_model.reset();
    }
    console_bridge::noOutputHandler();
    urdf_errors = handler.errors;
  }
  if (!urdf_model) {
    if (urdf_errors.empty()) urdf_errors = "the URDF is not valid";
    return InvalidInput(source_name + ": " + urdf_errors);
  }
  if (!urdf_model->getRoot()) return InvalidInput(source_name + ": the URDF has no root link");
  return urdf_model;
}

}  // namespace

std::string ResolveMeshUri(const std::string& uri, const std::string& base_dir) {
  std::error_code ec;
  const auto exists = [&ec](const fs::path& p) { return fs::is_regular_file(p, ec); };
  if (uri.rfind("file://", 0) == 0) {
    const fs::path p(uri.substr(7));
    return exists(p) ? p.string() : std::string();
  }
  if (uri.rfind("package://", 0) == 0) {
    const std::string rest = uri.substr(10);
    const size_t slash = rest.find('/');
    if (slash == std::string::npos) return {};
    const std::string package = rest.substr(0, slash);
    const std::string inside = rest.substr(slash + 1);
    fs::path dir = fs::absolute(base_dir, ec);
    for (int depth = 0; depth < 12 && !dir.empty(); ++depth) {
      if (exists(dir / package / inside)) return (dir / package / inside).lexically_normal().string();
      if (dir.filename() == package && exists(dir / inside)) return (dir / inside).lexically_normal().string();
      if (exists(dir / inside)) return (dir / inside).lexically_normal().string();
      if (!dir.has_parent_path() || dir.parent_path() == dir) break;
      dir = dir.parent_path();
    }
    return {};
  }
  const fs::path p = fs::path(uri).is_absolute() ? fs::path(uri) : fs::path(base_dir) / uri;
  return exists(p) ? p.lexically_normal().string() : std::string();
}

Expected<RobotModel> ParseUrdf(const std::string& xml, const std::string& source_name, const std::string& base_dir) {
  return GuardApi("reading a URDF", [&]() -> Expected<RobotModel> {
    auto index = IndexXml(xml, source_name);
    if (!index.ok()) return index.status();
    auto urdf_model = ParseWithUrdfdom(xml, source_name);
    if (!urdf_model.ok()) return urdf_model.status();
    auto description = TreeBuilder(**urdf_model, *index, source_name, base_dir).Build();
    if (!description.ok()) return description.status();
    RobotModel model(std::move(description).value());
    if (!model.has_inertials()) {
      RobotDescription d = model.description();
      d.warnings.push_back("the robot has no inertials: torque limits are unavailable and not enforced");
      return RobotModel(std::move(d));
    }
    for (int i = 0; i < model.nq(); ++i) {
      if (!(model.limits()[i].effort > 0.0)) {
        const std::string& name = model.DofName(i);
        return InvalidInput(Where(source_name, index->joint_line, name) + ": joint '" + name + "': effort limit " +
                            FormatNumber(model.limits()[i].effort) + " must be > 0");
      }
    }
    return model;
  });
}

}  // namespace sketchmimic
