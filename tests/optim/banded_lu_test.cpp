// The band LU and the rank-2 Woodbury update both barrier solvers use,
// against Eigen's dense LU on random symmetric indefinite band systems.
#include "optim/banded_lu.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

// LAPACK's band LU, the reference the written-out one follows.
extern "C" void dgbtrf_(const int* m, const int* n, const int* kl, const int* ku, double* ab, const int* ldab,
                        int* ipiv, int* info);
extern "C" void dgbtrs_(const char* trans, const int* n, const int* kl, const int* ku, const int* nrhs,
                        const double* ab, const int* ldab, const int* ipiv, double* b, const int* ldb, int* info);

namespace sketchmimic {
namespace {

// A random symmetric indefinite n x n matrix with bandwidth bw (entries of
// both signs on the diagonal, as in the barrier solvers' augmented systems).
Eigen::MatrixXd RandomBand(int n, int bw, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    a(i, i) = (i % 3 == 0 ? -1.0 : 1.0) * (2.0 * bw + 1.0 + u(rng));
    for (int j = i + 1; j <= std::min(n - 1, i + bw); ++j) a(i, j) = a(j, i) = u(rng);
  }
  return a;
}

void Fill(BandedLu& lu, const Eigen::MatrixXd& a, int bw) {
  lu.Reset(static_cast<int>(a.rows()), bw, bw);
  for (int i = 0; i < a.rows(); ++i) {
    for (int j = std::max(0, i - bw); j <= std::min<int>(static_cast<int>(a.rows()) - 1, i + bw); ++j) {
      lu.Add(i, j, a(i, j));
    }
  }
}

TEST(BandedLu, SolvesLikeADenseLuAtAnyBandwidth) {
  std::mt19937 rng(7);
  for (const int bw : {1, 2, 5}) {
    const int n = 40;
    const Eigen::MatrixXd a = RandomBand(n, bw, rng);
    BandedLu lu;
    Fill(lu, a, bw);
    ASSERT_TRUE(lu.Factor());
    const Eigen::VectorXd b = Eigen::VectorXd::Random(n);
    Eigen::VectorXd x = b;
    lu.Solve(x.data());
    EXPECT_LT((a * x - b).norm(), 1e-10 * b.norm()) << "bandwidth " << bw;
  }
}

// Where the diagonal is small or zero the factorization must interchange
// rows: the same solutions as LAPACK's dgbtrf/dgbtrs (whose algorithm it
// writes out) and as a dense LU, with different sub- and super-bandwidths.
TEST(BandedLu, PivotsLikeLapackWhereTheDiagonalIsSmall) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const auto& [kl, ku] : std::vector<std::pair<int, int>>{{1, 1}, {2, 2}, {5, 5}, {2, 4}, {3, 1}}) {
    const int n = 37;
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
    for (int i = 0; i < n; ++i) {
      for (int j = std::max(0, i - kl); j <= std::min(n - 1, i + ku); ++j) a(i, j) = u(rng);
      a(i, i) = (i % 4 == 0) ? 0.0 : 1e-3 * u(rng);  // pivoting needed
    }
    BandedLu lu;
    lu.Reset(n, kl, ku);
    const int ldab = 2 * kl + ku + 1;
    std::vector<double> ab(static_cast<size_t>(ldab) * n, 0.0);
    for (int i = 0; i < n; ++i) {
      for (int j = std::max(0, i - kl); j <= std::min(n - 1, i + ku); ++j) {
        lu.Add(i, j, a(i, j));
        ab[static_cast<size_t>(kl + ku + i - j) + static_cast<size_t>(j) * ldab] = a(i, j);
      }
    }
    ASSERT_TRUE(lu.Factor()) << kl << " " << ku;
    std::vector<int> ipiv(n);
    int info = 0;
    dgbtrf_(&n, &n, &kl, &ku, ab.data(), &ldab, ipiv.data(), &info);
    ASSERT_EQ(info, 0);
    const Eigen::VectorXd b = Eigen::VectorXd::Random(n);
    Eigen::VectorXd x = b, reference = b;
    lu.Solve(x.data());
    const char trans = 'N';
    const int nrhs = 1;
    dgbtrs_(&trans, &n, &kl, &ku, &nrhs, ab.data(), &ldab, ipiv.data(), reference.data(), &n, &info);
    const Eigen::VectorXd dense = a.fullPivLu().solve(b);
    EXPECT_LT((x - reference).norm(), 1e-10 * reference.norm()) << "kl " << kl << " ku " << ku;
    EXPECT_LT((x - dense).norm(), 1e-9 * dense.norm()) << "kl " << kl << " ku " << ku;
    EXPECT_LT((a * x - b).norm(), 1e-9 * b.norm()) << "kl " << kl << " ku " << ku;
  }
}

TEST(BandedLu, SolveAtTakesAndReturnsTheChosenRowsOnly) {
  std::mt19937 rng(11);
  const int n = 30, bw = 2;
  const Eigen::MatrixXd a = RandomBand(n, bw, rng);
  BandedLu lu;
  Fill(lu, a, bw);
  ASSERT_TRUE(lu.Factor());
  std::vector<int> rows;
  for (int i = 1; i < n; i += 2) rows.push_back(i);
  const Eigen::VectorXd r = Eigen::VectorXd::Random(static_cast<Eigen::Index>(rows.size()));
  Eigen::VectorXd full = Eigen::VectorXd::Zero(n);
  for (size_t i = 0; i < rows.size(); ++i) full[rows[i]] = r[static_cast<Eigen::Index>(i)];
  const Eigen::VectorXd dense = a.fullPivLu().solve(full);
  const Eigen::VectorXd at = lu.SolveAt(r, rows);
  for (size_t i = 0; i < rows.size(); ++i) EXPECT_NEAR(at[static_cast<Eigen::Index>(i)], dense[rows[i]], 1e-10);
}

TEST(BandedLu, ASingularMatrixIsRefused) {
  BandedLu lu;
  lu.Reset(4, 1, 1);
  lu.Add(0, 0, 1.0);
  lu.Add(1, 1, 1.0);
  lu.Add(3, 3, 1.0);  // row and column 2 are zero
  EXPECT_FALSE(lu.Factor());
}

TEST(RankTwoWoodbury, SolvesTheUpdatedSystem) {
  std::mt19937 rng(3);
  const int n = 25, bw = 2;
  const Eigen::MatrixXd a = RandomBand(n, bw, rng);
  BandedLu lu;
  Fill(lu, a, bw);
  ASSERT_TRUE(lu.Factor());
  const Eigen::VectorXd p = Eigen::VectorXd::Random(n), q = Eigen::VectorXd::Random(n);
  const auto solve0 = [&](const Eigen::VectorXd& r) {
    Eigen::VectorXd x = r;
    lu.Solve(x.data());
    return x;
  };
  RankTwoWoodbury woodbury;
  ASSERT_TRUE(woodbury.Prepare(p, q, solve0));
  const Eigen::MatrixXd updated = a + p * q.transpose() + q * p.transpose();
  const Eigen::VectorXd b = Eigen::VectorXd::Random(n);
  const Eigen::VectorXd x = woodbury.Solve(solve0(b));
  EXPECT_LT((updated * x - b).norm(), 1e-9 * b.norm());
}

}  // namespace
}  // namespace sketchmimic
