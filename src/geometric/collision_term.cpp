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
      target_(margin + std::max(0.002, 0.25 * margin)) {
  pair_reach_ = PairReaches(model, world);
  reference_q_ = Eigen::MatrixXd::Constant(model.nq(), static_cast<Eigen::Index>(colloc_.s.size()), NAN);
  lower_.resize(static_cast<Eigen::Index>(pair_reach_.size()), static_cast<Eigen::Index>(colloc_.s.size()));
}

void CollisionTerm::Near(int i, const Eigen::VectorXd& q, std::vector<PairDistance>* out) {
  constexpr double kSlack = 0.03;  // m: a reference serves until some pair may have moved this far
  out->clear();
  const int num_pairs = static_cast<int>(pair_reach_.size());
  world_.ShapePoses(model_, data_, &poses_);
  const Eigen::VectorXd dq = (q - reference_q_.col(i)).cwiseAbs();
  drift_.resize(num_pairs);
  double drift_max = std::isnan(dq[0]) ? INFINITY : 0.0;  // no reference yet
  for (int p = 0; p < num_pairs && drift_max < kSlack; ++p) {
    drift_[p] = pair_reach_[p].dot(dq);
    drift_max = std::max(drift_max, drift_[p]);
  }
  if (!(drift_max < kSlack)) {  // a new reference: bounds for every pair
    reference_q_.col(i) = q;
    for (int p = 0; p < num_pairs; ++p) {
      if (!world_.MayBeWithin(poses_, p, target_ + kSlack)) {
        lower_(p, i) = target_ + kSlack;
        continue;
      }
      const PairDistance d = world_.Distance(poses_, p);
      lower_(p, i) = d.distance;
      if (d.distance <= target_) out->push_back(d);
    }
    return;
  }
  for (int p = 0; p < num_pairs; ++p) {
    const double drift = drift_[p];
    if (lower_(p, i) - drift - kDistanceBoundSlack > target_ || !world_.MayBeWithin(poses_, p, target_)) continue;
    const PairDistance d = world_.Distance(poses_, p);
    lower_(p, i) = std::max(lower_(p, i), d.distance - drift);
    if (d.distance <= target_) out->push_back(d);
  }
}

bool CollisionTerm::Update(const Eigen::MatrixXd& cp) {
  if (cached_cp_.rows() == cp.rows() && cached_cp_.cols() == cp.cols() && cached_cp_ == cp) return true;
  const int m = static_cast<int>(colloc_.s.size());
  near_.resize(m);
  gradients_.resize(m);
  cached_cp_.resize(0, 0);
  for (int i = 0; i < m; ++i) {
    colloc_.Evaluate(cp, i, &q_);
    if (!ForwardKinematics(model_, data_, q_).ok()) return false;
    Near(i, q_, &near_[i]);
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
    Near(i, q_, &scratch_);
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
