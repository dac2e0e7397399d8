#include "geometric/initial_path.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>

#include "core/parallel.hpp"
#include "ik/ik.hpp"

namespace sketchmimic {

std::vector<double> TrapezoidWeights(int m) {
  std::vector<double> w(m, 1.0 / (m - 1));
  w.front() *= 0.5;
  w.back() *= 0.5;
  return w;
}

double GeometricError(const RobotModel& model, RobotData& data, const std::vector<MimicTarget>& targets,
                      const SketchParameterization& sketch, const JointPath& path, int samples) {
  const std::vector<double> s = UniformParameters(samples);
  const std::vector<double> w = TrapezoidWeights(samples);
  double error = 0.0;
  Eigen::VectorXd q;
  for (int i = 0; i < samples; ++i) {
    path.Evaluate(s[i], &q);
    if (!ForwardKinematics(model, data, q).ok()) return NAN;
    for (size_t k = 0; k < targets.size(); ++k) {
      error += w[i] * sketch.weights()[k] *
               (PointPosition(model, data, targets[k].point) - sketch.PositionAt(static_cast<int>(k), s[i])).squaredNorm();
    }
  }
  return error;
}

Eigen::MatrixXd FitControlPointsToConfigurations(const RobotModel& model, const BSplineBasis& basis,
                                                 const std::vector<double>& s, const Eigen::MatrixXd& q) {
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(s.size()), basis.num_control_points());
  for (size_t i = 0; i < s.size(); ++i) {
    const BSplineBasis::Values v = basis.Evaluate(s[i]);
    for (int c = 0; c < BSplineBasis::kOrder; ++c) a(static_cast<Eigen::Index>(i), v.first + c) = v.value[c];
  }
  const Eigen::MatrixXd normal = a.transpose() * a;
  return ClampRowsToLimits(model, normal.ldlt().solve(a.transpose() * q));
}

namespace {

Expected<Eigen::MatrixXd> FitControlPointsToIk(const RobotModel& model, RobotData& data,
                                               const std::vector<MimicTarget>& targets,
                                               const SketchParameterization& sketch, const JointPath& guide) {
  const int ncp = guide.basis.num_control_points();
  const int m = 4 * ncp;
  const std::vector<double> s = UniformParameters(m);
  Eigen::MatrixXd q_samples(m, model.nq());
  std::vector<IkTarget> ik_targets(targets.size());
  Eigen::VectorXd q = guide.Position(0.0);
  for (int i = 0; i < m; ++i) {
    for (size_t k = 0; k < targets.size(); ++k) {
      ik_targets[k] = IkTarget{targets[k].point, sketch.PositionAt(static_cast<int>(k), s[i]),
                               sketch.weights()[k]};
    }
    // Seed from the guide, pulled towards the previous solution for continuity.
    const Eigen::VectorXd seed = i == 0 ? q : Eigen::VectorXd(0.5 * (guide.Position(s[i]) + q));
    IkOptions options;
    options.max_iterations = 30;
    auto ik = SolveIk(model, data, ik_targets, seed, options);
    if (!ik.ok()) return ik.status();
    q = ik->q;
    q_samples.row(i) = q.transpose();
  }
  return FitControlPointsToConfigurations(model, guide.basis, s, q_samples);
}

// Mean depth below the margin over 100 points of the path (0 when clear).
double MeanDepth(const RobotModel& model, RobotData& data, const CollisionWorld& world, const JointPath& path) {
  constexpr int kSamples = 100;
  const double margin = world.options().margin;
  std::vector<PairDistance> near;
  double sum = 0.0;
  for (int i = 0; i <= kSamples; ++i) {
    if (!ForwardKinematics(model, data, path.Position(static_cast<double>(i) / kSamples)).ok()) return INFINITY;
    world.Distances(model, data, margin, &near);
    for (const PairDistance& d : near) sum += margin - d.distance;
  }
  return sum / (kSamples + 1);
}

// Moves q, an IK solution, out of the obstacles' margin while keeping
// the points as near their targets as it can: Levenberg-Marquardt on
//   sum_k w_k |x_k(q) - target_k|^2 + mu sum_obstacle_pairs max(0, d* - d_pair(q))^2
// within the joint limits. A stroke through an obstacle then gets seeds that
// reach towards it from outside instead of through it (planar4 dragged below
// the floor: plain IK folds the arm back through the floor against a joint
// limit, where the clearance penalty cannot pull it out).
Eigen::VectorXd KeepIkClear(const RobotModel& model, RobotData& data, const CollisionWorld& world,
                            const std::vector<IkTarget>& targets, Eigen::VectorXd q) {
  constexpr double kMu = 1e4;  // 1 cm of depth weighs as 1 m of distance from the target
  const double target = world.options().margin + 0.005;
  const int nq = model.nq();
  std::vector<PairDistance> near;
  Eigen::Matrix3Xd point_jacobian(3, nq);
  Eigen::RowVectorXd gradient(nq);
  auto cost = [&](const Eigen::VectorXd& at, bool derivatives, Eigen::MatrixXd* jtj, Eigen::VectorXd* jtr) -> double {
    if (!ForwardKinematics(model, data, at).ok()) return INFINITY;
    double c = 0.0;
    if (derivatives) {
      jtj->setZero(nq, nq);
      jtr->setZero(nq);
    }
    for (const IkTarget& t : targets) {
      const Eigen::Vector3d r = PointPosition(model, data, t.point) - t.position;
      c += t.weight * r.squaredNorm();
      if (derivatives && PointJacobian(model, data, t.point, point_jacobian).ok()) {
        jtj->noalias() += t.weight * point_jacobian.transpose() * point_jacobian;
        jtr->noalias() += t.weight * point_jacobian.transpose() * r;
      }
    }
    world.Distances(model, data, target, &near);
    // Obstacles only: against itself plain IK seeds serve better (on the G1's
    // golf swing, seeds pushed clear of its own body led stage 1 into a pose
    // it could not free).
    std::erase_if(near, [&](const PairDistance& d) { return world.objects()[world.pairs()[d.pair].b].link >= 0; });
    for (const PairDistance& d : near) {
      const double gap = target - d.distance;  // residual sqrt(mu) gap, d(residual)/dq = -sqrt(mu) grad d
      c += kMu * gap * gap;
      if (derivatives) {
        world.Gradient(model, data, d, gradient);
        jtj->noalias() += kMu * gradient.transpose() * gradient;
        jtr->noalias() -= kMu * gap * gradient.transpose();
      }
    }
    return c;
  };
  Eigen::MatrixXd jtj;
  Eigen::VectorXd jtr;
  double c = cost(q, true, &jtj, &jtr);
  if (near.empty()) return q;  // already clear
  double lambda = 1e-3 * std::max(1e-12, jtj.diagonal().maxCoeff());
  for (int it = 0; it < 60 && std::isfinite(c); ++it) {
    Eigen::MatrixXd a = jtj;
    a.diagonal().array() += lambda;
    const Eigen::VectorXd step = a.ldlt().solve(-jtr).cwiseMax(-0.5).cwiseMin(0.5);
    const Eigen::VectorXd trial = ClampToLimits(model, q + step);
    Eigen::MatrixXd trial_jtj;
    Eigen::VectorXd trial_jtr;
    const double trial_cost = cost(trial, true, &trial_jtj, &trial_jtr);
    if (trial_cost < c) {
      const bool small = c - trial_cost < 1e-9 * c;
      q = trial;
      c = trial_cost;
      jtj = std::move(trial_jtj);
      jtr = std::move(trial_jtr);
      lambda = std::max(lambda / 3.0, 1e-12);
      if (small) break;
    } else {
      lambda *= 5.0;
      if (lambda > 1e12) break;
    }
  }
  return q;
}

}  // namespace

Expected<Eigen::MatrixXd> InitialControlPoints(const RobotModel& model, const std::vector<MimicTarget>& targets,
                                               const SketchParameterization& sketch, const BSplineBasis& basis,
                                               int num_seeds, unsigned seed, const CollisionWorld* world) {
  SM_RETURN_IF_ERROR(CheckHasJoints(model));
  SM_RETURN_IF_ERROR(ValidateTargets(model, targets));
  if (static_cast<int>(targets.size()) != sketch.num_sketches()) return InvalidInput("one sketch per target is needed");
  const int ncp = basis.num_control_points();
  std::vector<double> s_max(ncp);
  for (int i = 0; i < ncp; ++i) s_max[i] = basis.ArgMaxOfBasis(i);
  s_max.front() = 0.0;
  s_max.back() = 1.0;
  std::mt19937_64 rng(seed);
  const bool clear = world && !world->empty();
  // A seed's two candidates (below) and their scores.
  struct Candidates {
    Status status = Status::Ok();
    Eigen::MatrixXd cp[2];
    double error[2] = {INFINITY, INFINITY}, depth[2] = {0.0, 0.0};
  };
  auto score = [&](RobotData& data, const Eigen::MatrixXd& cp, double& error, double& depth) {
    const JointPath path{basis, cp};
    depth = clear ? MeanDepth(model, data, *world, path) : 0.0;
    error = GeometricError(model, data, targets, sketch, path, 200) + 10.0 * depth;
  };
  // One seed: IK at the control points' parameters from q (pushed out of the
  // obstacles when keep_clear), and the least-squares fit to dense IK from it.
  auto try_seed = [&](RobotData& data, Eigen::VectorXd q, bool keep_clear, Candidates& out) -> Status {
    std::vector<IkTarget> ik_targets(targets.size());
    Eigen::MatrixXd cp(ncp, model.nq());
    for (int i = 0; i < ncp; ++i) {
      for (size_t k = 0; k < targets.size(); ++k) {
        ik_targets[k] = IkTarget{targets[k].point, sketch.PositionAt(static_cast<int>(k), s_max[i]),
                                 sketch.weights()[k]};
      }
      IkOptions ik_options;
      ik_options.max_iterations = i == 0 ? 200 : 50;
      auto ik = SolveIk(model, data, ik_targets, q, ik_options);
      if (!ik.ok()) return ik.status();
      q = keep_clear ? KeepIkClear(model, data, *world, ik_targets, ik->q) : ik->q;
      cp.row(i) = q.transpose();
    }
    out.cp[0] = cp;
    score(data, cp, out.error[0], out.depth[0]);
    // Beyond the paper: the IV-B control points are not on the curve, so the
    // spline through them cuts corners. A second candidate solves IK densely
    // along s (seeded from that spline, so it stays on the same IK branch) and
    // fits control points to those configurations by least squares.
    auto fitted = FitControlPointsToIk(model, data, targets, sketch, JointPath{basis, cp});
    if (!fitted.ok()) return fitted.status();
    out.cp[1] = *fitted;
    score(data, *fitted, out.error[1], out.depth[1]);
    return Status::Ok();
  };
  Eigen::MatrixXd best;
  double best_error = INFINITY, best_depth = 0.0;
  // The seeds drawn in order, tried on the solver's threads, the best kept in
  // the same order (the first of equals): the same pick with any thread count.
  auto try_seeds = [&](int count, bool keep_clear) -> Status {
    std::vector<Eigen::VectorXd> starts;
    for (int trial = 0; trial < count; ++trial) {
      starts.push_back(trial > 0 ? SampleConfiguration(model, rng) : model.NeutralConfiguration());
    }
    std::vector<Candidates> found(starts.size());
    const int slots = ParallelSlots(count, 1);
    std::vector<std::unique_ptr<RobotData>> data;
    for (int k = 0; k < slots; ++k) data.push_back(std::make_unique<RobotData>(model));
    ParallelFor(count, slots, [&](int begin, int end, int slot) {
      for (int t = begin; t < end; ++t) found[t].status = try_seed(*data[slot], starts[t], keep_clear, found[t]);
    });
    for (const Candidates& c : found) {
      SM_RETURN_IF_ERROR(c.status);
      for (int k = 0; k < 2; ++k) {
        if (c.error[k] < best_error) {
          best_error = c.error[k];
          best_depth = c.depth[k];
          best = c.cp[k];
        }
      }
    }
    return Status::Ok();
  };
  SM_RETURN_IF_ERROR(try_seeds(std::max(1, num_seeds) * (clear ? 2 : 1), false));
  // When every seed runs deep through an obstacle (a stroke drawn through
  // it), more seeds reach towards the stroke from outside the obstacles. Only
  // then: where plain seeds are nearly clear they fit better (the TX90L on its
  // board: 8.9e-5 m^2 against 4.2e-3 when clear seeds compete).
  constexpr double kDeep = 0.05;  // m of mean depth below the margin
  if (clear && best_depth > kDeep) SM_RETURN_IF_ERROR(try_seeds(std::max(1, num_seeds), true));
  return best;
}

}  // namespace sketchmimic
