// The coarse-to-fine start of the jerk-limited solve: which grids nest, and
// a profile resampled onto a nested grid is the coarse one itself.
#include "timing/solvers/coarse_start.hpp"

#include <gtest/gtest.h>

#include <random>

#include "support/test_support.hpp"
#include "timing/scaling/smooth_profile.hpp"

namespace sketchmimic {
namespace {

TEST(CoarseStart, TheCoarserGridNestsInTheFineOneWhereAFactorDividesIt) {
  EXPECT_EQ(CoarserSegments(744), 186);  // 4
  EXPECT_EQ(CoarserSegments(192), 48);   // 4
  EXPECT_EQ(CoarserSegments(186), 62);   // 3 (186 / 4 is not whole)
  EXPECT_EQ(CoarserSegments(100), 50);   // 2 (4 and 5 leave fewer than 40)
  EXPECT_EQ(CoarserSegments(163), 40);   // a prime: the nearest, not nested
  EXPECT_EQ(CoarserSegments(157), 0);    // too few for a coarser grid
  EXPECT_EQ(CoarserSegments(48), 0);
}

TEST(CoarseStart, NodeValuesAreInterpolatedOntoTheOtherGrid) {
  const std::vector<double> fine = {0.0, 1.0, 4.0, 9.0, 16.0};  // K = 4
  const std::vector<double> coarse = ResampleNodes(fine, 2);
  ASSERT_EQ(coarse.size(), 3u);
  EXPECT_DOUBLE_EQ(coarse[0], 0.0);
  EXPECT_DOUBLE_EQ(coarse[1], 4.0);
  EXPECT_DOUBLE_EQ(coarse[2], 16.0);
  const std::vector<double> finer = ResampleNodes(fine, 8);
  ASSERT_EQ(finer.size(), 9u);
  EXPECT_DOUBLE_EQ(finer[3], 2.5);  // halfway between 1 and 4
}

TEST(CoarseStart, AProfileResampledOntoANestedGridIsTheCoarseOneItself) {
  const auto model = testing::LoadOrDie(testing::SourcePath("robots/planar4.urdf"));
  JointPath path;
  path.basis = BSplineBasis::Uniform(7);
  std::mt19937_64 rng(11);
  path.control_points.resize(7, model->nq());
  for (int i = 0; i < 7; ++i) path.control_points.row(i) = testing::RandomConfiguration(*model, rng).transpose() * 0.5;
  constexpr int kCoarse = 48, kFine = 192;
  auto coarse = SmoothTerms::Create(model, path, kCoarse, 2.0, false);
  auto fine = SmoothTerms::Create(model, path, kFine, 2.0, false);
  ASSERT_TRUE(coarse.ok() && fine.ok());
  std::uniform_real_distribution<double> u(0.05, 0.3);
  Eigen::VectorXd v(coarse->num_variables());
  for (int i = 0; i < v.size(); ++i) v[i] = u(rng);
  const SmoothProfile a = coarse->Profile(v), b = fine->Profile(ResampleProfile(*coarse, v, *fine));
  const auto at = [](const SmoothProfile& p, double s) {
    const int k = p.segments();
    const int segment = std::min(k, static_cast<int>(s * k) + 1);
    return p.At(segment, s * k - (segment - 1));
  };
  // Away from the end patches (which are shaped differently on each grid),
  // the speed, acceleration and jerk of the path parameter agree.
  for (int i = 0; i <= 1000; ++i) {
    const double s = 2.0 / kCoarse + (1.0 - 4.0 / kCoarse) * i / 1000.0;
    const ProfileValue pa = at(a, s), pb = at(b, s);
    EXPECT_NEAR(pb.x, pa.x, 1e-12 * std::max(1.0, pa.x)) << "s " << s;
    EXPECT_NEAR(pb.sdd, pa.sdd, 1e-9 * std::max(1.0, std::abs(pa.sdd))) << "s " << s;
    EXPECT_NEAR(pb.sddd, pa.sddd, 1e-7 * std::max(1.0, std::abs(pa.sddd))) << "s " << s;
  }
}

}  // namespace
}  // namespace sketchmimic
