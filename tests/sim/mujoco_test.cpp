// MuJoCo as an independent check of our model: its inverse dynamics against
// our RNEA on random states of every shipped robot (read by MuJoCo's own
// URDF parser, and as the MJCF the simulator builds), and its contact
// distances against our collision distances on random poses.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <random>
#include <regex>
#include <sstream>

#include "io/collision_io.hpp"
#include "io/robot_loader.hpp"
#include "robot/dynamics.hpp"
#include "robot/kinematics.hpp"
#include "sim/mjcf.hpp"
#include "sim/mujoco.hpp"
#include "support/test_support.hpp"

namespace sketchmimic {
namespace {

using testing::LoadOrDie;
using testing::RandomConfiguration;
using testing::RandomSymmetric;
using testing::ShippedRobotPaths;

std::string Slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The URDF for MuJoCo's own parser: dynamics only (no geometry, so no mesh
// folder), URDF's inertia semantics kept (a link without <inertial> gets
// no mass from its geometry), nothing fused or balanced.
std::string DynamicsOnlyUrdf(std::string text) {
  text = std::regex_replace(text, std::regex(R"(<mujoco>[\s\S]*?</mujoco>)"), "");
  text = std::regex_replace(text, std::regex(R"(<visual[\s\S]*?</visual>)"), "");
  text = std::regex_replace(text, std::regex(R"(<collision[\s\S]*?</collision>)"), "");
  const size_t open = text.find('>', text.find("<robot")) + 1;
  text.insert(open, R"(<mujoco><compiler inertiafromgeom="false" balanceinertia="false" fusestatic="false"/></mujoco>)");
  return text;
}

// Worst |ours - MuJoCo's| relative to max(1 N m, |tau|_inf) over random states.
double WorstRelativeError(const RobotModel& model, MujocoModel& mj, int states, unsigned seed) {
  const MujocoInfo& info = mj.info();
  std::vector<int> qpos(model.nq()), dof(model.nq());
  for (int j = 0; j < model.nq(); ++j) {
    const auto it = std::find(info.joints.begin(), info.joints.end(), model.DofName(j));
    EXPECT_NE(it, info.joints.end()) << model.DofName(j);
    if (it == info.joints.end()) return INFINITY;
    qpos[j] = info.joint_qpos[it - info.joints.begin()];
    dof[j] = info.joint_dof[it - info.joints.begin()];
  }
  std::mt19937_64 rng(seed);
  RobotData data(model);
  double worst = 0.0;
  for (int s = 0; s < states; ++s) {
    const Eigen::VectorXd q = RandomConfiguration(model, rng);
    const Eigen::VectorXd qd = RandomSymmetric(testing::VelocityLimits(model), rng);
    const Eigen::VectorXd qdd = RandomSymmetric(Eigen::VectorXd::Constant(model.nq(), 10.0), rng);
    Eigen::VectorXd tau(model.nq());
    EXPECT_TRUE(InverseDynamics(model, data, q, qd, qdd, tau).ok());
    std::vector<double> p(info.nq, 0.0), v(info.nv, 0.0), a(info.nv, 0.0);
    for (int j = 0; j < model.nq(); ++j) {
      p[qpos[j]] = q[j];
      v[dof[j]] = qd[j];
      a[dof[j]] = qdd[j];
    }
    const std::vector<double> theirs = mj.Inverse(p, v, a, true);
    double diff = 0.0;
    for (int j = 0; j < model.nq(); ++j) diff = std::max(diff, std::abs(tau[j] - theirs[dof[j]]));
    worst = std::max(worst, diff / std::max(1.0, tau.cwiseAbs().maxCoeff()));
  }
  return worst;
}

TEST(MujocoCrossCheck, OurInverseDynamicsAgreeWithMujocosUrdfParserOnEveryShippedRobot) {
  for (const std::string& path : ShippedRobotPaths()) {
    SCOPED_TRACE(path);
    // MuJoCo's URDF reading knows no armature (the limits file's): the rigid
    // bodies alone here; KDL and the simulator's model check the armature.
    RobotDescription rigid = LoadOrDie(path)->description();
    for (DofLimits& l : rigid.limits) l.armature = 0.0;
    auto model = std::make_shared<const RobotModel>(std::move(rigid));
    ASSERT_TRUE(model->has_inertials());
    auto mj = MujocoModel::Load(DynamicsOnlyUrdf(Slurp(path)), "robot.urdf", path);
    ASSERT_TRUE(mj.ok()) << mj.status().message();
    EXPECT_EQ((*mj)->info().nv, model->nq());
    // Matched gravity: MuJoCo's default is ours (0, 0, -9.81).
    const double worst = WorstRelativeError(*model, **mj, 50, 1);
    std::printf("%s: ours against mj_inverse (MuJoCo's URDF parser): %.2g relative\n", path.c_str(), worst);
    EXPECT_LE(worst, 1e-6);
  }
}

TEST(MujocoCrossCheck, TheSimulatorsModelHasOurDynamics) {
  for (const std::string& path : ShippedRobotPaths()) {
    SCOPED_TRACE(path);
    auto model = LoadOrDie(path);
    auto mjcf = BuildMjcf(*model, CollisionWorld(), {});
    ASSERT_TRUE(mjcf.ok()) << mjcf.status().message();
    auto mj = MujocoModel::Load(mjcf->xml, "robot.xml", path);
    ASSERT_TRUE(mj.ok()) << mj.status().message();
    EXPECT_EQ((*mj)->info().nu, model->nq());
    const double worst = WorstRelativeError(*model, **mj, 50, 2);
    std::printf("%s: ours against mj_inverse (the simulator's model): %.2g relative\n", path.c_str(), worst);
    EXPECT_LE(worst, 1e-6);
  }
}

TEST(MujocoCrossCheck, PrismaticContinuousAndFixedJointsWithTiltedInertialsAgree) {
  testing::TempDir dir;
  const std::string urdf = dir.Write("odd.urdf", R"(<robot name="odd">
  <link name="base"/>
  <link name="slider"><inertial><origin xyz="0.1 0 0.05" rpy="0.3 0 0"/><mass value="2"/>
    <inertia ixx="0.02" iyy="0.03" izz="0.04" ixy="0.001" ixz="0" iyz="0.002"/></inertial></link>
  <link name="bracket"><inertial><origin xyz="0 0.1 0" rpy="0 0.2 0.5"/><mass value="0.5"/>
    <inertia ixx="0.004" iyy="0.005" izz="0.006" ixy="0" ixz="0.0005" iyz="0"/></inertial></link>
  <link name="wheel"><inertial><origin xyz="0 0 0.2" rpy="0 0 0"/><mass value="1"/>
    <inertia ixx="0.01" iyy="0.01" izz="0.015" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="slide" type="prismatic"><parent link="base"/><child link="slider"/>
    <origin xyz="0 0 0.5" rpy="0 0.4 0"/><axis xyz="1 0 0"/>
    <limit lower="-0.5" upper="0.5" velocity="1" effort="200"/><dynamics damping="3" friction="1"/></joint>
  <joint name="fix" type="fixed"><parent link="slider"/><child link="bracket"/><origin xyz="0.2 0 0" rpy="0.1 0.2 0.3"/></joint>
  <joint name="spin" type="continuous"><parent link="bracket"/><child link="wheel"/>
    <origin xyz="0 0.3 0" rpy="0 0 0.7"/><axis xyz="0 0.6 0.8"/><limit velocity="5" effort="50"/></joint>
</robot>)");
  auto model = LoadOrDie(urdf);
  EXPECT_EQ(model->joints()[0].damping, 3.0);
  auto mjcf = BuildMjcf(*model, CollisionWorld(), {});
  ASSERT_TRUE(mjcf.ok()) << mjcf.status().message();
  EXPECT_NE(mjcf->xml.find("type=\"slide\""), std::string::npos);
  EXPECT_NE(mjcf->xml.find("damping=\"3\" frictionloss=\"1\""), std::string::npos);
  auto ours = MujocoModel::Load(mjcf->xml, "robot.xml", urdf);
  ASSERT_TRUE(ours.ok()) << ours.status().message();
  EXPECT_LE(WorstRelativeError(*model, **ours, 50, 4), 1e-6);
  auto theirs = MujocoModel::Load(DynamicsOnlyUrdf(Slurp(urdf)), "robot.urdf", urdf);
  ASSERT_TRUE(theirs.ok()) << theirs.status().message();
  EXPECT_LE(WorstRelativeError(*model, **theirs, 50, 5), 1e-6);
}

TEST(MujocoCrossCheck, AMasslessLinkBetweenTwoJointsLoadsAndKeepsOurDynamics) {
  // Legal URDF (the tip's inertia keeps the mass matrix regular); MuJoCo
  // wants mass in every moving body and gets 1e-9 kg.
  testing::TempDir dir;
  const std::string urdf = dir.Write("wrist.urdf", R"(<robot name="wrist">
  <link name="base"/><link name="mid"/>
  <link name="tip"><inertial><origin xyz="0 0 0.2"/><mass value="1"/>
    <inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="a" type="revolute"><parent link="base"/><child link="mid"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" velocity="1" effort="50"/></joint>
  <joint name="b" type="revolute"><parent link="mid"/><child link="tip"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" velocity="1" effort="50"/></joint>
</robot>)");
  auto model = LoadOrDie(urdf);
  auto mjcf = BuildMjcf(*model, CollisionWorld(), {});
  ASSERT_TRUE(mjcf.ok()) << mjcf.status().message();
  auto mj = MujocoModel::Load(mjcf->xml, "robot.xml", urdf);
  ASSERT_TRUE(mj.ok()) << mj.status().message();
  EXPECT_LE(WorstRelativeError(*model, **mj, 50, 6), 1e-6);
}

TEST(MujocoCrossCheck, ARobotWithoutInertialsHasNothingToSimulate) {
  testing::TempDir dir;
  const std::string urdf = dir.Write("bare.urdf", R"(<robot name="bare">
  <link name="base"/><link name="arm"/>
  <joint name="j" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" velocity="1" effort="1"/></joint>
</robot>)");
  auto model = LoadOrDie(urdf);
  auto mjcf = BuildMjcf(*model, CollisionWorld(), {});
  ASSERT_FALSE(mjcf.ok());
  EXPECT_NE(mjcf.status().message().find("bare"), std::string::npos) << mjcf.status().message();
  EXPECT_NE(mjcf.status().message().find("inertial"), std::string::npos) << mjcf.status().message();
}

TEST(MujocoCrossCheck, BrokenModelTextIsAnErrorNamingItsSource) {
  auto mj = MujocoModel::Load("<mujoco><worldbody><body><joint type=\"nonsense\"/></body></worldbody></mujoco>",
                              "robot.xml", "broken.xml");
  ASSERT_FALSE(mj.ok());
  EXPECT_EQ(mj.status().code(), StatusCode::kInvalidInput);
  EXPECT_EQ(mj.status().message().rfind("broken.xml: ", 0), 0u) << mj.status().message();
}


// Our distances and MuJoCo's for every checked pair at random poses. With
// no margin MuJoCo reports a pair only when its shapes overlap (libccd's MPR
// intersection test, exact): it must say so exactly when our distance is
// negative, up to `band`. With a margin it reports the distance of pairs
// closer than the margin; for a pair with a plane or with primitives on both
// sides its collision functions are exact, and so must be the agreement; for
// two hulls it estimates by MPR on shapes grown by the margin, which is not
// exact (the figures are printed, not asserted).
struct DistanceAgreement {
  int pairs_seen = 0, overlaps = 0;
  int only_ours = 0, only_theirs = 0;      // margin 0: one says they overlap, the other not
  int exact_compared = 0;
  double exact_worst = 0.0;                // plane or primitive pairs within the margin
  int hull_compared = 0;
  double hull_worst = 0.0;                 // two hulls within the margin (MPR's estimate)
};

bool ExactInMujoco(const CollisionShape& a, const CollisionShape& b) {
  using K = CollisionShape::Kind;
  if (a.kind == K::kPlane || b.kind == K::kPlane) return true;
  auto primitive = [](K k) { return k == K::kSphere || k == K::kCapsule; };
  return primitive(a.kind) && primitive(b.kind);
}

std::map<int, double> MujocoDistances(MujocoModel& mj, const MjcfPairs& pairs, const std::vector<double>& qpos) {
  std::map<int, double> out;
  for (const MujocoContact& c : mj.Contacts(qpos)) {
    const int p = pairs.Pair(c.geom1, c.geom2);
    if (p < 0) continue;
    auto [it, added] = out.try_emplace(p, c.dist);
    if (!added) it->second = std::min(it->second, c.dist);
  }
  return out;
}

DistanceAgreement CompareDistances(const RobotModel& model, const CollisionWorld& world, int poses, unsigned seed,
                                   double band) {
  constexpr double kMargin = 0.03;
  DistanceAgreement out;
  MjcfOptions touching, near;
  near.contact_margin = kMargin;
  auto mjcf0 = BuildMjcf(model, world, touching), mjcf1 = BuildMjcf(model, world, near);
  EXPECT_TRUE(mjcf0.ok() && mjcf1.ok());
  if (!mjcf0.ok() || !mjcf1.ok()) return out;
  auto mj0 = MujocoModel::Load(mjcf0->xml, "robot.xml", model.name());
  auto mj1 = MujocoModel::Load(mjcf1->xml, "robot.xml", model.name());
  EXPECT_TRUE(mj0.ok() && mj1.ok());
  if (!mj0.ok() || !mj1.ok()) return out;
  const MjcfPairs pairs0(*mjcf0, (*mj0)->info().geoms), pairs1(*mjcf1, (*mj1)->info().geoms);
  const MujocoInfo& info = (*mj0)->info();
  std::mt19937_64 rng(seed);
  RobotData data(model);
  for (int s = 0; s < poses; ++s) {
    const Eigen::VectorXd q = RandomConfiguration(model, rng);
    EXPECT_TRUE(ForwardKinematics(model, data, q).ok());
    PosedShapes posed;
    world.ShapePoses(model, data, &posed);
    std::vector<double> qpos(info.nq, 0.0);
    for (int j = 0; j < model.nq(); ++j) {
      const auto it = std::find(info.joints.begin(), info.joints.end(), model.DofName(j));
      qpos[info.joint_qpos[it - info.joints.begin()]] = q[j];
    }
    const std::map<int, double> overlapping = MujocoDistances(**mj0, pairs0, qpos);
    const std::map<int, double> within = MujocoDistances(**mj1, pairs1, qpos);
    for (int p = 0; p < static_cast<int>(world.pairs().size()); ++p) {
      const CollisionWorld::Pair& pair = world.pairs()[p];
      if (world.objects()[pair.a].body == 0 && world.objects()[pair.b].body == 0) continue;
      ++out.pairs_seen;
      const double ours = world.Distance(posed, p, DistanceQuery::kReport).distance +
                          (world.PairMargin(p) - world.options().margin);
      const bool theirs_overlap = overlapping.count(p) && overlapping.at(p) < 0.0;
      if (ours < 0.0) ++out.overlaps;
      if (ours < -band && !theirs_overlap) ++out.only_ours;
      if (ours > band && theirs_overlap) ++out.only_theirs;
      if (ours < 0.0 || ours > kMargin - band || !within.count(p)) continue;
      const double diff = std::abs(ours - within.at(p));
      const CollisionShape& sa = world.objects()[pair.a].shapes[0];
      const CollisionShape& sb = world.objects()[pair.b].shapes[0];
      const bool exact = world.objects()[pair.a].shapes.size() == 1 && world.objects()[pair.b].shapes.size() == 1 &&
                         ExactInMujoco(sa, sb);
      if (exact) {
        ++out.exact_compared;
        out.exact_worst = std::max(out.exact_worst, diff);
      } else {
        ++out.hull_compared;
        out.hull_worst = std::max(out.hull_worst, diff);
      }
    }
  }
  return out;
}

TEST(MujocoCrossCheck, OurCollisionDistancesAgreeWithMujocosOnRandomPoses) {
  // Both engines collide the same hull vertices; qhull's hull and ours agree
  // to rounding, so a pair within 0.1 mm of touching may go either way.
  constexpr double kBand = 1e-4;
  for (const std::string& path : ShippedRobotPaths()) {
    SCOPED_TRACE(path);
    auto model = LoadOrDie(path);
    std::vector<std::string> warnings;
    auto world = LoadCollisionWorld(*model, ObstacleSet{}, CollisionOptions{}, &warnings, true);
    ASSERT_TRUE(world.ok()) << world.status().message();
    const DistanceAgreement a = CompareDistances(*model, **world, 200, 3, kBand);
    std::printf("%s: %d pair distances (%d overlapping), %d said to overlap by us alone, %d by MuJoCo alone; "
                "within 30 mm: %d plane or primitive pairs, worst %.3g mm; %d hull pairs, worst %.3g mm (MPR)\n",
                path.c_str(), a.pairs_seen, a.overlaps, a.only_ours, a.only_theirs, a.exact_compared,
                a.exact_worst * 1e3, a.hull_compared, a.hull_worst * 1e3);
    EXPECT_GT(a.overlaps, 0);
    EXPECT_EQ(a.only_ours, 0);
    EXPECT_EQ(a.only_theirs, 0);
    EXPECT_LE(a.exact_worst, kBand);
  }
}


// Issue 29, item 1: the floating base. Our FloatingInverseDynamics against
// mj_inverse on a free joint, at random base poses, velocities and
// accelerations of every shipped robot; at rest it gives the fixed-base
// torques and a base force that carries the robot's weight; in free fall
// nothing.
TEST(MujocoCrossCheck, FloatingBaseInverseDynamicsAgreeWithMujocosFreeJoint) {
  for (const std::string& path : ShippedRobotPaths()) {
    SCOPED_TRACE(path);
    auto model = LoadOrDie(path);
    MjcfOptions options;
    options.floating_base = true;
    auto mjcf = BuildMjcf(*model, CollisionWorld(), options);
    ASSERT_TRUE(mjcf.ok()) << mjcf.status().message();
    auto mj = MujocoModel::Load(mjcf->xml, "robot.xml", path);
    ASSERT_TRUE(mj.ok()) << mj.status().message();
    const MujocoInfo& info = (*mj)->info();
    ASSERT_EQ(info.nv, model->nq() + 6);
    ASSERT_EQ(info.joints[0], kFloatingBase);
    std::vector<int> qpos(model->nq()), dof(model->nq());
    for (int j = 0; j < model->nq(); ++j) {
      const auto it = std::find(info.joints.begin(), info.joints.end(), model->DofName(j));
      ASSERT_NE(it, info.joints.end());
      qpos[j] = info.joint_qpos[it - info.joints.begin()];
      dof[j] = info.joint_dof[it - info.joints.begin()];
    }
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    RobotData data(*model);
    double worst = 0.0;
    for (int s = 0; s < 30; ++s) {
      const Eigen::VectorXd q = RandomConfiguration(*model, rng);
      const Eigen::VectorXd qd = RandomSymmetric(testing::VelocityLimits(*model), rng);
      const Eigen::VectorXd qdd = RandomSymmetric(Eigen::VectorXd::Constant(model->nq(), 10.0), rng);
      BaseMotion base;
      const Eigen::Quaterniond orientation = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized();
      base.world_from_base.rotation = orientation.toRotationMatrix();
      base.world_from_base.translation = Eigen::Vector3d(u(rng), u(rng), u(rng));
      base.angular_velocity = 2.0 * Eigen::Vector3d(u(rng), u(rng), u(rng));
      base.linear_velocity = Eigen::Vector3d(u(rng), u(rng), u(rng));
      base.angular_acceleration = 5.0 * Eigen::Vector3d(u(rng), u(rng), u(rng));
      base.linear_acceleration = 5.0 * Eigen::Vector3d(u(rng), u(rng), u(rng));
      BaseWrench wrench;
      Eigen::VectorXd tau(model->nq());
      ASSERT_TRUE(FloatingInverseDynamics(*model, data, base, q, qd, qdd, wrench, tau).ok());
      // MuJoCo's free joint: position, quaternion (w x y z); world linear and local angular velocity.
      std::vector<double> p(info.nq, 0.0), v(info.nv, 0.0), a(info.nv, 0.0);
      const Eigen::Matrix3d rt = base.world_from_base.rotation.transpose();
      const Eigen::Vector3d w_local = rt * base.angular_velocity, dw_local = rt * base.angular_acceleration;
      for (int k = 0; k < 3; ++k) {
        p[k] = base.world_from_base.translation[k];
        v[k] = base.linear_velocity[k];
        a[k] = base.linear_acceleration[k];
        v[3 + k] = w_local[k];
        a[3 + k] = dw_local[k];
      }
      p[3] = orientation.w();
      p[4] = orientation.x();
      p[5] = orientation.y();
      p[6] = orientation.z();
      for (int j = 0; j < model->nq(); ++j) {
        p[qpos[j]] = q[j];
        v[dof[j]] = qd[j];
        a[dof[j]] = qdd[j];
      }
      const std::vector<double> theirs = (*mj)->Inverse(p, v, a, true);
      const Eigen::Vector3d torque_local = rt * wrench.torque;
      double diff = 0.0, scale = 1.0;
      for (int k = 0; k < 3; ++k) {
        diff = std::max({diff, std::abs(wrench.force[k] - theirs[k]), std::abs(torque_local[k] - theirs[3 + k])});
        scale = std::max({scale, std::abs(wrench.force[k]), std::abs(torque_local[k])});
      }
      for (int j = 0; j < model->nq(); ++j) {
        diff = std::max(diff, std::abs(tau[j] - theirs[dof[j]]));
        scale = std::max(scale, std::abs(tau[j]));
      }
      worst = std::max(worst, diff / scale);
    }
    std::printf("%s: floating base against mj_inverse on a free joint: %.2g relative\n", path.c_str(), worst);
    EXPECT_LE(worst, 1e-6);
  }
}

TEST(FloatingBase, AtRestItCarriesTheWeightAndInFreeFallNothing) {
  for (const std::string& path : ShippedRobotPaths()) {
    SCOPED_TRACE(path);
    auto model = LoadOrDie(path);
    std::mt19937_64 rng(8);
    const Eigen::VectorXd q = RandomConfiguration(*model, rng);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model->nq());
    RobotData data(*model);
    BaseMotion rest;
    BaseWrench wrench;
    Eigen::VectorXd tau(model->nq()), fixed(model->nq());
    ASSERT_TRUE(FloatingInverseDynamics(*model, data, rest, q, zero, zero, wrench, tau).ok());
    ASSERT_TRUE(InverseDynamics(*model, data, q, zero, zero, fixed).ok());
    EXPECT_LE((tau - fixed).cwiseAbs().maxCoeff(), 1e-9 * std::max(1.0, fixed.cwiseAbs().maxCoeff()));
    double mass = 0.0;
    for (const Body& b : model->bodies()) mass += b.mass_properties.mass;
    EXPECT_NEAR((wrench.force + mass * model->gravity()).norm(), 0.0, 1e-9 * mass) << "the base carries the weight";
    BaseMotion falling;
    falling.linear_acceleration = model->gravity();
    ASSERT_TRUE(FloatingInverseDynamics(*model, data, falling, q, zero, zero, wrench, tau).ok());
    EXPECT_LE(wrench.force.norm() + wrench.torque.norm(), 1e-9 * mass);
    EXPECT_LE(tau.cwiseAbs().maxCoeff(), 1e-9 * mass) << "nothing holds a robot in free fall";
  }
}


TEST(FloatingBase, TheMassMatrixMapsAccelerationsToForcesAsTheInverseDynamicsDo) {
  // At fixed velocities the floating inverse dynamics are affine in the
  // accelerations: ID(a) - ID(0) = M [R^T dw; R^T dp; qdd], the base's
  // rows in its own coordinates.
  for (const std::string& path : ShippedRobotPaths()) {
    SCOPED_TRACE(path);
    auto model = LoadOrDie(path);
    const int n = model->nq();
    std::mt19937_64 rng(9);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    RobotData data(*model);
    Eigen::MatrixXd m(n + 6, n + 6);
    for (int s = 0; s < 10; ++s) {
      const Eigen::VectorXd q = RandomConfiguration(*model, rng);
      const Eigen::VectorXd qd = RandomSymmetric(testing::VelocityLimits(*model), rng);
      const Eigen::VectorXd qdd = RandomSymmetric(Eigen::VectorXd::Constant(n, 10.0), rng);
      BaseMotion base;
      base.world_from_base.rotation =
          Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
      base.angular_velocity = Eigen::Vector3d(u(rng), u(rng), u(rng));
      base.linear_velocity = Eigen::Vector3d(u(rng), u(rng), u(rng));
      BaseMotion accelerated = base;
      accelerated.angular_acceleration = 5.0 * Eigen::Vector3d(u(rng), u(rng), u(rng));
      accelerated.linear_acceleration = 5.0 * Eigen::Vector3d(u(rng), u(rng), u(rng));
      BaseWrench w0, w1;
      Eigen::VectorXd t0(n), t1(n);
      ASSERT_TRUE(FloatingInverseDynamics(*model, data, base, q, qd, Eigen::VectorXd::Zero(n), w0, t0).ok());
      ASSERT_TRUE(FloatingInverseDynamics(*model, data, accelerated, q, qd, qdd, w1, t1).ok());
      ASSERT_TRUE(FloatingMassMatrix(*model, data, q, m).ok());
      const Eigen::Matrix3d rt = base.world_from_base.rotation.transpose();
      Eigen::VectorXd a(n + 6), f(n + 6);
      a << rt * accelerated.angular_acceleration, rt * accelerated.linear_acceleration, qdd;
      f << rt * (w1.torque - w0.torque), rt * (w1.force - w0.force), t1 - t0;
      EXPECT_LE((m * a - f).cwiseAbs().maxCoeff(), 1e-9 * std::max(1.0, f.cwiseAbs().maxCoeff()));
      EXPECT_LE((m - m.transpose()).cwiseAbs().maxCoeff(), 1e-12 * m.cwiseAbs().maxCoeff());
      // The joint block is the fixed-base mass matrix.
      Eigen::MatrixXd fixed(n, n);
      ASSERT_TRUE(MassMatrix(*model, data, q, fixed).ok());
      EXPECT_LE((m.bottomRightCorner(n, n) - fixed).cwiseAbs().maxCoeff(), 1e-12 * fixed.cwiseAbs().maxCoeff());
    }
  }
}

}  // namespace
}  // namespace sketchmimic
