// The standing G1 (robot/stance.hpp, collision/stance_contacts.hpp): its soles
// and support polygon; the contact wrench the plan needs (the fixed root's
// wrench of FloatingInverseDynamics) against the rate of change of the
// robot's momentum by finite differences (CRBA's momentum, an independent
// path); PathDynamics' wrench coefficients against the wrench itself; the
// rows against the ZMP and friction they stand for; and the inputs refused.
#include "robot/stance.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <random>

#include "collision/collision_world.hpp"
#include "collision/stance_contacts.hpp"
#include "io/collision_io.hpp"
#include "robot/kinematics.hpp"
#include "support/test_support.hpp"

namespace sketchmimic {
namespace {

using ::testing::HasSubstr;

const StanceSettings& Feet() {
  static const StanceSettings s = [] {
    StanceSettings f;
    f.links = {"left_ankle_roll_link", "right_ankle_roll_link"};
    return f;
  }();
  return s;
}

std::shared_ptr<const RobotModel> StandingG1(const StanceSettings& s = Feet()) {
  auto model = StandingModel(testing::LoadOrDie(testing::SourcePath("robots/unitree_g1_29dof.urdf")), s);
  EXPECT_TRUE(model.ok()) << model.status().message();
  return model.ok() ? *model : nullptr;
}

TEST(Stance, TheG1StandsOnEightSolePointsAndItsCentreOfMassIsOverThem) {
  const auto model = StandingG1();
  ASSERT_TRUE(model);
  const Stance& st = *model->stance();
  EXPECT_EQ(st.links.size(), 2u);
  EXPECT_EQ(st.contacts.size(), 8u);  // four 5 mm spheres under each foot
  EXPECT_EQ(st.polygon.size(), 4u) << "the feet's outer heel and toe points";
  EXPECT_NEAR(st.weight, model->TotalMass() * 9.81, 1e-9);
  // At rest the ZMP is the centre of mass on the floor.
  RobotData d(*model);
  const Eigen::VectorXd q = model->NeutralConfiguration(), z = Eigen::VectorXd::Zero(model->nq());
  ContactWrench w;
  ASSERT_TRUE(StanceWrench(*model, d, q, z, z, w).ok());
  EXPECT_NEAR(w.force.z(), st.weight, 1e-9 * st.weight);
  const Eigen::Vector3d com = testing::CentreOfMass(*model, d, q);
  const Eigen::Vector3d zmp = FloorPoint(st, Zmp(st, w));
  EXPECT_NEAR(zmp.x(), com.x(), 1e-12);
  EXPECT_NEAR(zmp.y(), com.y(), 1e-12);
  EXPECT_GT(ShrunkMargin(st, Zmp(st, w)), 0.0);
  EXPECT_LT(BalanceRatio(st, w), 1.0);
  std::printf("G1 standing: polygon %zu vertices, resting ZMP %.1f mm inside the shrunk polygon, ratio %.3f\n",
              st.polygon.size(), 1000.0 * ShrunkMargin(st, Zmp(st, w)), BalanceRatio(st, w));
}

// The contact wrench (about the world origin) is the momentum's rate of
// change less the weight: d/dt (L, P) = (m_O, f) + (c x m g, m g).
TEST(Stance, TheContactWrenchIsTheRateOfChangeOfMomentumLessTheWeight) {
  const auto model = StandingG1();
  ASSERT_TRUE(model);
  std::mt19937_64 rng(29);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  RobotData d(*model);
  const int n = model->nq();
  for (int trial = 0; trial < 10; ++trial) {
    Eigen::VectorXd q0 = testing::RandomConfiguration(*model, rng), v(n), a(n);
    for (int j = 0; j < n; ++j) {
      v[j] = u(rng);
      a[j] = 2.0 * u(rng);
    }
    const auto q_at = [&](double t) -> Eigen::VectorXd { return q0 + v * t + 0.5 * a * t * t; };
    const double h = 1e-5;
    const Eigen::Matrix<double, 6, 1> rate =
        (testing::Momentum(*model, d, q_at(h), v + a * h) - testing::Momentum(*model, d, q_at(-h), v - a * h)) /
        (2.0 * h);
    BaseWrench base;
    Eigen::VectorXd tau(n);
    ASSERT_TRUE(FloatingInverseDynamics(*model, d, BaseMotion{}, q0, v, a, base, tau).ok());
    const Eigen::Vector3d mg = model->TotalMass() * model->gravity();
    const Eigen::Vector3d c = testing::CentreOfMass(*model, d, q0);
    EXPECT_LT((rate.head<3>() - (base.torque + c.cross(mg))).norm(), 1e-5 * (1.0 + rate.head<3>().norm()))
        << "trial " << trial;
    EXPECT_LT((rate.tail<3>() - (base.force + mg)).norm(), 1e-5 * (1.0 + rate.tail<3>().norm())) << "trial " << trial;
  }
}

TEST(Stance, PathDynamicsGivesTheBaseWrenchAlongAPath) {
  const auto model = StandingG1();
  ASSERT_TRUE(model);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  RobotData d(*model);
  const int n = model->nq();
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd q = testing::RandomConfiguration(*model, rng);
    Eigen::VectorXd dq(n), ddq(n), a(n), b(n), c(n), tau(n);
    for (int j = 0; j < n; ++j) {
      dq[j] = u(rng);
      ddq[j] = u(rng);
    }
    PathWrench pw;
    ASSERT_TRUE(PathDynamics(*model, d, q, dq, ddq, a, b, c, &pw).ok());
    const double sd = 1.3 * u(rng), sdd = 2.0 * u(rng);
    BaseWrench w;
    ASSERT_TRUE(FloatingInverseDynamics(*model, d, BaseMotion{}, q, dq * sd, dq * sdd + ddq * sd * sd, w, tau).ok());
    const Eigen::Vector3d f = pw.a.force * sdd + pw.b.force * sd * sd + pw.c.force;
    const Eigen::Vector3d m = pw.a.torque * sdd + pw.b.torque * sd * sd + pw.c.torque;
    EXPECT_LT((f - w.force).norm(), 1e-9 * (1.0 + w.force.norm())) << "trial " << trial;
    EXPECT_LT((m - w.torque).norm(), 1e-9 * (1.0 + w.torque.norm())) << "trial " << trial;
    EXPECT_LT((a * sdd + b * sd * sd + c - tau).norm(), 1e-9 * (1.0 + tau.norm())) << "the joints' torques too";
  }
}

// Rows <= 0 exactly when the ZMP is inside the shrunk polygon and the force
// inside the octagonal pyramid; ZmpFrictionRatio is 1 on that boundary (the
// yaw moment, which the rows leave free, is BalanceRatio's: see ContactSplit).
TEST(Stance, TheRowsHoldExactlyWhenTheZmpIsInsideAndTheForceInItsPyramid) {
  const auto model = StandingG1();
  ASSERT_TRUE(model);
  const Stance& st = *model->stance();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd rows(st.num_rows());
  int inside = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    ContactWrench w;
    w.force = Eigen::Vector3d(0.5 * u(rng), 0.5 * u(rng), 1.0 + 0.2 * u(rng)) * st.weight;
    const Eigen::Vector2d p(0.15 * u(rng), 0.2 * u(rng));  // the ZMP we put there
    const Eigen::Vector3d arm = FloorPoint(st, p) - st.origin;
    w.moment = arm.cross(w.force) + Eigen::Vector3d(0, 0, 5.0 * u(rng));  // plus a free yaw moment
    ASSERT_LT((Zmp(st, w) - p).norm(), 1e-12);
    BalanceRows(st, w, rows);
    bool zmp_in = ShrunkMargin(st, p) >= 0.0;
    const double fn = w.force.z();
    bool friction_in = true;
    for (int k = 0; k < 8; ++k) {
      const double th = k * M_PI / 4.0;
      friction_in &=
          w.force.x() * std::cos(th) + w.force.y() * std::sin(th) <= st.settings.friction * std::cos(M_PI / 8) * fn;
    }
    EXPECT_EQ(rows.maxCoeff() <= 0.0, zmp_in && friction_in) << "trial " << trial;
    if (zmp_in && friction_in) ++inside;
    const double ratio = ZmpFrictionRatio(st, w);  // what the rows hold: the yaw aside
    if (zmp_in && std::hypot(w.force.x(), w.force.y()) <= st.settings.friction * fn) EXPECT_LE(ratio, 1.0);
    if (!zmp_in) EXPECT_GT(ratio, 1.0);
  }
  EXPECT_GT(inside, 100) << "the sweep should cover both sides";
}

TEST(Stance, AStanceThatCannotBeIsRefusedNamingTheLink) {
  const auto g1 = testing::LoadOrDie(testing::SourcePath("robots/unitree_g1_29dof.urdf"));
  const auto refused = [&](StanceSettings s) {
    auto m = StandingModel(g1, s);
    return m.ok() ? std::string() : m.status().message();
  };
  StanceSettings s = Feet();
  s.links = {"left_ankle_roll_link", "pelvis"};
  EXPECT_THAT(refused(s), HasSubstr("'pelvis' does not rest on the floor"));
  s.links = {"left_foot"};
  EXPECT_THAT(refused(s), HasSubstr("no link 'left_foot'"));
  s.links = {"left_ankle_roll_link", "left_ankle_roll_link"};
  EXPECT_THAT(refused(s), HasSubstr("twice"));
  s = Feet();
  s.margin = 0.2;
  EXPECT_THAT(refused(s), HasSubstr("narrower than twice the margin"));
  s = Feet();
  s.friction = 0.0;
  EXPECT_THAT(refused(s), HasSubstr("friction (--friction)"));
  s = Feet();
  s.links = {"left_ankle_roll_link"};  // one foot: a rectangle, fine
  EXPECT_EQ(refused(s), "");
  const auto arm = testing::LoadOrDie(testing::SourcePath("robots/planar4.urdf"));
  s.links = {arm->links().back().name};
  auto m = StandingModel(arm, s);
  ASSERT_FALSE(m.ok());
}

// The Collisions panel's "feet": the links that rest on the floor in the
// neutral pose, never the root (an arm's base sits on its floor).
TEST(Stance, TheFeetAreTheLinksOnTheFloorButTheRoot) {
  const auto feet = [](const std::string& urdf) {
    const auto model = testing::LoadOrDie(testing::SourcePath(urdf));
    auto shapes = LoadRobotCollisionShapes(*model, nullptr);
    EXPECT_TRUE(shapes.ok()) << urdf;
    return shapes.ok() ? LinksOnFloor(*model, *shapes, FloorObstacle(*model, *shapes)) : std::vector<std::string>{};
  };
  EXPECT_THAT(feet("robots/unitree_g1_29dof.urdf"),
              ::testing::ElementsAre("left_ankle_roll_link", "right_ankle_roll_link"));
  EXPECT_THAT(feet("robots/staubli_tx90l.urdf"), ::testing::IsEmpty());
  EXPECT_THAT(feet("robots/planar4.urdf"), ::testing::IsEmpty());
}

// The centre of mass the editor draws is where the ZMP is when the robot
// stands still (the dynamics' wrench: an independent path), at random poses
// of the arms and waist.
TEST(Stance, TheCentreOfMassIsTheZmpAtRest) {
  const auto model = StandingG1();
  ASSERT_TRUE(model);
  const Stance& st = *model->stance();
  std::mt19937 rng(7);
  RobotData d(*model);
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(model->nq());
  for (int trial = 0; trial < 10; ++trial) {
    Eigen::VectorXd q = model->NeutralConfiguration();
    for (int j = 0; j < model->nq(); ++j) {
      if (st.chain[j]) continue;  // the legs stay where it stands
      const DofLimits& l = model->limits()[j];
      q[j] = std::uniform_real_distribution<double>(l.lower, l.upper)(rng);
    }
    ContactWrench w;
    ASSERT_TRUE(StanceWrench(*model, d, q, z, z, w).ok());
    ASSERT_TRUE(ForwardKinematics(*model, d, q).ok());
    const Eigen::Vector3d com = CentreOfMass(*model, d);
    const Eigen::Vector3d zmp = FloorPoint(st, Zmp(st, w));
    EXPECT_NEAR((com - zmp).dot(st.t1), 0.0, 1e-12);
    EXPECT_NEAR((com - zmp).dot(st.t2), 0.0, 1e-12);
  }
}

// The centre of mass's Jacobian (stage 1's balance term) against central
// differences of the centre of mass, on every shipped robot's random poses.
TEST(Stance, TheCentreOfMassJacobianIsItsDerivative) {
  for (const char* urdf : {"robots/planar4.urdf", "robots/staubli_tx90l.urdf", "robots/unitree_g1_29dof.urdf"}) {
    const auto model = testing::LoadOrDie(testing::SourcePath(urdf));
    RobotData d(*model);
    std::mt19937 rng(3);
    Eigen::Matrix3Xd jacobian(3, model->nq());
    for (int trial = 0; trial < 5; ++trial) {
      Eigen::VectorXd q(model->nq());
      for (int j = 0; j < model->nq(); ++j) {
        const DofLimits& l = model->limits()[j];
        q[j] = std::uniform_real_distribution<double>(std::max(l.lower, -3.0), std::min(l.upper, 3.0))(rng);
      }
      ASSERT_TRUE(ForwardKinematics(*model, d, q).ok());
      CentreOfMassJacobian(*model, d, jacobian);
      constexpr double h = 1e-6;
      for (int j = 0; j < model->nq(); ++j) {
        Eigen::VectorXd a = q, b = q;
        a[j] += h;
        b[j] -= h;
        ASSERT_TRUE(ForwardKinematics(*model, d, a).ok());
        const Eigen::Vector3d ca = CentreOfMass(*model, d);
        ASSERT_TRUE(ForwardKinematics(*model, d, b).ok());
        const Eigen::Vector3d fd = (ca - CentreOfMass(*model, d)) / (2 * h);
        EXPECT_LT((fd - jacobian.col(j)).norm(), 1e-8) << urdf << " " << model->DofName(j);
      }
    }
  }
}

}  // namespace
}  // namespace sketchmimic
