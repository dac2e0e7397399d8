#include "collision/collision_world.hpp"

#include <algorithm>
#include <limits>
#include <map>
#include <random>
#include <set>

#include "collision/gjk.hpp"
#include "core/text.hpp"
#include "robot/kinematics.hpp"

namespace sketchmimic {
namespace {

using Kind = CollisionShape::Kind;

std::pair<std::string, std::string> Key(const std::string& a, const std::string& b) {
  return a < b ? std::make_pair(a, b) : std::make_pair(b, a);
}

Expected<CollisionWorld::Object> MakeObject(std::string name, int link, int body, std::vector<CollisionShape> shapes) {
  CollisionWorld::Object object{std::move(name), link, body, std::move(shapes), {}};
  for (const CollisionShape& shape : object.shapes) {
    if (shape.kind == Kind::kPlane) {
      object.fcl.push_back(nullptr);
      continue;
    }
    auto geometry = MakeFclGeometry(shape);
    if (!geometry.ok()) return geometry.status().WithContext(object.name);
    object.fcl.push_back(std::move(*geometry));
  }
  return object;
}

}  // namespace

Expected<CollisionWorld> CollisionWorld::Create(const RobotModel& model, const std::vector<LinkShapes>& links,
                                                const ObstacleSet& obstacles, const CollisionPairs& disabled,
                                                const CollisionOptions& options) {
  SM_RETURN_IF_ERROR(CheckCollisionPairs(disabled, model));
  CollisionWorld world;
  world.options_ = options;
  for (const LinkShapes& link : links) {
    const Link& l = model.links()[link.link];
    auto object = MakeObject(l.name, link.link, l.body, link.shapes);
    if (!object.ok()) return object.status();
    world.objects_.push_back(std::move(*object));
  }
  const int num_links = static_cast<int>(world.objects_.size());
  const std::string source = obstacles.source_path.empty() ? std::string("obstacles") : obstacles.source_path;
  world.support_.assign(num_links, false);
  for (const Obstacle& obstacle : obstacles.obstacles) {
    // A skipped pair is a pair of things, never of names: an obstacle named
    // like a link would take that link's skipped pairs and allowed contacts.
    if (model.FindLink(obstacle.name)) {
      return InvalidInput(source + ": obstacle '" + Ellipsize(obstacle.name) + "' has the name of a link of robot '" +
                          model.name() + "': give it another name");
    }
    if (!options.obstacles) continue;
    auto object = MakeObject(obstacle.name, -1, 0, {obstacle.shape});
    if (!object.ok()) return object.status();
    if (obstacle.margin) object->extra_margin = *obstacle.margin - options.margin;
    world.objects_.push_back(std::move(*object));
    world.support_.push_back(obstacle.support);
  }
  const auto find = [&](const std::string& name) {
    for (size_t o = 0; o < world.objects_.size(); ++o) {
      if (world.objects_[o].name == name) return static_cast<int>(o);
    }
    return -1;
  };
  std::set<std::pair<std::string, std::string>> self_skip;  // link names: NAME.collision.json's pairs
  std::map<std::pair<std::string, std::string>, std::string> self_reason;
  for (const DisabledPair& pair : disabled.disabled) {
    self_skip.insert(Key(pair.link_a, pair.link_b));
    self_reason[Key(pair.link_a, pair.link_b)] = pair.reason;
  }
  std::set<std::pair<int, int>> allowed;  // objects
  for (const DisabledPair& pair : options.allowed) {
    int ends[2];
    for (int side = 0; side < 2; ++side) {
      const std::string& name = side == 0 ? pair.link_a : pair.link_b;
      ends[side] = find(name);
      const bool obstacle = std::any_of(obstacles.obstacles.begin(), obstacles.obstacles.end(),
                                        [&](const Obstacle& o) { return o.name == name; });
      if (ends[side] < 0 && !obstacle) {
        return InvalidInput("allowed contact " + Ellipsize(pair.link_a) + " / " + Ellipsize(pair.link_b) +
                            ": no link with collision geometry or obstacle is named '" + Ellipsize(name) + "'");
      }
    }
    if (pair.link_a == pair.link_b) {
      return InvalidInput("allowed contact " + Ellipsize(pair.link_a) + " / " + Ellipsize(pair.link_b) +
                          ": names one thing twice (a contact is between two links or a link and an obstacle)");
    }
    if (ends[0] >= 0 && ends[1] >= 0) allowed.insert(std::minmax(ends[0], ends[1]));
  }
  const auto skip = [&world](int a, int b, const std::string& reason) {
    world.skipped_.push_back({world.objects_[a].name, world.objects_[b].name, reason});
  };
  for (int a = 0; a < num_links; ++a) {
    const Object& oa = world.objects_[a];
    if (options.self) {
      for (int b = a + 1; b < num_links; ++b) {
        const Object& ob = world.objects_[b];
        if (oa.body == ob.body) {
          skip(a, b, "same body");
        } else if (self_skip.count(Key(oa.name, ob.name))) {
          skip(a, b, self_reason[Key(oa.name, ob.name)]);
        } else if (allowed.count({a, b})) {
          skip(a, b, "scene");
        } else {
          world.pairs_.push_back({a, b});
        }
      }
    }
    // Links fixed to the world too: a pillar through the base collides in every pose.
    for (int b = num_links; b < static_cast<int>(world.objects_.size()); ++b) {
      if (allowed.count({a, b})) {
        skip(a, b, "scene");
      } else {
        world.pairs_.push_back({a, b});
      }
    }
  }
  world.Index();
  SM_RETURN_IF_ERROR(world.DropSupported(model));
  world.DropAlwaysNear(model);
  return world;
}

void CollisionWorld::Index() {
  shape_offset_.assign(1, 0);
  sphere_offset_.assign(1, 0);
  bound_.clear();
  proxy_.clear();
  for (const Object& object : objects_) {
    shape_offset_.push_back(shape_offset_.back() + static_cast<int>(object.shapes.size()));
    for (const CollisionShape& shape : object.shapes) {
      bound_.push_back(shape.BoundingRadius());
      proxy_.push_back(MakeShapeProxy(shape));
      const int spheres = object.link >= 0 ? static_cast<int>(proxy_.back().spheres.size()) : 0;
      sphere_offset_.push_back(sphere_offset_.back() + spheres);
    }
  }
}

void CollisionWorld::DropAlwaysNear(const RobotModel& model) {
  constexpr int kSamples = 200;
  std::vector<int> near(pairs_.size(), 0);
  RobotData data(model);
  PosedShapes poses;
  std::mt19937 rng(1);
  for (int s = 0; s < kSamples; ++s) {
    if (!ForwardKinematics(model, data, SampleConfiguration(model, rng)).ok()) return;
    ShapePoses(model, data, &poses);
    for (size_t p = 0; p < pairs_.size(); ++p) {
      if (near[p] < s) continue;  // already clear once
      if (LowerBound(poses, static_cast<int>(p), options_.margin) > options_.margin) continue;
      if (Distance(poses, static_cast<int>(p)).distance < options_.margin) ++near[p];
    }
  }
  // Links built closer than the margin are the robot's own business: not
  // checked (at margin 0 the pair sampler decides, collision_pairs.cpp). An
  // obstacle that close in every pose is a collision nothing can avoid: kept,
  // and named up front.
  std::vector<Pair> kept;
  for (size_t p = 0; p < pairs_.size(); ++p) {
    const bool obstacle = objects_[pairs_[p].b].link < 0;
    const bool always = near[p] == kSamples;
    if (always && obstacle && support_[pairs_[p].b]) {  // mounted on what the robot stands on
      skipped_.push_back({objects_[pairs_[p].a].name, objects_[pairs_[p].b].name, "support"});
    } else if (always && obstacle) {
      always_colliding_.push_back(PairName(static_cast<int>(p)));
      kept.push_back(pairs_[p]);
    } else if (always && options_.margin > 0.0) {
      always_near_.push_back(PairName(static_cast<int>(p)));
      skipped_.push_back({objects_[pairs_[p].a].name, objects_[pairs_[p].b].name, "always near"});
    } else {
      kept.push_back(pairs_[p]);
    }
  }
  pairs_ = std::move(kept);
}

Obstacle FloorObstacle(const RobotModel& model, const std::vector<LinkShapes>& links) {
  Obstacle floor;
  floor.name = "floor";
  floor.support = true;
  floor.shape.kind = Kind::kPlane;
  const Eigen::Vector3d g = model.gravity();
  floor.shape.normal = g.norm() > 0 ? Eigen::Vector3d(-g.normalized()) : Eigen::Vector3d::UnitZ();
  floor.shape.offset = 0.0;
  bool found = false;
  double lowest = 0.0;
  CollisionShape at_origin = floor.shape;  // a plane through the origin: distances are heights
  RobotData data(model);
  const bool posed = ForwardKinematics(model, data, model.NeutralConfiguration()).ok();
  for (const LinkShapes& link : links) {
    const Link& l = model.links()[link.link];
    if (l.body != 0 && !posed) continue;
    const Transform world_from_link = l.body == 0 ? l.body_from_link : LinkPose(model, data, link.link);  // body 0 is the world
    for (const CollisionShape& shape : link.shapes) {
      if (shape.kind == Kind::kPlane) continue;
      const double height = PlaneDistance(shape, world_from_link * shape.frame_from_shape, at_origin).distance;
      lowest = found ? std::min(lowest, height) : height;
      found = true;
    }
  }
  if (found) floor.shape.offset = lowest;
  return floor;
}

Status CollisionWorld::DropSupported(const RobotModel& model) {
  if (std::none_of(support_.begin(), support_.end(), [](bool b) { return b; })) return Status::Ok();
  RobotData data(model);
  SM_RETURN_IF_ERROR(ForwardKinematics(model, data, model.NeutralConfiguration()));
  PosedShapes poses;
  ShapePoses(model, data, &poses);
  std::vector<Pair> kept;
  for (int p = 0; p < static_cast<int>(pairs_.size()); ++p) {
    const Pair& pair = pairs_[p];
    // Fixed to the world within the margin (a base mounted on it, or sunk
    // into it), or resting on it in the neutral pose (a humanoid's feet: no
    // deeper than the margin; a link buried in it is a collision).
    const double d = support_[pair.b] ? Distance(poses, p).distance : 1e300;
    const bool fixed = objects_[pair.a].body == 0;
    if (d < options_.margin && (fixed || d > -std::max(options_.margin, 1e-3))) {
      skipped_.push_back({objects_[pair.a].name, objects_[pair.b].name, "support"});
    } else {
      kept.push_back(pair);
    }
  }
  pairs_ = std::move(kept);
  return Status::Ok();
}

Status CollisionWorld::AlwaysCollidingStatus() const {
  if (always_colliding_.empty()) return Status::Ok();
  std::string names;
  for (size_t i = 0; i < always_colliding_.size() && i < 3; ++i) names += (i ? ", " : "") + always_colliding_[i];
  if (always_colliding_.size() > 3) names += " and " + std::to_string(always_colliding_.size() - 3) + " more";
  const std::string& first = always_colliding_.front();
  const size_t slash = first.find(" / ");
  return Status(StatusCode::kInfeasible,
                "collides in every pose of the robot: " + names +
                    " (closer than the margin in each of 200 random configurations: the robot is inside the obstacle "
                    "or it runs through a link); move or resize the obstacle, or allow the contact of " +
                    first.substr(0, slash) + " and " + first.substr(slash + 3));
}

std::string CollisionWorld::PairName(int pair) const {
  if (pair < 0 || pair >= static_cast<int>(pairs_.size())) return "none";
  return objects_[pairs_[pair].a].name + " / " + objects_[pairs_[pair].b].name;
}

void CollisionWorld::ShapePoses(const RobotModel& model, const RobotData& data, PosedShapes* poses) const {
  poses->shapes.resize(shape_offset_.empty() ? 0 : shape_offset_.back());
  poses->spheres.resize(sphere_offset_.empty() ? 0 : sphere_offset_.back());
  for (size_t o = 0; o < objects_.size(); ++o) {
    const Object& object = objects_[o];
    const Transform link = object.link < 0 ? Transform::Identity() : LinkPose(model, data, object.link);
    for (size_t i = 0; i < object.shapes.size(); ++i) {
      const int shape = shape_offset_[o] + static_cast<int>(i);
      const Transform& pose = poses->shapes[shape] = link * object.shapes[i].frame_from_shape;
      if (object.link < 0) continue;
      const std::vector<ProxySphere>& spheres = proxy_[shape].spheres;
      for (size_t k = 0; k < spheres.size(); ++k) poses->spheres[sphere_offset_[shape] + k] = pose * spheres[k].center;
    }
  }
}

namespace {

// The least bound of `spheres` (world centres) against a shape posed at
// `pose`, stopping at the first at or below `within`.
double SpheresToShape(const std::vector<ProxySphere>& spheres, const Eigen::Vector3d* centres,
                      const CollisionShape& shape, const ShapeProxy& proxy, const Transform& pose, double within) {
  const Transform shape_from_world = pose.Inverse();
  double least = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < spheres.size() && least > within; ++k) {
    least = std::min(least, PointLowerBound(shape, proxy, shape_from_world * centres[k]) - spheres[k].radius);
  }
  return least;
}

}  // namespace

double CollisionWorld::BoundWithin(const PosedShapes& poses, int pair, double within) const {
  const int oa = pairs_[pair].a, ob = pairs_[pair].b;
  const Object& a = objects_[oa];
  const Object& b = objects_[ob];
  const bool b_obstacle = b.link < 0;
  double least = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < a.shapes.size(); ++i) {
    const int ia = shape_offset_[oa] + static_cast<int>(i);
    const Transform& pa = poses.shapes[ia];
    const double ra = bound_[ia];
    const std::vector<ProxySphere>& sa = proxy_[ia].spheres;
    const Eigen::Vector3d* ca = poses.spheres.data() + sphere_offset_[ia];
    for (size_t j = 0; j < b.shapes.size(); ++j) {
      const int ib = shape_offset_[ob] + static_cast<int>(j);
      const CollisionShape& shape_b = b.shapes[j];
      double bound;  // the bounding spheres'
      if (shape_b.kind == Kind::kPlane) {
        bound = shape_b.normal.dot(pa.translation) - shape_b.offset - ra;
      } else {
        bound = (pa.translation - poses.shapes[ib].translation).norm() - ra - bound_[ib];
      }
      if (bound >= least) continue;  // this shape pair cannot lower the least
      double spheres = std::numeric_limits<double>::infinity();  // the proxies'
      if (a.shapes[i].kind != Kind::kConvex && shape_b.kind != Kind::kConvex) {
        spheres = bound;  // no hull: FCL's query (or a plane's support point) is about as cheap as the spheres'
      } else if (shape_b.kind == Kind::kPlane) {
        for (size_t k = 0; k < sa.size(); ++k) spheres = std::min(spheres, shape_b.normal.dot(ca[k]) - shape_b.offset - sa[k].radius);
      } else if (b_obstacle) {
        spheres = SpheresToShape(sa, ca, shape_b, proxy_[ib], poses.shapes[ib], within);
      } else {
        const std::vector<ProxySphere>& sb = proxy_[ib].spheres;
        const Eigen::Vector3d* cb = poses.spheres.data() + sphere_offset_[ib];
        for (size_t k = 0; k < sa.size() && spheres > within; ++k) {
          for (size_t m = 0; m < sb.size(); ++m) {
            spheres = std::min(spheres, (ca[k] - cb[m]).norm() - sa[k].radius - sb[m].radius);
          }
        }
        if (spheres <= within) {  // tighter: one side's spheres against the other's exact shape, both ways
          const double ab = SpheresToShape(sa, ca, shape_b, proxy_[ib], poses.shapes[ib], within);
          const double ba = ab > within ? ab : SpheresToShape(sb, cb, a.shapes[i], proxy_[ia], pa, within);
          spheres = std::max(spheres, std::max(ab, ba));
        }
      }
      if (sa.empty()) spheres = bound;  // no proxy: a hull without vertices
      least = std::min(least, std::max(bound, spheres));
      if (least <= within) return least;
    }
  }
  return least;
}

PairDistance CollisionWorld::Distance(const RobotModel& model, const RobotData& data, int pair) const {
  PosedShapes poses;
  ShapePoses(model, data, &poses);
  return Distance(poses, pair);
}

PairDistance CollisionWorld::Distance(const PosedShapes& posed, int pair, DistanceQuery query) const {
  const std::vector<Transform>& poses = posed.shapes;
  const int oa = pairs_[pair].a, ob = pairs_[pair].b;
  const Object& a = objects_[oa];
  const Object& b = objects_[ob];
  PairDistance best;
  best.pair = pair;
  best.distance = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < a.shapes.size(); ++i) {
    const Transform& pa = poses[shape_offset_[oa] + i];
    for (size_t j = 0; j < b.shapes.size(); ++j) {
      ShapeDistance d;
      if (b.shapes[j].kind == Kind::kPlane) {
        d = PlaneDistance(a.shapes[i], pa, b.shapes[j]);
      } else {
        const Transform& pb = poses[shape_offset_[ob] + j];
        if (!GjkDistance(a.shapes[i], pa, b.shapes[j], pb, &d)) {
          d = FclDistance(*a.fcl[i], pa, *b.fcl[j], pb);
          if (query == DistanceQuery::kReport && d.distance <= 0.0) d = RefineOverlap(a.shapes[i], pa, b.shapes[j], pb, d);
        }
      }
      if (d.distance < best.distance) {
        best.distance = d.distance;
        best.point_a = d.point_a;
        best.point_b = d.point_b;
        best.normal = d.normal;
      }
    }
  }
  best.distance -= b.extra_margin;  // held to its own margin (PairMargin)
  return best;
}

void CollisionWorld::Distances(const RobotModel& model, const RobotData& data, double within,
                               std::vector<PairDistance>* out) const {
  out->clear();
  thread_local PosedShapes poses;
  ShapePoses(model, data, &poses);
  for (int p = 0; p < static_cast<int>(pairs_.size()); ++p) {
    if (!MayBeWithin(poses, p, within)) continue;
    PairDistance d = Distance(poses, p);
    if (d.distance <= within) out->push_back(d);
  }
}

PairDistance CollisionWorld::Closest(const RobotModel& model, const RobotData& data) const {
  PairDistance best;
  best.distance = std::numeric_limits<double>::infinity();
  thread_local PosedShapes poses;
  ShapePoses(model, data, &poses);
  for (int p = 0; p < static_cast<int>(pairs_.size()); ++p) {
    if (best.pair >= 0 && !MayBeWithin(poses, p, best.distance)) continue;
    PairDistance d = Distance(poses, p);
    if (d.distance < best.distance) best = d;
  }
  return best;
}

void CollisionWorld::Gradient(const RobotModel& model, const RobotData& data, const PairDistance& d,
                              Eigen::Ref<Eigen::RowVectorXd> gradient) const {
  gradient.setZero();
  Eigen::Matrix3Xd jacobian(3, model.nq());
  const Object* objects[2] = {&objects_[pairs_[d.pair].a], &objects_[pairs_[d.pair].b]};
  const Eigen::Vector3d* points[2] = {&d.point_a, &d.point_b};
  for (int side = 0; side < 2; ++side) {
    const Object& object = *objects[side];
    if (object.link < 0 || object.body == 0) continue;
    const RobotPoint point{object.link, LinkPose(model, data, object.link).Inverse() * *points[side]};
    if (!PointJacobian(model, data, point, jacobian).ok()) continue;
    gradient += (side == 0 ? 1.0 : -1.0) * d.normal.transpose() * jacobian;
  }
}

}  // namespace sketchmimic
