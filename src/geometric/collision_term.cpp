#include "geometric/collision_term.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "robot/kinematics.hpp"

namespace sketchmimic {

CollisionTerm::CollisionTerm(const RobotModel& model, const CollisionWorld& world, const BSplineBasis& basis,
                             std::vector<double> s, double margin)
    : model_(model),
      world_(world),
      data_(model),
      colloc_(CollocationBasis::Create(basis, s)),
      margin_(margin),
      target_(margin + std::max(0.002, 0.25 * margin)) {}

bool CollisionTerm::Update(const Eigen::MatrixXd& cp) {
  if (cached_cp_.rows() == cp.rows() && cached_cp_.cols() == cp.cols() && cached_cp_ == cp) return true;
  const int m = static_cast<int>(colloc_.s.size());
  near_.resize(m);
  gradients_.resize(m);
  cached_cp_.resize(0, 0);
  for (int i = 0; i < m; ++i) {
    colloc_.Evaluate(cp, i, &q_);
    if (!ForwardKinematics(model_, data_, q_).ok()) return false;
    world_.Distances(model_, data_, target_, &near_[i]);
    gradients_[i].resize(static_cast<Eigen::Index>(near_[i].size()), model_.nq());
    for (size_t p = 0; p < near_[i].size(); ++p) world_.Gradient(model_, data_, near_[i][p], gradients_[i].row(p));
  }
  cached_cp_ = cp;
  return true;
}

double CollisionTerm::Value(const Eigen::MatrixXd& cp) {
  double sum = 0.0;
  for (int i = 0; i < static_cast<int>(colloc_.s.size()); ++i) {
    colloc_.Evaluate(cp, i, &q_);
    if (!ForwardKinematics(model_, data_, q_).ok()) return NAN;
    world_.Distances(model_, data_, target_, &scratch_);
    for (const PairDistance& d : scratch_) sum += std::pow(target_ - d.distance, 3);
  }
  return weight_ * sum / static_cast<double>(colloc_.s.size());
}

PathClearance CollisionTerm::Clearance(const Eigen::MatrixXd& cp) {
  PathClearance out;
  out.distance = std::numeric_limits<double>::infinity();
  for (int i = 0; i < static_cast<int>(colloc_.s.size()); ++i) {
    colloc_.Evaluate(cp, i, &q_);
    if (!ForwardKinematics(model_, data_, q_).ok()) continue;
    const PairDistance d = world_.Closest(model_, data_);
    if (d.distance < out.distance) out = PathClearance{d.distance, colloc_.s[i], d.pair};
  }
  return out;
}

}  // namespace sketchmimic
