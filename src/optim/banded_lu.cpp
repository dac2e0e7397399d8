#include "optim/banded_lu.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace sketchmimic {

// LAPACK's band LU (dgbtf2, dgbtrs), written out: the bands here are 2 to 5
// wide, where LAPACK through OpenBLAS spends its time in a BLAS call per
// column (dger, daxpy, dtbsv): a fifth of an interior-point iteration on
// planar4. Same storage, pivots and operations as LAPACK's unblocked code.
// Entry (r, c) of the band lives at ab_[kv + r - c + c * ldab], kv = kl + ku;
// rows 0..kl-1 of the storage take the factorization's fill.

void BandedLu::Reset(int n, int kl, int ku) {
  n_ = n;
  kl_ = kl;
  ku_ = ku;
  ldab_ = 2 * kl + ku + 1;
  ab_.assign(static_cast<size_t>(ldab_) * static_cast<size_t>(n), 0.0);
}

bool BandedLu::Factor() {
  ipiv_.resize(static_cast<size_t>(n_));
  const int kv = kl_ + ku_, n = n_, ld = ldab_;
  double* ab = ab_.data();
  const auto at = [&](int r, int c) -> double& { return ab[kv + r - c + static_cast<size_t>(c) * ld]; };
  // The fill rows of the first columns start at zero.
  for (int c = ku_ + 1; c < std::min(kv, n); ++c) {
    for (int r = kv - c; r < kl_; ++r) ab[r + static_cast<size_t>(c) * ld] = 0.0;
  }
  bool singular = false;
  int ju = 0;  // the last column that row interchanges so far reach
  for (int j = 0; j < n; ++j) {
    if (j + kv < n) {
      for (int r = 0; r < kl_; ++r) ab[r + static_cast<size_t>(j + kv) * ld] = 0.0;
    }
    const int km = std::min(kl_, n - 1 - j);
    int jp = 0;  // the pivot: the first largest below the diagonal
    double big = std::abs(at(j, j));
    for (int i = 1; i <= km; ++i) {
      const double v = std::abs(at(j + i, j));
      if (v > big) {
        big = v;
        jp = i;
      }
    }
    ipiv_[static_cast<size_t>(j)] = j + jp;
    if (at(j + jp, j) == 0.0) {
      singular = true;
      continue;
    }
    ju = std::max(ju, std::min(j + ku_ + jp, n - 1));
    if (jp != 0) {
      for (int c = j; c <= ju; ++c) std::swap(at(j + jp, c), at(j, c));
    }
    if (km > 0) {
      const double inv = 1.0 / at(j, j);
      for (int i = 1; i <= km; ++i) at(j + i, j) *= inv;
      for (int c = j + 1; c <= ju; ++c) {
        const double u = at(j, c);
        if (u == 0.0) continue;
        for (int i = 1; i <= km; ++i) at(j + i, c) -= at(j + i, j) * u;
      }
    }
  }
  return !singular;
}

void BandedLu::Solve(double* b) const {
  const int kv = kl_ + ku_, n = n_, ld = ldab_;
  const double* ab = ab_.data();
  const auto at = [&](int r, int c) { return ab[kv + r - c + static_cast<size_t>(c) * ld]; };
  // L: the row interchanges and multipliers in order.
  if (kl_ > 0) {
    for (int j = 0; j < n - 1; ++j) {
      const int lm = std::min(kl_, n - 1 - j);
      const int l = ipiv_[static_cast<size_t>(j)];
      if (l != j) std::swap(b[l], b[j]);
      const double bj = b[j];
      if (bj == 0.0) continue;
      for (int i = 1; i <= lm; ++i) b[j + i] -= at(j + i, j) * bj;
    }
  }
  // U: upper triangular with kl + ku super-diagonals.
  for (int j = n - 1; j >= 0; --j) {
    if (b[j] == 0.0) continue;
    b[j] /= at(j, j);
    const double bj = b[j];
    for (int i = std::max(0, j - kv); i < j; ++i) b[i] -= at(i, j) * bj;
  }
}

Eigen::VectorXd BandedLu::SolveAt(const Eigen::VectorXd& r, const std::vector<int>& rows) const {
  rhs_.assign(static_cast<size_t>(n_), 0.0);
  for (size_t i = 0; i < rows.size(); ++i) rhs_[static_cast<size_t>(rows[i])] = r[static_cast<Eigen::Index>(i)];
  Solve(rhs_.data());
  Eigen::VectorXd out(static_cast<Eigen::Index>(rows.size()));
  for (size_t i = 0; i < rows.size(); ++i) out[static_cast<Eigen::Index>(i)] = rhs_[static_cast<size_t>(rows[i])];
  return out;
}

}  // namespace sketchmimic
