#include "optim/banded_lu.hpp"

#include <cstdlib>

// LAPACK band LU.
extern "C" void dgbtrf_(const int* m, const int* n, const int* kl, const int* ku, double* ab, const int* ldab,
                        int* ipiv, int* info);
extern "C" void dgbtrs_(const char* trans, const int* n, const int* kl, const int* ku, const int* nrhs,
                        const double* ab, const int* ldab, const int* ipiv, double* b, const int* ldb, int* info);

namespace sketchmimic {

void BandedLu::Reset(int n, int kl, int ku) {
  n_ = n;
  kl_ = kl;
  ku_ = ku;
  ldab_ = 2 * kl + ku + 1;
  ab_.assign(static_cast<size_t>(ldab_) * static_cast<size_t>(n), 0.0);
}

bool BandedLu::Factor() {
  ipiv_.resize(static_cast<size_t>(n_));
  int info = 0;
  dgbtrf_(&n_, &n_, &kl_, &ku_, ab_.data(), &ldab_, ipiv_.data(), &info);
  return info == 0;
}

void BandedLu::Solve(double* b) const {
  int info = 0;
  const int nrhs = 1;
  const char trans = 'N';
  dgbtrs_(&trans, &n_, &kl_, &ku_, &nrhs, ab_.data(), &ldab_, ipiv_.data(), b, &n_, &info);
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
