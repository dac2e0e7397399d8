// The certificate (solve/certificate.hpp): what `check` and every solver's
// verdict run. Regressions from the hostile-input round (issue 24, item 1):
// positions that teleport while the velocities say the joint rests, one row
// of a solved trajectory moved by 1 rad, accelerations that lie about a
// torque-limited motion, and files with positions only. A solved trajectory,
// exported at any rate and read back from any format, passes; the solver's
// verdict is the certificate's.
#include "solve/certificate.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "io/trajectory_io.hpp"
#include "solve/sketch_solver.hpp"
#include "support/examples.hpp"
#include "support/test_support.hpp"

namespace sketchmimic {
namespace {

using ::testing::HasSubstr;

const SolveResult& LoopsResult() {
  static const SolveResult result = [] {
    const auto ex = testing::Planar4Loops();
    auto solver = SketchSolver::Create(ex.model, ex.targets);
    EXPECT_TRUE(solver.ok());
    auto r = (*solver)->Solve(SolveOptions{});
    EXPECT_TRUE(r.ok()) << r.status().message();
    return *r;
  }();
  return result;
}

const RobotModel& Planar4() {
  static const std::shared_ptr<const RobotModel> model = testing::Planar4Loops().model;
  return *model;
}

Certificate Certify(const SampledTrajectory& samples) { return CertifySamples(Planar4(), samples, CertificateOptions{}); }

// joint1 jumps from 0 to 2.8 rad within one 10 ms step while every velocity and acceleration says 0.
SampledTrajectory Teleport(bool with_velocities) {
  SampledTrajectory tr;
  tr.joint_names = Planar4().DofNames();
  const int rows = 11, n = Planar4().nq();
  tr.q = Eigen::MatrixXd::Zero(rows, n);
  for (int k = 0; k < rows; ++k) {
    tr.t.push_back(0.01 * k);
    if (k >= 5) tr.q(k, 0) = 2.8;
  }
  tr.has_velocities = tr.has_accelerations = with_velocities;
  if (with_velocities) tr.qd = tr.qdd = Eigen::MatrixXd::Zero(rows, n);
  return tr;
}

TEST(Certificate, PositionsThatTeleportAreNotFeasibleWhateverTheVelocitiesSay) {
  const Certificate c = Certify(Teleport(true));
  EXPECT_FALSE(c.feasible());
  // The mean velocity over the step: 2.8 rad in 10 ms.
  EXPECT_NEAR(c.limits.ratios[LimitKind::kVelocity].ratio, 280.0 / Planar4().limits()[0].velocity, 1e-9);
  EXPECT_EQ(c.limits.ratios[LimitKind::kVelocity].joint, 0);
  EXPECT_TRUE(c.limits.ratios[LimitKind::kVelocity].implied);
  EXPECT_NEAR(c.limits.ratios[LimitKind::kVelocity].time, 0.045, 1e-12);
  // And the columns disagree: the velocities integrate to nothing.
  EXPECT_GT(c.limits.agreement.ratio, 100.0);
  EXPECT_EQ(c.limits.agreement.joint, 0);
  EXPECT_TRUE(c.limits.agreement.positions);
  const std::string said = DescribeAgreement(Planar4(), c.limits.agreement, 1e-3);
  EXPECT_THAT(said, HasSubstr("positions and velocities disagree: joint1 moves 2.8 rad from t = 0.0400 s to 0.0500 s"));
  EXPECT_THAT(DescribeRatios(Planar4(), c.limits.ratios, true), HasSubstr("(joint1 at 0.045 s, from the positions)"));
}

TEST(Certificate, PositionsOnlyAreCheckedFromThePositions) {
  const Certificate c = Certify(Teleport(false));
  EXPECT_FALSE(c.feasible());
  EXPECT_THAT(c.limits.derived, ::testing::ElementsAre("velocities", "accelerations"));
  EXPECT_GT(c.limits.ratios[LimitKind::kVelocity].ratio, 100.0);
  EXPECT_GT(c.limits.ratios[LimitKind::kAcceleration].ratio, 100.0);
  // The solved loops with their positions alone, at 1 kHz: feasible.
  auto samples = SampleTrajectory(Planar4(), LoopsResult().trajectory, 1000.0);
  ASSERT_TRUE(samples.ok());
  samples->qd.resize(0, 0);
  samples->qdd.resize(0, 0);
  samples->qddd.resize(0, 0);
  samples->has_velocities = samples->has_accelerations = false;
  const Certificate positions_only = Certify(*samples);
  EXPECT_TRUE(positions_only.feasible()) << DescribeRatios(Planar4(), positions_only.limits.ratios, true);
}

TEST(Certificate, OneRowMovedByOneRadianFails) {
  auto samples = SampleTrajectory(Planar4(), LoopsResult().trajectory, 250.0);
  ASSERT_TRUE(samples.ok());
  ASSERT_TRUE(Certify(*samples).feasible());
  const int row = samples->samples() / 3;
  samples->q(row, 1) += 1.0;
  const Certificate c = Certify(*samples);
  EXPECT_FALSE(c.feasible());
  EXPECT_EQ(c.limits.ratios[LimitKind::kVelocity].joint, 1);
  EXPECT_GT(c.limits.ratios[LimitKind::kVelocity].ratio, 50.0);
  EXPECT_EQ(c.limits.agreement.joint, 1);
  EXPECT_GT(c.limits.agreement.ratio, 1000.0);
  // A change far below any limit's reach is not called a disagreement: 1e-9 rad.
  samples->q(row, 1) -= 1.0 - 1e-9;
  EXPECT_TRUE(Certify(*samples).feasible());
}

TEST(Certificate, AccelerationsThatLieAboutATorqueLimitedMotionFail) {
  // The loops bind planar4's torque limits; with every acceleration written
  // as 0 the rows' torques are only gravity's. The torque at each step's mean
  // acceleration (from the velocities) and, with jerk limits, the velocities'
  // disagreement with the accelerations catch it.
  auto samples = SampleTrajectory(Planar4(), LoopsResult().trajectory, 250.0);
  ASSERT_TRUE(samples.ok());
  ASSERT_GT(LoopsResult().metrics.ratios[LimitKind::kTorque].ratio, 0.99);
  samples->qdd.setZero();
  samples->qddd.setZero();
  const Certificate c = Certify(*samples);
  EXPECT_FALSE(c.feasible());
  EXPECT_GT(c.limits.ratios[LimitKind::kTorque].ratio, 0.99);
  EXPECT_FALSE(c.limits.agreement.positions);
  // Without jerk limits only the torque at the mean acceleration is left to see it.
  const RobotModel no_jerk = WithoutJerkLimits(Planar4());
  CertificateOptions o;
  const Certificate plain = CertifySamples(no_jerk, *samples, o);
  EXPECT_GT(plain.limits.ratios[LimitKind::kTorque].ratio, 0.99);
  EXPECT_TRUE(plain.limits.ratios[LimitKind::kTorque].implied);
}

TEST(Certificate, ASolvedTrajectoryPassesAtEveryRateAndInEveryFormat) {
  const RobotModel& m = Planar4();
  testing::TempDir dir;
  for (const double rate : {50.0, 250.0, 2000.0}) {
    auto samples = SampleTrajectory(m, LoopsResult().trajectory, rate);
    ASSERT_TRUE(samples.ok());
    for (const auto& [format, name] : {std::pair{TrajectoryFormat::kCsv, "t.csv"}, {TrajectoryFormat::kJson, "t.json"},
                                       {TrajectoryFormat::kRos, "t.yaml"}}) {
      const std::string path = dir.path() + "/" + name;
      ASSERT_TRUE(WriteTrajectory(path, *samples, format).ok());
      auto back = ReadTrajectoryFile(path, m, m.NeutralConfiguration());
      ASSERT_TRUE(back.ok()) << back.status().message();
      const Certificate c = Certify(*back);
      EXPECT_TRUE(c.feasible()) << rate << " Hz " << name << ": " << DescribeRatios(m, c.limits.ratios, true) << " "
                                << DescribeAgreement(m, c.limits.agreement, 0.0);
      EXPECT_LT(c.limits.agreement.ratio, 1.0) << rate << " Hz " << name;
    }
  }
}

TEST(Certificate, TheSolversVerdictIsTheCertificateOfItsOwnSamples) {
  const SolveResult& r = LoopsResult();
  auto certified = CertifyTrajectory(Planar4(), r.trajectory, CertificateOptions{});
  ASSERT_TRUE(certified.ok());
  EXPECT_EQ(r.metrics.feasible, certified->feasible());
  EXPECT_DOUBLE_EQ(r.metrics.ratios.Max(), certified->limits.ratios.Max());
  EXPECT_DOUBLE_EQ(r.metrics.agreement.ratio, certified->limits.agreement.ratio);
  // Its samples: every millisecond and every segment boundary.
  const std::vector<double> times = CertificateTimes(r.trajectory);
  EXPECT_GE(times.size(), static_cast<size_t>(r.trajectory.duration() * 1000.0));
  for (double node : r.trajectory.scaling.node_times()) {
    const auto nearest = std::lower_bound(times.begin(), times.end(), node - 1e-6);
    ASSERT_NE(nearest, times.end());
    EXPECT_LE(std::abs(*nearest - node), 1e-6) << node;
  }
}

// Regression (issue 24, item 5): the editor showed "feasible at 1 kHz" beside
// "COLLIDING": one verdict covers limits and collisions together.
TEST(Certificate, OneVerdictNeverCallsACollidingResultFeasible) {
  SolveMetrics m;
  m.feasible = true;
  EXPECT_EQ(Verdict(m), "feasible at 1 kHz (collisions not checked)");
  m.clearance.checked = true;
  EXPECT_EQ(Verdict(m), "feasible at 1 kHz, collision-free");
  m.clearance.violations = {3, 4};
  EXPECT_EQ(Verdict(m), "COLLIDES at 1 kHz (every limit holds)");
  EXPECT_EQ(m.status(), ResultStatus::kInfeasible);
  m.feasible = false;
  EXPECT_EQ(Verdict(m), "NOT feasible at 1 kHz, and collides");
}

}  // namespace
}  // namespace sketchmimic
