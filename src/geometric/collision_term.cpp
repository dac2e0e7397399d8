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

bool CollisionTerm::Active(const Eigen::MatrixXd& cp, int i) {
  colloc_.Evaluate(cp, i, &q_);
  if (!ForwardKinematics(model_, data_, q_).ok()) return false;
  world_.Distances(model_, data_, target_, &near_);
  gradients_.resize(static_cast<Eigen::Index>(near_.size()), model_.nq());
  for (size_t p = 0; p < near_.size(); ++p) world_.Gradient(model_, data_, near_[p], gradients_.row(p));
  return true;
}

double CollisionTerm::Value(const Eigen::MatrixXd& cp) {
  double sum = 0.0;
  for (int i = 0; i < static_cast<int>(colloc_.s.size()); ++i) {
    colloc_.Evaluate(cp, i, &q_);
    if (!ForwardKinematics(model_, data_, q_).ok()) return NAN;
    world_.Distances(model_, data_, target_, &near_);
    for (const PairDistance& d : near_) sum += (target_ - d.distance) * (target_ - d.distance);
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
