#include "geometric/collision_term.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/parallel.hpp"
#include "robot/kinematics.hpp"

namespace sketchmimic {

namespace {

// Per object, the dofs whose motion moves it (its body's chain to the root).
std::vector<std::vector<bool>> ObjectChains(const RobotModel& model, const CollisionWorld& world) {
  std::vector<std::vector<bool>> chains;
  for (const CollisionWorld::Object& object : world.objects()) {
    std::vector<bool> chain(model.nq(), false);
    for (int b = object.link >= 0 ? object.body : 0; b > 0; b = model.bodies()[b].parent) chain[b - 1] = true;
    chains.push_back(std::move(chain));
  }
  return chains;
}

}  // namespace

CollisionTerm::CollisionTerm(const RobotModel& model, const CollisionWorld& world, const BSplineBasis& basis,
                             std::vector<double> s, double margin, const std::vector<bool>& held)
    : model_(model),
      world_(world),
      colloc_(CollocationBasis::Create(basis, s)),
      margin_(margin),
      target_(margin + std::max(0.002, 0.25 * margin)) {
  motion_ = std::make_unique<MotionBound>(model, world);
  const std::vector<std::vector<bool>> chains = ObjectChains(model, world);
  for (int p = 0; p < static_cast<int>(world.pairs().size()); ++p) {
    const std::vector<bool>& a = chains[world.pairs()[p].a];
    const std::vector<bool>& b = chains[world.pairs()[p].b];
    bool moves = false;  // a dof moving one link and not the other that is free
    for (int j = 0; j < model.nq() && !moves; ++j) moves = a[j] != b[j] && !(j < static_cast<int>(held.size()) && held[j]);
    if (moves) moving_.push_back(p);
  }
  reference_q_ = Eigen::MatrixXd::Constant(model.nq(), static_cast<Eigen::Index>(colloc_.s.size()), NAN);
  lower_.resize(static_cast<Eigen::Index>(world.pairs().size()), static_cast<Eigen::Index>(colloc_.s.size()));
}

template <typename Point>
bool CollisionTerm::ForEachPoint(ParallelLoop& loop, Point&& point) {
  const auto make = [&] { return std::make_unique<Slot>(model_); };
  return ForEachItem(loop, static_cast<int>(colloc_.s.size()), slots_, make, [&](int i, Slot& t) {
    colloc_.Evaluate(*points_cp_, i, &t.q);
    return ForwardKinematics(model_, t.data, t.q).ok() && point(i, t);
  });
}

void CollisionTerm::Near(int i, Slot& t, std::vector<PairDistance>* out) {
  constexpr double kSlack = 0.03;  // m: a reference serves until some pair may have moved this far
  out->clear();
  const Eigen::VectorXd& q = t.q;
  PosedShapes& poses = t.poses;
  std::vector<double>& drifts = t.drift;
  world_.ShapePoses(model_, t.data, &poses);
  const Eigen::VectorXd dq = (q - reference_q_.col(i)).cwiseAbs();
  drifts.resize(world_.pairs().size());
  double drift_max = std::isnan(dq[0]) ? INFINITY : 0.0;  // no reference yet
  if (drift_max < kSlack) motion_->Objects(dq, t.moved);
  for (size_t k = 0; k < moving_.size() && drift_max < kSlack; ++k) {
    const int p = moving_[k];
    drifts[p] = motion_->Pair(p, t.moved);
    drift_max = std::max(drift_max, drifts[p]);
  }
  if (!(drift_max < kSlack)) {  // a new reference: bounds for every pair
    reference_q_.col(i) = q;
    for (const int p : moving_) {
      const double bound = world_.LowerBound(poses, p, target_ + kSlack);
      if (bound > target_ + kSlack) {
        lower_(p, i) = bound;
        continue;
      }
      const PairDistance d = world_.Distance(poses, p);
      lower_(p, i) = d.distance;
      if (d.distance <= target_) out->push_back(d);
    }
    return;
  }
  for (const int p : moving_) {
    const double drift = drifts[p];
    if (lower_(p, i) - drift - kDistanceBoundSlack > target_) continue;
    const double bound = world_.LowerBound(poses, p, target_);
    if (bound > target_) {  // a bound here is one at the reference less the drift
      lower_(p, i) = std::max(lower_(p, i), bound - drift);
      continue;
    }
    const PairDistance d = world_.Distance(poses, p);
    lower_(p, i) = std::max(lower_(p, i), d.distance - drift);
    if (d.distance <= target_) out->push_back(d);
  }
}

namespace {

bool Same(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() && a == b;
}

}  // namespace

bool CollisionTerm::Update(const Eigen::MatrixXd& cp) {
  if (Same(cached_cp_, cp)) return true;
  // A step's trial point is where the next derivatives are asked for: its
  // distances (Value) are reused, only their gradients are new.
  const bool measured = Same(valued_cp_, cp);
  const int m = static_cast<int>(colloc_.s.size());
  near_.resize(m);
  gradients_.resize(m);
  cached_cp_.resize(0, 0);
  valued_cp_.resize(0, 0);
  points_cp_ = &cp;
  const bool ok = ForEachPoint(measured ? gradient_loop_ : update_loop_, [&](int i, Slot& t) {
    if (!measured) Near(i, t, &near_[i]);
    gradients_[i].resize(static_cast<Eigen::Index>(near_[i].size()), model_.nq());
    for (size_t p = 0; p < near_[i].size(); ++p) world_.Gradient(model_, t.data, near_[i][p], gradients_[i].row(p));
    return true;
  });
  if (!ok) return false;
  cached_cp_ = cp;
  return true;
}

double CollisionTerm::Value(const Eigen::MatrixXd& cp) {
  const int m = static_cast<int>(colloc_.s.size());
  near_.resize(m);
  cached_cp_.resize(0, 0);  // near_ is about to hold cp's distances, without gradients
  valued_cp_.resize(0, 0);
  points_cp_ = &cp;
  const bool ok = ForEachPoint(value_loop_, [&](int i, Slot& t) {
    Near(i, t, &near_[i]);
    return true;
  });
  if (!ok) return NAN;
  double sum = 0.0;  // in point order: the same with any number of threads
  for (int i = 0; i < m; ++i) {
    for (const PairDistance& d : near_[i]) sum += std::pow(target_ - d.distance, 3);
  }
  valued_cp_ = cp;
  return weight_ * sum / static_cast<double>(m);
}

PathClearance CollisionTerm::Clearance(const Eigen::MatrixXd& cp) {
  PathClearance out;
  out.distance = std::numeric_limits<double>::infinity();
  if (slots_.empty()) slots_.push_back(std::make_unique<Slot>(model_));
  Slot& t = *slots_[0];
  for (int i = 0; i < static_cast<int>(colloc_.s.size()); ++i) {
    colloc_.Evaluate(cp, i, &t.q);
    if (!ForwardKinematics(model_, t.data, t.q).ok()) continue;
    const PairDistance d = world_.Closest(model_, t.data);
    if (d.distance < out.distance) out = PathClearance{d.distance, colloc_.s[i], d.pair};
  }
  return out;
}

}  // namespace sketchmimic
