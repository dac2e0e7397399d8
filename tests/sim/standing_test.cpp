// The free-standing G1 (issue 29): standing still it stays put in MuJoCo
// with a free base; the golf swing planned with its pelvis bolted to the
// world falls; planned standing (the legs held, the ZMP and friction rows in
// stage 2) it is certified balanced, its ZMP agrees with the one a finite
// difference of the result's momentum gives, and it stays up in the replay;
// without the balance rows (--no-balance) the certificate says so.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "io/collision_io.hpp"
#include "io/scene_io.hpp"
#include "io/scene_replay.hpp"
#include "robot/contact_split.hpp"
#include "robot/kinematics.hpp"
#include "robot/stance.hpp"
#include "sim/simulate.hpp"
#include "solve/certificate.hpp"
#include "solve/settings.hpp"
#include "solve/sketch_solver.hpp"
#include "support/examples.hpp"
#include "support/test_support.hpp"
#include "timing/sampling.hpp"

namespace sketchmimic {
namespace {

using ::testing::HasSubstr;

StanceSettings Feet(bool balance = true) {
  StanceSettings f;
  f.links = {"left_ankle_roll_link", "right_ankle_roll_link"};
  f.balance = balance;
  return f;
}

std::shared_ptr<const RobotModel> StandingG1(bool balance = true) {
  auto model = StandingModel(testing::LoadOrDie(testing::SourcePath("robots/unitree_g1_29dof.urdf")), Feet(balance));
  EXPECT_TRUE(model.ok()) << model.status().message();
  return model.ok() ? *model : nullptr;
}

// The robot held at its neutral pose for `seconds`, at 100 Hz.
SampledTrajectory Still(const RobotModel& model, double seconds) {
  SampledTrajectory s;
  s.joint_names = model.DofNames();
  const int rows = static_cast<int>(seconds * 100) + 1;
  s.q = model.NeutralConfiguration().transpose().replicate(rows, 1);
  s.qd = Eigen::MatrixXd::Zero(rows, model.nq());
  s.qdd = s.qd;
  for (int k = 0; k < rows; ++k) s.t.push_back(k * 0.01);
  return s;
}

TEST(Standing, TheG1StandsStillOnItsFeetInMuJoCo) {
  const auto model = StandingG1();
  ASSERT_TRUE(model);
  auto r = SimulateTrajectory(*model, CollisionWorld(), Still(*model, 3.0), {}, SimulateOptions{});
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_TRUE(r->standing);
  EXPECT_TRUE(r->tracked) << r->first_failure;
  EXPECT_TRUE(r->stance.upright);
  EXPECT_DOUBLE_EQ(r->timestep, 0.0005) << "a standing replay steps at 0.5 ms";
  for (const FootTracking& f : r->stance.feet) {
    EXPECT_LT(f.max_slip, 0.001) << f.link;
    EXPECT_LT(f.max_lift, 0.0002) << f.link;
  }
  EXPECT_LT(r->stance.max_base_drift, 0.002);
}

// A hostile file: the robot "stands" while a leg moves. The rows assume the
// soles where they stand, so the certificate refuses the motion outright
// rather than judge a ZMP over feet that are not there.
TEST(Standing, AMotionThatMovesAFootIsNotCertifiedStanding) {
  const auto model = StandingG1();
  ASSERT_TRUE(model);
  SampledTrajectory s = Still(*model, 1.0);
  const int knee = *model->FindDof("left_knee_joint");
  for (int k = 0; k < s.samples(); ++k) {  // a slow, smooth knee bend: within every joint limit
    const double u = s.t[k];
    s.q(k, knee) = 0.05 * u * u * (3.0 - 2.0 * u);
    s.qd(k, knee) = 0.05 * 6.0 * u * (1.0 - u);
    s.qdd(k, knee) = 0.05 * (6.0 - 12.0 * u);
  }
  const Certificate c = CertifySamples(*model, s, CertificateOptions{});
  EXPECT_FALSE(c.feasible());
  EXPECT_THAT(DescribeRatios(*model, c.limits.ratios, true), HasSubstr("the feet move (left_knee_joint"));
  // Bolted to the world, the same motion is fine.
  auto bolted = testing::LoadOrDie(testing::SourcePath("robots/unitree_g1_29dof.urdf"));
  EXPECT_TRUE(CertifySamples(*bolted, s, CertificateOptions{}).feasible());
}

// The shipped swing, planned with the pelvis bolted to the world: on its feet it falls.
TEST(Standing, TheFixedPelvisGolfSwingFallsOnAFreeBase) {
  auto scene = LoadSceneReplay(testing::SourcePath("assets/scenes/g1_golf.scene.json"));
  ASSERT_TRUE(scene.ok()) << scene.status().message();
  auto standing = StandingModel(scene->model, Feet());
  ASSERT_TRUE(standing.ok()) << standing.status().message();
  auto r = SimulateTrajectory(**standing, *scene->world, scene->planned, scene->SimulatedPoints(), SimulateOptions{});
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_FALSE(r->tracked);
  EXPECT_FALSE(r->stance.upright) << "tilt " << r->stance.final_tilt;
  EXPECT_THAT(::testing::PrintToString(r->failures), HasSubstr("lifted"));
  EXPECT_THAT(::testing::PrintToString(r->failures), HasSubstr("fell"));
}

struct GolfSolve {
  std::shared_ptr<const RobotModel> model;
  std::shared_ptr<const CollisionWorld> world;
  std::vector<SimulatedPoint> points;
  SolveResult result;
};

// The golf swing's three strokes on the standing G1, as the shipped scene solves them.
void SolveStandingGolf(bool balance, GolfSolve& out) {
  out.model = StandingG1(balance);
  ASSERT_TRUE(out.model);
  const std::vector<MimicTarget> targets = testing::G1GolfTargets(*out.model);
  for (const MimicTarget& t : targets) out.points.push_back({out.model->links()[t.point.link].name, t.point, nullptr});
  auto scene = ReadSceneFile(testing::SourcePath("assets/scenes/g1_golf.scene.json"));
  ASSERT_TRUE(scene.ok()) << scene.status().message();
  CollisionSettings c = *scene->collision;
  auto world = LoadCollisionWorld(*out.model, c, nullptr);
  ASSERT_TRUE(world.ok()) << world.status().message();
  out.world = *world;
  SolveOptions o;
  o.geometric.control_points = 24;
  o.geometric.alpha = 1e-8;
  o.timing.beta = 800.0;
  o.timing.gamma = 0.01;
  o.geometric.collision = out.world;
  auto solver = SketchSolver::Create(out.model, targets);
  ASSERT_TRUE(solver.ok()) << solver.status().message();
  auto solved = (*solver)->Solve(o);
  ASSERT_TRUE(solved.ok()) << solved.status().message();
  out.result = std::move(*solved);
}

TEST(Standing, TheStandingGolfSwingIsCertifiedBalancedWithTheFiniteDifferenceZmpInsideAndStaysUp) {
  GolfSolve g;
  SolveStandingGolf(true, g);
  if (HasFatalFailure()) return;
  const SolveMetrics& m = g.result.metrics;
  EXPECT_TRUE(m.feasible) << DescribeRatios(*g.model, m.ratios, true);
  EXPECT_TRUE(m.collision_free());
  EXPECT_TRUE(m.balance_checked);
  EXPECT_LE(m.ratios[LimitKind::kBalance].ratio, 1.001);
  EXPECT_GT(m.ratios[LimitKind::kBalance].ratio, 0.99) << "the balance binds: that is why it takes longer";
  EXPECT_GT(m.binding.share[static_cast<int>(LimitKind::kBalance)], 0.0);

  // The ZMP from the momentum's finite differences: f = m (c'' - g),
  // m_O = L' - c x m g about the world origin, then about the stance's O.
  const Stance& st = *g.model->stance();
  auto samples = SampleTrajectory(*g.model, g.result.trajectory, 1000.0);
  ASSERT_TRUE(samples.ok()) << samples.status().message();
  RobotData d(*g.model);
  const double h = 1e-3, mass = g.model->TotalMass();
  const Eigen::Vector3d gravity = g.model->gravity();
  const std::vector<bool> legs = StanceChainJoints(*g.model);
  double worst_gap = 0.0, least_margin = INFINITY;
  double worst_yaw = 0.0, worst_shear = 0.0, worst_total_shear = 0.0;  // the soles' split (robot/contact_split)
  ContactSplit split;
  for (int k = 1; k + 1 < samples->samples(); k += 7) {
    const auto q = [&](int i) -> Eigen::VectorXd { return samples->q.row(i).transpose(); };
    const auto qd = [&](int i) -> Eigen::VectorXd { return samples->qd.row(i).transpose(); };
    const Eigen::Vector3d c_dd =
        (testing::CentreOfMass(*g.model, d, q(k + 1)) - 2.0 * testing::CentreOfMass(*g.model, d, q(k)) +
         testing::CentreOfMass(*g.model, d, q(k - 1))) /
        (h * h);
    const Eigen::Vector3d l_d =
        (testing::Momentum(*g.model, d, q(k + 1), qd(k + 1)) - testing::Momentum(*g.model, d, q(k - 1), qd(k - 1)))
            .head<3>() /
        (2 * h);
    ContactWrench fd;
    fd.force = mass * (c_dd - gravity);
    const Eigen::Vector3d c = testing::CentreOfMass(*g.model, d, q(k));
    const Eigen::Vector3d m_world = l_d - c.cross(mass * gravity);
    fd.moment = m_world - st.origin.cross(fd.force);
    ContactWrench planned;
    ASSERT_TRUE(StanceWrench(*g.model, d, q(k), qd(k), samples->qdd.row(k).transpose(), planned).ok());
    const Eigen::Vector2d zmp_fd = Zmp(st, fd), zmp = Zmp(st, planned);
    SplitContactWrench(st, planned, split);
    worst_yaw = std::max(worst_yaw, std::abs(split.yaw));
    worst_shear = std::max(worst_shear, split.friction_use);
    worst_total_shear =
        std::max(worst_total_shear, std::hypot(planned.force.dot(st.t1), planned.force.dot(st.t2)) /
                                        (st.settings.friction * planned.force.dot(st.normal)));
    worst_gap = std::max(worst_gap, (zmp_fd - zmp).norm());
    least_margin = std::min(least_margin, ShrunkMargin(st, zmp_fd));
    for (int j = 0; j < g.model->nq(); ++j) {
      if (legs[j]) ASSERT_EQ(samples->q(k, j), g.model->NeutralConfiguration()[j]) << "a leg moved: " << j;
    }
  }
  std::printf(
      "standing golf: %.3f s, ZMP (finite differences) %.2f mm from "
      "the planned one at worst, %.2f mm inside "
      "the shrunk polygon at least\n",
      g.result.trajectory.duration(), 1000.0 * worst_gap, 1000.0 * least_margin);
  std::printf("standing golf: yaw moment up to %.1f N m; the soles' shear uses %.3f of their cones at worst (the "
              "total force's %.3f)\n",
              worst_yaw, worst_shear, worst_total_shear);
  EXPECT_LT(worst_shear, 0.9) << "the yaw is held with room to spare";
  EXPECT_LT(worst_gap, 0.002);
  EXPECT_GT(least_margin, -0.001);

  // It stays up in MuJoCo with a free base.
  auto planned = SampleTrajectory(*g.model, g.result.trajectory, 1000.0);
  ASSERT_TRUE(planned.ok());
  auto r = SimulateTrajectory(*g.model, *g.world, *planned, g.points, SimulateOptions{});
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_TRUE(r->tracked) << r->first_failure;
  EXPECT_TRUE(r->stance.upright);
  EXPECT_LT(r->stance.max_base_drift, 0.05);
  for (const FootTracking& f : r->stance.feet) {
    EXPECT_LT(f.max_slip, 0.01) << f.link;
    EXPECT_LT(f.max_lift, 0.005) << f.link;
  }
}

TEST(Standing, WithoutTheBalanceRowsTheCertificateSaysTheSwingDoesNotBalance) {
  GolfSolve g;
  SolveStandingGolf(false, g);
  if (HasFatalFailure()) return;
  const SolveMetrics& m = g.result.metrics;
  EXPECT_FALSE(m.feasible);
  EXPECT_TRUE(m.balance_checked);
  EXPECT_GT(m.ratios[LimitKind::kBalance].ratio, 1.5);
  // The planner's own limits hold; the legs' torques need not: with the ZMP
  // past the soles no forces on them can carry the body, and the nearest
  // ones load an ankle past its effort (left_ankle_pitch_joint, 1.16).
  for (const LimitKind kind : {LimitKind::kVelocity, LimitKind::kAcceleration, LimitKind::kJerk}) {
    EXPECT_LT(m.ratios[kind].ratio, 1.001) << LimitKindName(kind) << ": " << DescribeRatios(*g.model, m.ratios, true);
  }
}

// Stage 1 keeps the resting centre of mass over the feet (issue 29, item 2):
// both hands swept back and up. Bolted, the G1 follows them by leaning its
// waist back; standing, that lean put the centre of mass behind the heels
// and stage 2 refused the path ("cannot stand ... even at rest"). Now the
// balance term bends the path: the hands still follow (within 0.2 mm RMS),
// the centre of mass stays inside the shrunk polygon at 2,000 points of the
// path (not only stage 1's), and the result is certified balanced.
TEST(Standing, StageOneKeepsTheCentreOfMassOverTheFeetWhereTheBoltedPathLeansOff) {
  const auto model = StandingG1();
  ASSERT_TRUE(model);
  std::vector<MimicTarget> targets;
  for (const double side : {-1.0, 1.0}) {
    Sketch s;
    s.source = "lean back";
    for (int i = 0; i <= 100; ++i) {
      const double u = 0.5 - 0.5 * std::cos(M_PI * i / 100.0);
      s.t.push_back(0.015 * i);
      s.x.push_back(Eigen::Vector3d(0.24, 0.152 * side, 0.095) +
                    u * Eigen::Vector3d(-0.44, 0.098 * side, 0.305));
    }
    targets.push_back({RobotPoint{*model->FindLink(side < 0 ? "right_rubber_hand" : "left_rubber_hand"),
                                  Eigen::Vector3d::Zero()},
                       s, 1.0});
  }
  const Stance& st = *model->stance();
  const auto lowest_margin = [&](const JointPath& path) {
    RobotData d(*model);
    Eigen::VectorXd q;
    double lowest = INFINITY;
    for (int k = 0; k <= 2000; ++k) {
      path.Evaluate(k / 2000.0, &q);
      EXPECT_TRUE(ForwardKinematics(*model, d, q).ok());
      const Eigen::Vector3d c = CentreOfMass(*model, d) - st.origin;
      lowest = std::min(lowest, ShrunkMargin(st, Eigen::Vector2d(c.dot(st.t1), c.dot(st.t2))));
    }
    return lowest;
  };
  // Bolted (the same robot without its stance), the path leans off the feet.
  const auto bolted = testing::LoadOrDie(testing::SourcePath("robots/unitree_g1_29dof.urdf"));
  auto b = SketchSolver::Create(bolted, targets);
  ASSERT_TRUE(b.ok());
  auto leaned = (*b)->Solve(SolveOptions{});
  ASSERT_TRUE(leaned.ok()) << leaned.status().message();
  EXPECT_LT(lowest_margin(leaned->trajectory.path), -0.002) << "the bolted path's centre of mass is behind the heels";
  auto solver = SketchSolver::Create(model, targets);
  ASSERT_TRUE(solver.ok());
  auto r = (*solver)->Solve(SolveOptions{});
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_TRUE(r->metrics.feasible);
  EXPECT_TRUE(r->metrics.balance_checked);
  EXPECT_LT(std::sqrt(r->metrics.geometric_mse), 2e-4);
  EXPECT_GE(r->metrics.diagnostics.stage1_com_margin, 0.0);
  EXPECT_GT(lowest_margin(r->trajectory.path), -5e-4) << "inside (to 0.5 mm) between stage 1's points too";
  std::printf("lean back standing: %.3f s, hands %.3f mm RMS off, resting COM >= %.1f mm inside at stage 1's points, "
              "%.1f mm densely (bolted: %.1f mm)\n",
              r->metrics.duration, 1e3 * std::sqrt(r->metrics.geometric_mse), 1e3 * r->metrics.diagnostics.stage1_com_margin,
              1e3 * lowest_margin(r->trajectory.path), 1e3 * lowest_margin(leaned->trajectory.path));
}

// The feet's yaw (robot/contact_split): both hands swung round the body in
// 0.3 s, as fast as the limits allow. Stage 2's rows (the ZMP and the
// friction pyramid on the total force) leave the yaw moment free: its
// fastest timing holds every row (the ZMP on the shrunk polygon's edge)
// while the soles need 3 % more friction than they have to hold the twist
// as well, which the certificate used to call balanced. It now refuses that
// timing; the uniform slowdown takes the swing down until the soles hold
// it, and the certified one stands in MuJoCo.
// Both hands swung round the body at shoulder height, 0.3 s a swing, and
// back again `swings` - 1 times.
std::vector<MimicTarget> SpunArms(const RobotModel& model, int swings) {
  std::vector<MimicTarget> targets;
  for (const auto& [link, from, to] : {std::tuple{"left_rubber_hand", 80.0, -20.0},
                                       std::tuple{"right_rubber_hand", 20.0, -80.0}}) {
    Sketch s;
    s.source = "spin";
    for (int i = 0; i <= 40 * swings; ++i) {
      const int k = i % 80;
      const double u = 0.5 - 0.5 * std::cos(M_PI * (k <= 40 ? k : 80 - k) / 40.0);
      const double a = (from + (to - from) * u) * M_PI / 180.0;
      s.t.push_back(0.0075 * i);
      s.x.push_back(Eigen::Vector3d(0.38 * std::cos(a), 0.38 * std::sin(a), 0.15));
    }
    targets.push_back({RobotPoint{*model.FindLink(link), Eigen::Vector3d::Zero()}, s, 1.0});
  }
  return targets;
}

// As fast as the limits allow: beta 0, gamma 1, otherwise the CLI's and the editor's settings.
SolveOptions AsFastAsAllowed() {
  SolveSettings settings;
  settings.beta = 0.0;
  settings.gamma = 1.0;
  return ApplySettings(settings);
}

TEST(Standing, AFastSpinOfTheArmsIsSlowedUntilTheSolesHoldItsYaw) {
  const auto model = StandingG1();
  ASSERT_TRUE(model);
  const Stance& st = *model->stance();
  const std::vector<MimicTarget> targets = SpunArms(*model, 1);
  auto solver = SketchSolver::Create(model, targets);
  ASSERT_TRUE(solver.ok()) << solver.status().message();
  SolveOptions options = AsFastAsAllowed();
  options.timing.uniform_slowdown = false;
  auto fast = (*solver)->Solve(options);
  ASSERT_TRUE(fast.ok()) << fast.status().message();
  options.timing.uniform_slowdown = true;
  auto slowed = (*solver)->Solve(options);
  ASSERT_TRUE(slowed.ok()) << slowed.status().message();

  // The fast timing holds what the rows hold, not the yaw.
  auto samples = SampleTrajectory(*model, fast->trajectory, 1000.0);
  ASSERT_TRUE(samples.ok());
  RobotData d(*model);
  double rows_ratio = 0.0, yaw = 0.0;
  for (int k = 0; k < samples->samples(); ++k) {
    ContactWrench w;
    ASSERT_TRUE(StanceWrench(*model, d, samples->q.row(k).transpose(), samples->qd.row(k).transpose(),
                             samples->qdd.row(k).transpose(), w)
                    .ok());
    rows_ratio = std::max(rows_ratio, ZmpFrictionRatio(st, w));
    yaw = std::max(yaw, std::abs(w.moment.dot(st.normal)));
  }
  EXPECT_LE(rows_ratio, 1.001) << "every row holds";
  EXPECT_GT(rows_ratio, 0.99) << "and binds";
  EXPECT_FALSE(fast->metrics.feasible);
  EXPECT_GT(fast->metrics.ratios[LimitKind::kBalance].ratio, 1.01) << "the soles cannot hold its yaw too";
  EXPECT_TRUE(slowed->metrics.feasible) << DescribeRatios(*model, slowed->metrics.ratios, true);
  EXPECT_LE(slowed->metrics.ratios[LimitKind::kBalance].ratio, 1.001);
  EXPECT_GT(slowed->metrics.duration, fast->metrics.duration);
  // And it says why, since no limit binds after a uniform slowdown.
  EXPECT_THAT(slowed->metrics.warnings,
              ::testing::Contains(::testing::AllOf(HasSubstr("slowed uniformly to"), HasSubstr("the feet's yaw"))));

  // MuJoCo on a free base agrees.
  const auto replay = [&](const SolveResult& r) {
    auto planned = SampleTrajectory(*model, r.trajectory, 1000.0);
    EXPECT_TRUE(planned.ok());
    auto sim = SimulateTrajectory(*model, CollisionWorld{}, *planned, {}, SimulateOptions{});
    EXPECT_TRUE(sim.ok()) << sim.status().message();
    double slip = 0.0;
    for (const FootTracking& f : sim->stance.feet) slip = std::max(slip, f.max_slip);
    return std::pair{slip, sim->tracked};
  };
  const auto [fast_slip, fast_tracked] = replay(*fast);
  const auto [slow_slip, slow_tracked] = replay(*slowed);
  std::printf("arms spun standing: fastest timing %.3f s (rows %.3f, yaw up to %.1f N m, balance %.3f; a foot slips "
              "%.1f mm in MuJoCo), slowed %.3f s (balance %.3f, slips %.2f mm)\n",
              fast->metrics.duration, rows_ratio, yaw, fast->metrics.ratios[LimitKind::kBalance].ratio,
              1e3 * fast_slip, slowed->metrics.duration, slowed->metrics.ratios[LimitKind::kBalance].ratio,
              1e3 * slow_slip);
  // MuJoCo's soft contacts let the fast one slip 3 mm, under the 1 cm a
  // replay allows: 3 % over the friction needed is not a fall.
  (void)fast_tracked;
  EXPECT_LT(slow_slip, 0.01);
  EXPECT_TRUE(slow_tracked);
}

// Eight swings. The dense check used to add constraint points where only
// the yaw was over (73 refinements that could not help), and the uniform
// slowdown's one step (by the worst ratio, the rotation split's balance
// 1.70) took the balance down to 0.77: 7.31 s, 1.32 x the jerk-free
// time-optimal lower bound, in a 5.1 s solve. Now those samples get no
// points, the exact friction (not the rotation's bound) sets the step, and
// the last step's gap is bisected: 5.64 s (1.016 x), balance 0.994, 2.3 s.
TEST(Standing, ARepeatedSpinIsSlowedNoMoreThanItsYawNeeds) {
  const auto model = StandingG1();
  ASSERT_TRUE(model);
  auto solver = SketchSolver::Create(model, SpunArms(*model, 8));
  ASSERT_TRUE(solver.ok()) << solver.status().message();
  auto r = (*solver)->Solve(AsFastAsAllowed());
  ASSERT_TRUE(r.ok()) << r.status().message();
  const SolveMetrics& m = r->metrics;
  EXPECT_TRUE(m.feasible) << DescribeRatios(*model, m.ratios, true);
  // What binds beyond the rows here is the left ankle carrying the body
  // (1.011), or the feet's yaw.
  EXPECT_THAT(m.warnings, ::testing::Contains(HasSubstr("which stage 2's rows leave free")));
  EXPECT_GT(m.ratios[LimitKind::kBalance].ratio, 0.9) << "slowed no more than the soles need";
  EXPECT_LT(m.duration, 1.1 * m.jerk_free_duration) << "near the jerk-free time-optimal lower bound";
  EXPECT_LE(m.ratios[LimitKind::kBalance].ratio, 1.001);
  std::printf("eight swings standing: %.3f s, balance %.3f, %d refinements, solve %.0f ms\n", m.duration,
              m.ratios[LimitKind::kBalance].ratio, m.diagnostics.timing_refinements, m.diagnostics.total_ms);
}

}  // namespace
}  // namespace sketchmimic
