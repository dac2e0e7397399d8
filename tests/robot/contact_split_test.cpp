// The sole forces of a standing G1 (robot/contact_split.hpp): they sum to
// the contact wrench, each stays in its friction cone when the ratio says
// it balances, a yaw moment no sole forces could hold is refused though the
// ZMP and friction rows hold, and the legs' torques with those forces on the
// feet agree with KDL's inverse dynamics given the same external forces.
#include "robot/contact_split.hpp"

#include <gtest/gtest.h>

#include <kdl/treeidsolver_recursive_newton_euler.hpp>
#include <random>

#include "io/collision_io.hpp"
#include "reference/kdl_reference.hpp"
#include "robot/dynamics.hpp"
#include "robot/kinematics.hpp"
#include "support/test_support.hpp"

namespace sketchmimic {
namespace {

std::shared_ptr<const RobotModel> StandingG1() {
  StanceSettings feet;
  feet.links = {"left_ankle_roll_link", "right_ankle_roll_link"};
  auto model = StandingModel(testing::LoadOrDie(testing::SourcePath("robots/unitree_g1_29dof.urdf")), feet);
  EXPECT_TRUE(model.ok()) << model.status().message();
  return model.ok() ? *model : nullptr;
}

// A wrench whose ZMP is at p (floor coordinates from O), plus a yaw moment.
ContactWrench WrenchAt(const Stance& st, const Eigen::Vector3d& force, const Eigen::Vector2d& p, double yaw) {
  ContactWrench w;
  w.force = force;
  w.moment = (FloorPoint(st, p) - st.origin).cross(force) + yaw * st.normal;
  return w;
}

TEST(ContactSplit, TheSoleForcesSumToTheWrenchAndStayInTheirConesWhenTheRatioSaysSo) {
  const auto model = StandingG1();
  ASSERT_TRUE(model);
  const Stance& st = *model->stance();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  ContactSplit split;
  int balanced = 0, yaw_refused = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Eigen::Vector3d force = Eigen::Vector3d(0.4 * u(rng), 0.4 * u(rng), 1.0 + 0.2 * u(rng)) * st.weight;
    const Eigen::Vector2d p(0.12 * u(rng), 0.15 * u(rng));
    if (ShrunkMargin(st, p) < 0.0) continue;  // the split's promise is for a ZMP inside
    const ContactWrench w = WrenchAt(st, force, p, 20.0 * u(rng));
    const double ratio = SplitContactWrench(st, w, split);
    ASSERT_EQ(ratio, BalanceRatio(st, w));
    // Never below what the rows hold: the yaw only adds to the shear.
    EXPECT_GE(ratio, ZmpFrictionRatio(st, w) - 1e-12) << "trial " << trial;
    Eigen::Vector3d sum_f = Eigen::Vector3d::Zero(), sum_m = Eigen::Vector3d::Zero();
    double share = 0.0;
    for (size_t i = 0; i < st.points.size(); ++i) {
      ASSERT_GE(split.share[i], 0.0);
      share += split.share[i];
      sum_f += split.force[i];
      // The floor point under the sole point: the polygon's plane.
      sum_m += (FloorPoint(st, st.sole[i]) - st.origin).cross(split.force[i]);
      if (ratio <= 1.0) {
        const Eigen::Vector3d& f = split.force[i];
        const double fn = f.dot(st.normal);
        EXPECT_LE((f - fn * st.normal).norm(), st.settings.friction * fn + 1e-9 * st.weight)
            << "point " << i << " trial " << trial;
      }
    }
    EXPECT_NEAR(share, 1.0, 1e-12);
    EXPECT_LT((sum_f - w.force).norm(), 1e-9 * st.weight) << "trial " << trial;
    EXPECT_LT((sum_m - w.moment).norm(), 1e-9 * st.weight) << "trial " << trial;
    if (ratio <= 1.0) ++balanced;
    if (ratio > 1.0 && ZmpFrictionRatio(st, w) <= 1.0) ++yaw_refused;
  }
  EXPECT_GT(balanced, 100) << "the sweep should cover both sides";
  EXPECT_GT(yaw_refused, 10) << "and the yaw's own refusals";
}

// Standing still, a yaw moment M about the ZMP needs sole shear |t_i| with
// sum |x_i - p| |t_i| >= |M|: beyond mu f_n max_i |x_i - p| no forces in
// their cones can hold it. The ZMP and friction rows hold at any M (they
// leave the yaw free); the ratio must not.
TEST(ContactSplit, AYawMomentNoSoleForcesCouldHoldIsRefusedThoughTheRowsHold) {
  const auto model = StandingG1();
  ASSERT_TRUE(model);
  const Stance& st = *model->stance();
  const Eigen::Vector2d p = Eigen::Vector2d::Zero();  // O, inside
  double reach = 0.0;
  for (const Eigen::Vector2d& x : st.sole) reach = std::max(reach, (x - p).norm());
  const double fn = st.weight, bound = st.settings.friction * fn * reach;
  Eigen::VectorXd rows(st.num_rows());
  for (const double yaw : {1.01 * bound, 2.0 * bound, -1.01 * bound}) {
    const ContactWrench w = WrenchAt(st, fn * st.normal, p, yaw);
    BalanceRows(st, w, rows);
    EXPECT_LE(rows.maxCoeff(), 0.0) << "the rows leave the yaw free";
    EXPECT_GT(BalanceRatio(st, w), 1.0) << "yaw " << yaw << " N m, at most " << bound << " can be held";
  }
  // A small twist holds.
  EXPECT_LT(BalanceRatio(st, WrenchAt(st, fn * st.normal, p, 0.05 * bound)), 1.0);
  ContactSplit split;
  SplitContactWrench(st, WrenchAt(st, fn * st.normal, p, bound), split);
  std::printf("G1 standing still: the soles hold a yaw moment of %.1f N m by this split (%.1f N m at most by any)\n",
              bound / split.ratio, bound);
}

// The legs' torques: the root-held inverse dynamics (legs hanging) less the
// sole forces through the legs' Jacobians, against KDL's tree inverse
// dynamics given those forces as external wrenches on the feet.
TEST(ContactSplit, TheLegsTorquesMatchKdlWithTheSoleForcesOnTheFeet) {
  const auto model = StandingG1();
  ASSERT_TRUE(model);
  const Stance& st = *model->stance();
  const int n = model->nq();
  std::map<std::string, double> armature;
  for (int j = 0; j < n; ++j) armature[model->DofName(j)] = model->limits()[j].armature;
  const auto ref = testing::BuildKdlReference(testing::SourcePath("robots/unitree_g1_29dof.urdf"), armature);
  const KDL::Vector g(model->gravity().x(), model->gravity().y(), model->gravity().z());
  KDL::TreeIdSolver_RNE solver(ref.tree, g);
  RobotData d(*model);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const std::vector<bool> legs = StanceChainJoints(*model);
  for (int trial = 0; trial < 20; ++trial) {
    // The legs at the standing pose, the rest moving.
    Eigen::VectorXd q = testing::RandomConfiguration(*model, rng), qd(n), qdd(n);
    for (int j = 0; j < n; ++j) {
      qd[j] = legs[j] ? 0.0 : 0.5 * u(rng);
      qdd[j] = legs[j] ? 0.0 : 2.0 * u(rng);
      if (legs[j]) q[j] = st.standing_pose[j];
    }
    ContactWrench w;
    Eigen::VectorXd tau(n);
    ASSERT_TRUE(StanceWrench(*model, d, q, qd, qdd, w, &tau).ok());
    Eigen::VectorXd hanging(n);
    BaseWrench base;
    ASSERT_TRUE(FloatingInverseDynamics(*model, d, BaseMotion{}, q, qd, qdd, base, hanging).ok());
    EXPECT_GT((tau - hanging).cwiseAbs().maxCoeff(), 1.0) << "the soles carry the body: the legs' torques change";
    ContactSplit split;
    SplitContactWrench(st, w, split);
    ASSERT_TRUE(ForwardKinematics(*model, d, q).ok());
    KDL::WrenchMap external;
    for (size_t c = 0; c < st.contacts.size(); ++c) {
      const int link = st.contacts[c].link;
      const Transform pose = LinkPose(*model, d, link);
      // On the segment, in its frame, about its origin.
      const Eigen::Vector3d f = pose.rotation.transpose() * split.force[c];
      const Eigen::Vector3d m = pose.rotation.transpose() * (st.points[c] - pose.translation).cross(split.force[c]);
      KDL::Wrench& e = external[model->links()[link].name];
      e += KDL::Wrench(KDL::Vector(f.x(), f.y(), f.z()), KDL::Vector(m.x(), m.y(), m.z()));
    }
    KDL::JntArray kq(n), kqd(n), kqdd(n), ktau(n);
    for (int i = 0; i < n; ++i) {
      const int ki = ref.q_index_of_joint.at(model->DofName(i));
      kq(ki) = q[i];
      kqd(ki) = qd[i];
      kqdd(ki) = qdd[i];
    }
    ASSERT_GE(solver.CartToJnt(kq, kqd, kqdd, external, ktau), 0);
    for (int i = 0; i < n; ++i) {
      const double expected = ktau(ref.q_index_of_joint.at(model->DofName(i)));
      EXPECT_NEAR(tau[i], expected, 1e-9 * std::max(1.0, std::abs(expected)))
          << model->DofName(i) << " trial " << trial;
    }
  }
}

}  // namespace
}  // namespace sketchmimic
