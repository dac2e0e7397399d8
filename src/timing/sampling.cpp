#include "timing/sampling.hpp"

#include <cmath>

#include "core/guard.hpp"
#include "core/text.hpp"
#include "robot/dynamics.hpp"

namespace sketchmimic {

namespace {

std::string Num(double v) { return FormatNumber(v); }

}  // namespace

Expected<SampledTrajectory> SampleTrajectory(const RobotModel& model, const Trajectory& trajectory, double rate_hz) {
  return GuardApi("sampling a trajectory", [&]() -> Expected<SampledTrajectory> {
    if (!(rate_hz > 0.0) || !std::isfinite(rate_hz) || rate_hz > 1e5) {
      return InvalidInput("sample rate " + Num(rate_hz) + " Hz must be in (0, 100000]");
    }
    const double duration = trajectory.duration();
    if (!(duration > 0.0) || !std::isfinite(duration)) return InvalidInput("trajectory has no duration");
    const long steps = static_cast<long>(std::floor(duration * rate_hz + 1e-9));
    if (steps > 50'000'000) return InvalidInput("trajectory would have too many samples at " + Num(rate_hz) + " Hz");
    std::vector<double> times;
    for (long k = 0; k <= steps; ++k) times.push_back(k / rate_hz);
    if (duration - times.back() > 1e-9) times.push_back(duration);
    SampledTrajectory out;
    out.joint_names = model.DofNames();
    out.t = times;
    const int n = model.nq(), m = static_cast<int>(times.size());
    out.q.resize(m, n);
    out.qd.resize(m, n);
    out.qdd.resize(m, n);
    if (model.has_inertials()) out.tau.resize(m, n);
    const bool jerk = trajectory.scaling.smooth();
    if (jerk) out.qddd.resize(m, n);
    RobotData data(model);
    Eigen::VectorXd tau(n);
    TrajectoryPoint p;
    PathDerivatives work;
    for (int k = 0; k < m; ++k) {
      trajectory.EvaluateInto(trajectory.scaling.AtTime(times[k]), times[k], p, work, jerk);
      out.q.row(k) = p.q.transpose();
      out.qd.row(k) = p.qd.transpose();
      out.qdd.row(k) = p.qdd.transpose();
      if (jerk) out.qddd.row(k) = p.qddd.transpose();
      if (model.has_inertials()) {
        SM_RETURN_IF_ERROR(InverseDynamics(model, data, p.q, p.qd, p.qdd, tau));
        out.tau.row(k) = tau.transpose();
      }
    }
    return out;
  });
}

Expected<SampledTrajectory> ThinSamples(const SampledTrajectory& full, double source_rate_hz, double rate_hz) {
  if (!(rate_hz > 0.0) || !(rate_hz <= source_rate_hz)) {
    return InvalidInput("sample rate " + Num(rate_hz) + " Hz must be in (0, " + Num(source_rate_hz) + "]");
  }
  if (full.samples() == 0) return InvalidInput("trajectory has no samples");
  const int stride = std::max(1, static_cast<int>(std::lround(source_rate_hz / rate_hz)));
  std::vector<int> rows;
  for (int k = 0; k < full.samples(); k += stride) rows.push_back(k);
  if (rows.back() != full.samples() - 1) rows.push_back(full.samples() - 1);
  SampledTrajectory out;
  out.joint_names = full.joint_names;
  out.header_notes = full.header_notes;
  const auto pick = [&rows](const Eigen::MatrixXd& src) {
    if (src.rows() == 0) return Eigen::MatrixXd();
    Eigen::MatrixXd dst(rows.size(), src.cols());
    for (size_t i = 0; i < rows.size(); ++i) dst.row(i) = src.row(rows[i]);
    return dst;
  };
  for (int k : rows) out.t.push_back(full.t[k]);
  out.q = pick(full.q);
  out.qd = pick(full.qd);
  out.qdd = pick(full.qdd);
  out.tau = pick(full.tau);
  out.qddd = pick(full.qddd);
  return out;
}

namespace {

// Jerk ratios from the change of acceleration between rows (with rest before
// the first and after the last row, one typical step away).
LimitRatios FiniteDifferenceJerk(const RobotModel& model, const SampledTrajectory& tr) {
  LimitRatios r;
  const int rows = tr.samples(), n = model.nq();
  if (rows == 0) return r;
  const double step = rows > 1 ? (tr.t[rows - 1] - tr.t[0]) / (rows - 1) : 1e-3;
  const auto visit = [&](int j, double dqdd, double dt, double t) {
    const double limit = model.limits()[j].jerk;
    if (!std::isfinite(limit) || !(dt > 0.0)) return;
    const double ratio = std::abs(dqdd) / dt / limit;
    if (ratio > r.jerk) {
      r.jerk = ratio;
      r.jerk_joint = j;
      r.jerk_time = t;
    }
  };
  for (int j = 0; j < n; ++j) {
    visit(j, tr.qdd(0, j), step, tr.t[0]);
    visit(j, tr.qdd(rows - 1, j), step, tr.t[rows - 1]);
    for (int k = 0; k + 1 < rows; ++k) visit(j, tr.qdd(k + 1, j) - tr.qdd(k, j), tr.t[k + 1] - tr.t[k], tr.t[k]);
  }
  return r;
}

}  // namespace

EndAcceleration EndAccelerations(const RobotModel& model, const SampledTrajectory& tr) {
  EndAcceleration e;
  const int rows = tr.samples();
  if (rows == 0) return e;
  for (const int k : {0, rows - 1}) {
    for (int j = 0; j < model.nq(); ++j) {
      const double ratio = std::abs(tr.qdd(k, j)) / model.limits()[j].acceleration;
      if (ratio > e.ratio) {
        e.ratio = ratio;
        e.joint = j;
        e.at_start = k == 0;
      }
    }
  }
  return e;
}

LimitRatios CheckSampledTrajectory(const RobotModel& model, const SampledTrajectory& tr, bool check_torque) {
  RobotData data(model);
  const bool torque = check_torque && model.has_inertials();
  const bool jerk_columns = model.has_jerk_limits() && tr.qddd.rows() == tr.samples() && tr.qddd.cols() == model.nq();
  LimitRatios ratios;
  if (model.has_jerk_limits()) ratios.Merge(FiniteDifferenceJerk(model, tr));
  const int rows = tr.samples();
  Eigen::VectorXd qddd;
  for (int k = 0; k < rows; ++k) {
    const Eigen::VectorXd q = tr.q.row(k).transpose(), qd = tr.qd.row(k).transpose(), qdd = tr.qdd.row(k).transpose();
    if (jerk_columns) qddd = tr.qddd.row(k).transpose();
    ratios.Merge(EvaluateLimits(model, data, q, qd, qdd, torque, tr.t[k], nullptr, jerk_columns ? &qddd : nullptr));
    if (k + 1 < rows && torque) {
      const double dt = tr.t[k + 1] - tr.t[k];
      const int sub = static_cast<int>(std::ceil(dt * 1000.0));
      for (int i = 1; i < sub; ++i) {
        const double w = static_cast<double>(i) / sub;
        const Eigen::VectorXd qi = (1 - w) * q + w * tr.q.row(k + 1).transpose();
        const Eigen::VectorXd qdi = (1 - w) * qd + w * tr.qd.row(k + 1).transpose();
        const Eigen::VectorXd qddi = (1 - w) * qdd + w * tr.qdd.row(k + 1).transpose();
        ratios.Merge(EvaluateLimits(model, data, qi, qdi, qddi, torque, tr.t[k] + w * dt));
      }
    }
  }
  return ratios;
}

}  // namespace sketchmimic
