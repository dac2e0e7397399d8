// NAME.collision.json's content by sampling the joint space, as MoveIt's
// setup assistant does: pairs that are adjacent, in collision at the neutral
// configuration, (almost) always or never in collision are not checked. Unlike
// MoveIt, "in collision at the neutral configuration" means closer than the
// default margin (10 mm): every checked pair keeps a margin, and links the
// robot is built with that close together (the G1's pelvis and right hip roll
// link, 0.2 mm apart) would otherwise hold every motion in violation.
#include <map>
#include <random>
#include <set>

#include "collision/collision_world.hpp"
#include "robot/kinematics.hpp"

namespace sketchmimic {
namespace {

constexpr double kDefaultClearance = 0.01;  // m: CollisionOptions' default margin

// Per body: the nearest ancestor body (itself excluded) that has a link with geometry.
std::vector<int> GeometricParents(const RobotModel& model, const std::vector<LinkShapes>& links) {
  std::vector<bool> has_geometry(model.bodies().size(), false);
  for (const LinkShapes& l : links) has_geometry[model.links()[l.link].body] = true;
  std::vector<int> parent(model.bodies().size(), -1);
  for (size_t b = 1; b < model.bodies().size(); ++b) {
    int p = model.bodies()[b].parent;
    while (p > 0 && !has_geometry[p]) p = model.bodies()[p].parent;
    parent[b] = p;
  }
  return parent;
}

bool Adjacent(const RobotModel& model, const std::vector<int>& geometric_parent, int link_a, int link_b) {
  const int a = model.links()[link_a].body;
  const int b = model.links()[link_b].body;
  return a == b || geometric_parent[a] == b || geometric_parent[b] == a;
}

}  // namespace

Status CheckCollisionPairs(const CollisionPairs& pairs, const RobotModel& model) {
  const std::string source = pairs.source_path.empty() ? "collision pairs" : pairs.source_path;
  if (!pairs.robot.empty() && pairs.robot != model.name()) {
    return InvalidInput(source + ": made for robot '" + pairs.robot + "', not '" + model.name() + "'");
  }
  for (const DisabledPair& p : pairs.disabled) {
    for (const std::string& link : {p.link_a, p.link_b}) {
      if (!model.FindLink(link)) {
        return InvalidInput(source + ": pair ('" + p.link_a + "', '" + p.link_b + "'): robot '" + model.name() +
                            "' has no link '" + link + "'");
      }
    }
  }
  return Status::Ok();
}

Expected<CollisionPairs> ComputeCollisionPairs(const RobotModel& model, const std::vector<LinkShapes>& links,
                                               int samples, unsigned seed, const std::vector<DisabledPair>& user) {
  CollisionPairs out;
  out.robot = model.name();
  out.samples = samples;
  out.seed = seed;
  const std::vector<int> geometric_parent = GeometricParents(model, links);
  std::set<std::pair<std::string, std::string>> decided;
  auto add = [&](const std::string& a, const std::string& b, const std::string& reason) {
    const auto key = a < b ? std::make_pair(a, b) : std::make_pair(b, a);
    if (decided.insert(key).second) out.disabled.push_back({key.first, key.second, reason});
  };
  for (const DisabledPair& pair : user) add(pair.link_a, pair.link_b, "user");
  for (size_t i = 0; i < links.size(); ++i) {
    for (size_t j = i + 1; j < links.size(); ++j) {
      if (Adjacent(model, geometric_parent, links[i].link, links[j].link)) {
        add(model.links()[links[i].link].name, model.links()[links[j].link].name, "adjacent");
      }
    }
  }
  CollisionPairs skip = out;  // what is decided so far is not sampled
  const CollisionOptions self_only{.self = true, .obstacles = false, .margin = 0.0, .allowed = {}};
  auto world = CollisionWorld::Create(model, links, ObstacleSet{}, skip, self_only);
  if (!world.ok()) return world.status();
  RobotData data(model);
  std::vector<PairDistance> touching;
  SM_RETURN_IF_ERROR(ForwardKinematics(model, data, model.NeutralConfiguration()));
  world->Distances(model, data, kDefaultClearance, &touching);
  std::set<int> at_default;
  for (const PairDistance& d : touching) {
    if (d.distance < kDefaultClearance) at_default.insert(d.pair);
  }
  std::vector<int> hits(world->pairs().size(), 0);
  std::mt19937 rng(seed);
  for (int s = 0; s < samples; ++s) {
    SM_RETURN_IF_ERROR(ForwardKinematics(model, data, SampleConfiguration(model, rng)));
    world->Distances(model, data, 0.0, &touching);
    for (const PairDistance& d : touching) ++hits[d.pair];
  }
  for (int p = 0; p < static_cast<int>(world->pairs().size()); ++p) {
    const std::string& a = world->objects()[world->pairs()[p].a].name;
    const std::string& b = world->objects()[world->pairs()[p].b].name;
    if (at_default.count(p)) {
      add(a, b, "default");
    } else if (samples > 0 && hits[p] >= 0.95 * samples) {
      add(a, b, "always");
    } else if (samples > 0 && hits[p] == 0) {
      add(a, b, "never");
    }
  }
  return out;
}

}  // namespace sketchmimic
