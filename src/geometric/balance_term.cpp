#include "geometric/balance_term.hpp"

#include <cmath>

#include "robot/kinematics.hpp"

namespace sketchmimic {

namespace {

// Per dof, a bound on its column of the centre of mass's Jacobian at any
// configuration: the mass share of each body it moves times the longest
// that body's centre of mass can be from the joint (the offsets along the
// chain between them, and the centre of mass's own).
Eigen::VectorXd ColumnBounds(const RobotModel& model) {
  const auto& bodies = model.bodies();
  const double total = model.TotalMass();
  Eigen::VectorXd bound = Eigen::VectorXd::Zero(model.nq());
  if (!(total > 0.0)) return bound;
  for (size_t k = 1; k < bodies.size(); ++k) {
    const double share = bodies[k].mass_properties.mass / total;
    double reach = bodies[k].mass_properties.com.norm();  // from body k's joint, then up its chain
    for (int b = static_cast<int>(k); b > 0; b = bodies[b].parent) {
      bound[b - 1] += share * (bodies[b].type == JointType::kPrismatic ? 1.0 : reach);
      reach += bodies[b].parent_from_joint.translation.norm();
    }
  }
  return bound;
}

}  // namespace

BalanceTerm::BalanceTerm(const RobotModel& model, const BSplineBasis& basis, std::vector<double> s)
    : model_(model), stance_(*model.stance()), colloc_(CollocationBasis::Create(basis, s)), data_(model) {
  com_jacobian_.resize(3, model.nq());
  column_bound_ = ColumnBounds(model);
  reference_q_ = Eigen::MatrixXd::Constant(model.nq(), static_cast<Eigen::Index>(colloc_.s.size()), NAN);
  reference_margin_.assign(colloc_.s.size(), NAN);
}

bool BalanceTerm::Update(const Eigen::MatrixXd& cp) {
  if (cached_cp_.rows() == cp.rows() && cached_cp_.cols() == cp.cols() && cached_cp_ == cp) return true;
  cached_cp_.resize(0, 0);
  active_.clear();
  margin_.assign(colloc_.s.size(), 0.0);
  for (int i = 0; i < static_cast<int>(colloc_.s.size()); ++i) {
    colloc_.Evaluate(cp, i, &q_);
    // Far inside at a reference configuration and not moved far since: no
    // edge can be near (the margin is 1-Lipschitz in the centre of mass, which
    // moves at most sum_j |dq_j| bound_j); its lower bound stands for it.
    if (!std::isnan(reference_margin_[i])) {
      const double moved = (q_ - reference_q_.col(i)).cwiseAbs().dot(column_bound_);
      if (reference_margin_[i] - moved > kInset) {
        margin_[i] = reference_margin_[i] - moved;
        continue;
      }
    }
    if (!ForwardKinematics(model_, data_, q_).ok()) return false;
    const Eigen::Vector3d c = CentreOfMass(model_, data_) - stance_.origin;
    const Eigen::Vector2d p(c.dot(stance_.t1), c.dot(stance_.t2));
    margin_[i] = ShrunkMargin(stance_, p);
    reference_q_.col(i) = q_;
    reference_margin_[i] = margin_[i];
    bool jacobian = false;
    for (size_t k = 0; k < stance_.edge_normal.size(); ++k) {
      const Eigen::Vector2d& e = stance_.edge_normal[k];
      const double gap = e.dot(p) - (stance_.edge_offset[k] - kInset);
      if (!(gap > 0.0)) continue;
      if (!jacobian) CentreOfMassJacobian(model_, data_, com_jacobian_);
      jacobian = true;
      const Eigen::Vector3d direction = e.x() * stance_.t1 + e.y() * stance_.t2;
      active_.push_back({i, gap, direction.transpose() * com_jacobian_});
    }
  }
  cached_cp_ = cp;
  return true;
}

double BalanceTerm::Value(const Eigen::MatrixXd& cp) {
  if (!Update(cp)) return NAN;
  double sum = 0.0;
  for (const Active& a : active_) sum += a.gap * a.gap * a.gap;
  return weight_ / static_cast<double>(colloc_.s.size()) * sum;
}

PathBalance BalanceTerm::Balance(const Eigen::MatrixXd& cp) {
  PathBalance out;
  if (!Update(cp)) return out;
  for (size_t i = 0; i < margin_.size(); ++i) {
    if (margin_[i] < out.margin) out = {margin_[i], colloc_.s[i]};
  }
  return out;
}

}  // namespace sketchmimic
