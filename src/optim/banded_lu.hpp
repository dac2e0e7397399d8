// The banded linear algebra of stage 2's interior points, written once.
//
// Both barrier solvers (optim/barrier_solver, on squared path speeds, and
// optim/segment_barrier, on segment times) reduce their Newton system to a
// banded symmetric indefinite one, N0, plus, with beta > 0, the rank-2 term
// p q^T + q p^T of the total time's coupling:
//
//   BandedLu          N0 in LAPACK's band storage, factored by LU with
//                     partial pivoting (stable on indefinite systems) and
//                     solved: LAPACK's unblocked dgbtf2/dgbtrs written out
//                     (banded_lu.cpp), since these 2-5 bands made LAPACK
//                     spend its time in one BLAS call per column;
//   LowRankWoodbury   N = N0 + U V^T (a few columns), the same way.
//   RankTwoWoodbury   N = N0 + p q^T + q p^T solved from N0's factors by the
//                     Sherman-Morrison-Woodbury formula (U = [p q], V = [q p]).
//
// Each solver keeps its unknowns at some rows of a larger augmented system:
// SolveAt takes and returns them at those rows.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>
#include <cassert>
#include <vector>

namespace sketchmimic {

class BandedLu {
 public:
  /// A zero n x n matrix with kl sub- and ku super-diagonals.
  void Reset(int n, int kl, int ku);
  /// A(row, col) += value; |row - col| within the band (asserted). Inline:
  /// the jerk-limited solver adds ~10^5 entries per factorization.
  void Add(int row, int col, double value) {
    assert(row - col <= kl_ && col - row <= ku_ && row >= 0 && col >= 0 && row < n_ && col < n_);
    ab_[static_cast<size_t>(kl_ + ku_ + row - col) + static_cast<size_t>(col) * static_cast<size_t>(ldab_)] += value;
  }
  /// Factors A in place; false if it is singular (nothing to solve with).
  bool Factor();
  /// A^-1 b in place (b has size() entries), with the last factorization.
  void Solve(double* b) const;
  /// The unknowns r at rows `rows` of a right-hand side zero elsewhere, and
  /// the same rows of the solution.
  Eigen::VectorXd SolveAt(const Eigen::VectorXd& r, const std::vector<int>& rows) const;
  int size() const { return n_; }

 private:
  int n_ = 0, kl_ = 0, ku_ = 0, ldab_ = 1;
  std::vector<double> ab_;  ///< Column-major band storage, ldab = 2 kl + ku + 1 (room for the LU's fill).
  std::vector<int> ipiv_;
  mutable std::vector<double> rhs_;  ///< SolveAt's workspace.
};

/// N = N0 + U V^T for a few columns (U, V: n x r) by the
/// Sherman-Morrison-Woodbury formula, from N0's factors.
class LowRankWoodbury {
 public:
  /// False if N0^-1 U is not finite or the r x r capacitance matrix I + V^T N0^-1 U is singular.
  template <typename Solve0>
  bool Prepare(const Eigen::MatrixXd& u, const Eigen::MatrixXd& v, Solve0&& solve0) {
    v_ = v;
    z_.resize(u.rows(), u.cols());
    for (Eigen::Index j = 0; j < u.cols(); ++j) z_.col(j) = solve0(Eigen::VectorXd(u.col(j)));
    const Eigen::MatrixXd small = Eigen::MatrixXd::Identity(u.cols(), u.cols()) + v_.transpose() * z_;
    small_lu_ = small.fullPivLu();
    return z_.allFinite() && small_lu_.isInvertible();
  }
  /// N^-1 r from zr = N0^-1 r.
  Eigen::VectorXd Solve(const Eigen::VectorXd& zr) const {
    if (z_.cols() == 0) return zr;
    return zr - z_ * small_lu_.solve(v_.transpose() * zr);
  }

 private:
  Eigen::MatrixXd v_, z_;
  Eigen::FullPivLU<Eigen::MatrixXd> small_lu_;
};

class RankTwoWoodbury {
 public:
  /// Prepares N^-1 for N = N0 + p q^T + q p^T, given solve0(x) = N0^-1 x;
  /// false if N0^-1 p or N0^-1 q is not finite or the 2 x 2 capacitance
  /// matrix is singular.
  template <typename Solve0>
  bool Prepare(const Eigen::VectorXd& p, const Eigen::VectorXd& q, Solve0&& solve0) {
    p_ = p;
    q_ = q;
    zp_ = solve0(p);
    zq_ = solve0(q);
    Eigen::Matrix2d small;
    small << 1.0 + q_.dot(zp_), q_.dot(zq_), p_.dot(zp_), 1.0 + p_.dot(zq_);
    small_lu_ = small.fullPivLu();
    return zp_.allFinite() && zq_.allFinite() && small_lu_.isInvertible();
  }
  /// N^-1 r from zr = N0^-1 r.
  Eigen::VectorXd Solve(const Eigen::VectorXd& zr) const {
    const Eigen::Vector2d coef = small_lu_.solve(Eigen::Vector2d(q_.dot(zr), p_.dot(zr)));
    return zr - zp_ * coef[0] - zq_ * coef[1];
  }

 private:
  Eigen::VectorXd p_, q_, zp_, zq_;
  Eigen::FullPivLU<Eigen::Matrix2d> small_lu_;
};

}  // namespace sketchmimic
