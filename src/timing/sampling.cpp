#include "timing/sampling.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include "core/guard.hpp"
#include "core/parallel.hpp"
#include "core/text.hpp"
#include "robot/dynamics.hpp"
#include "robot/stance.hpp"

namespace sketchmimic {

namespace {

std::string Num(double v) { return FormatNumber(v); }

}  // namespace

Expected<SampledTrajectory> SampleTrajectoryAt(const RobotModel& model, const Trajectory& trajectory,
                                               const std::vector<double>& times, bool torques,
                                               std::vector<double>* path_parameters) {
  return GuardApi("sampling a trajectory", [&]() -> Expected<SampledTrajectory> {
    SampledTrajectory out;
    out.joint_names = model.DofNames();
    out.t = times;
    const int n = model.nq(), m = static_cast<int>(times.size());
    out.q.resize(m, n);
    out.qd.resize(m, n);
    out.qdd.resize(m, n);
    const bool tau_rows = torques && model.has_inertials();
    if (tau_rows) out.tau.resize(m, n);
    const bool jerk = trajectory.scaling.smooth();
    if (jerk) out.qddd.resize(m, n);
    if (path_parameters) path_parameters->resize(m);
    // Ranges of rows on the solver's threads (each row is its own).
    struct Slot {
      explicit Slot(const RobotModel& model) : data(model), tau(model.nq()) {}
      RobotData data;
      Eigen::VectorXd tau;
      TrajectoryPoint p;
      PathDerivatives work;
    };
    constexpr int kRange = 250;
    std::vector<Status> failed(static_cast<size_t>(RangeCount(m, kRange)), Status::Ok());
    const auto make = [&] { return std::make_unique<Slot>(model); };
    ForEachRange(m, kRange, make, [&](int begin, int end, int r, Slot& w) {
      for (int k = begin; k < end; ++k) {
        const PathState state = trajectory.scaling.AtTime(times[k]);
        if (path_parameters) (*path_parameters)[k] = state.s;
        trajectory.EvaluateInto(state, times[k], w.p, w.work, jerk);
        out.q.row(k) = w.p.q.transpose();
        out.qd.row(k) = w.p.qd.transpose();
        out.qdd.row(k) = w.p.qdd.transpose();
        if (jerk) out.qddd.row(k) = w.p.qddd.transpose();
        if (tau_rows) {
          // Standing, the soles carry the body (robot/contact_split): the
          // legs' torques are not the root-held ones of legs in the air.
          ContactWrench wrench;
          Status st = model.stance() ? StanceWrench(model, w.data, w.p.q, w.p.qd, w.p.qdd, wrench, &w.tau)
                                     : InverseDynamics(model, w.data, w.p.q, w.p.qd, w.p.qdd, w.tau);
          if (!st.ok()) {
            failed[static_cast<size_t>(r)] = std::move(st);
            return;
          }
          out.tau.row(k) = w.tau.transpose();
        }
      }
    });
    for (Status& st : failed) {
      if (!st.ok()) return st;  // the first range's failure, as one pass would stop there
    }
    return out;
  });
}

Expected<SampledTrajectory> SampleTrajectory(const RobotModel& model, const Trajectory& trajectory, double rate_hz) {
  if (!(rate_hz > 0.0) || !std::isfinite(rate_hz) || rate_hz > 1e5) {
    return InvalidInput("sample rate " + Num(rate_hz) + " Hz must be in (0, 100000]");
  }
  const double duration = trajectory.duration();
  if (!(duration > 0.0) || !std::isfinite(duration)) return InvalidInput("trajectory has no duration");
  const double steps_real = std::floor(duration * rate_hz + 1e-9);
  if (steps_real > 50'000'000) {
    return InvalidInput("sample rate " + Num(rate_hz) + " Hz: the " + Num(duration) + " s trajectory would have " +
                        Num(steps_real + 1) + " samples (at most 50000001)");
  }
  const long steps = static_cast<long>(steps_real);
  std::vector<double> times;
  times.reserve(steps + 2);
  for (long k = 0; k <= steps; ++k) times.push_back(k / rate_hz);
  if (duration - times.back() > 1e-9) times.push_back(duration);
  return SampleTrajectoryAt(model, trajectory, times, true, nullptr);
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

// Derivatives at the rows of a column (velocities from positions,
// accelerations from velocities): the slope at t_k of the parabola through
// rows k-1, k, k+1 (the first and last rows take the first and last three).
Eigen::MatrixXd RowDerivative(const std::vector<double>& t, const Eigen::MatrixXd& x) {
  const int m = static_cast<int>(x.rows());
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(m, x.cols());
  if (m < 2) return d;
  if (m == 2) {
    d.row(0) = d.row(1) = (x.row(1) - x.row(0)) / (t[1] - t[0]);
    return d;
  }
  for (int k = 0; k < m; ++k) {
    const int c = std::clamp(k, 1, m - 2);
    const double t0 = t[c - 1], t1 = t[c], t2 = t[c + 1], tk = t[k];
    const double l0 = (2 * tk - t1 - t2) / ((t0 - t1) * (t0 - t2));
    const double l1 = (2 * tk - t0 - t2) / ((t1 - t0) * (t1 - t2));
    const double l2 = (2 * tk - t0 - t1) / ((t2 - t0) * (t2 - t1));
    d.row(k) = l0 * x.row(c - 1) + l1 * x.row(c) + l2 * x.row(c + 1);
  }
  return d;
}

// Accelerations at the rows from positions alone: twice the second divided
// difference (a weighted mean of the acceleration over rows k-1..k+1; the
// first and last rows take their neighbour's).
Eigen::MatrixXd SecondDifference(const std::vector<double>& t, const Eigen::MatrixXd& q) {
  const int m = static_cast<int>(q.rows());
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(m, q.cols());
  if (m < 3) return a;
  for (int k = 1; k + 1 < m; ++k) {
    const Eigen::RowVectorXd right = (q.row(k + 1) - q.row(k)) / (t[k + 1] - t[k]);
    const Eigen::RowVectorXd left = (q.row(k) - q.row(k - 1)) / (t[k] - t[k - 1]);
    a.row(k) = 2.0 * (right - left) / (t[k + 1] - t[k - 1]);
  }
  a.row(0) = a.row(1);
  a.row(m - 1) = a.row(m - 2);
  return a;
}

// Jerk ratios from the change of acceleration between rows (with rest before
// the first and after the last row, one typical step away). Accelerations
// derived from positions are divided differences: their changes between
// interior rows are the positions' third divided differences (weighted means
// of the jerk), and the copied first and last rows are left out.
LimitRatios FiniteDifferenceJerk(const RobotModel& model, const std::vector<double>& t, const Eigen::MatrixXd& qdd,
                                 bool derived) {
  LimitRatios r;
  const int rows = static_cast<int>(t.size()), n = model.nq();
  if (rows == 0) return r;
  const double step = rows > 1 ? (t[rows - 1] - t[0]) / (rows - 1) : 1e-3;
  const auto visit = [&](int j, double dqdd, double dt, double time) {
    const double limit = model.limits()[j].jerk;
    if (!std::isfinite(limit) || !(dt > 0.0)) return;
    const double ratio = std::abs(dqdd) / dt / limit;
    if (ratio > r[LimitKind::kJerk].ratio) {
      r[LimitKind::kJerk].ratio = ratio;
      r[LimitKind::kJerk].joint = j;
      r[LimitKind::kJerk].time = time;
    }
  };
  for (int j = 0; j < n; ++j) {
    if (!derived) {
      visit(j, qdd(0, j), step, t[0]);
      visit(j, qdd(rows - 1, j), step, t[rows - 1]);
    }
    for (int k = derived ? 1 : 0; k + (derived ? 2 : 1) < rows; ++k) {
      visit(j, qdd(k + 1, j) - qdd(k, j), derived ? (t[k + 2] - t[k - 1]) / 3.0 : t[k + 1] - t[k],
            t[k]);
    }
  }
  r[LimitKind::kJerk].implied = true;
  return r;
}

// The trapezoid rule against the change of a column over one step.
void Agree(double changed, double rate0, double rate1, double bound_rate, double h, double magnitude, int joint,
           double time, bool positions, ColumnAgreement& worst) {
  const double integrated = 0.5 * h * (rate0 + rate1);
  const double rounding = kWrittenRelativeResolution * magnitude + 1e-300;
  const double allowed = 0.25 * bound_rate * h * h + rounding;
  const double ratio = std::abs(changed - integrated) / allowed;
  if (std::isnan(worst.ratio)) return;  // NaN counts as the worst, and the first one stays
  if (!(ratio <= worst.ratio)) worst = ColumnAgreement{ratio, joint, time, h, changed, integrated, allowed, positions};
}

// The worse of two agreements, `earlier`'s if they are equal (as Agree keeps it).
void MergeAgreement(const ColumnAgreement& later, ColumnAgreement& earlier) {
  if (std::isnan(earlier.ratio)) return;
  if (!(later.ratio <= earlier.ratio)) earlier = later;
}

}  // namespace

EndAcceleration EndAccelerations(const RobotModel& model, const SampledTrajectory& tr) {
  EndAcceleration e;
  const int rows = tr.samples();
  if (rows == 0 || tr.qdd.rows() != rows) return e;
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

SampleCheck CheckSamples(const RobotModel& model, const SampledTrajectory& tr, bool check_torque) {
  SampleCheck check;
  const int rows = tr.samples(), n = model.nq();
  check.samples = rows;
  check.duration = rows > 0 ? tr.t.back() - tr.t.front() : 0.0;
  const bool torque = check_torque && model.has_inertials();
  check.torque_checked = torque;
  check.jerk_checked = model.has_jerk_limits();
  if (rows == 0 || tr.q.rows() != rows || tr.q.cols() != n) return check;
  const bool given_qd = tr.has_velocities && tr.qd.rows() == rows && tr.qd.cols() == n;
  const bool given_qdd = given_qd && tr.has_accelerations && tr.qdd.rows() == rows && tr.qdd.cols() == n;
  const Eigen::MatrixXd qd = given_qd ? tr.qd : RowDerivative(tr.t, tr.q);
  const Eigen::MatrixXd qdd = given_qdd ? tr.qdd : given_qd ? RowDerivative(tr.t, tr.qd) : SecondDifference(tr.t, tr.q);
  if (!given_qd) check.derived.push_back("velocities");
  if (!given_qdd) check.derived.push_back("accelerations");
  const bool jerk_columns = model.has_jerk_limits() && tr.qddd.rows() == rows && tr.qddd.cols() == n;
  LimitRatios& ratios = check.ratios;
  if (model.has_jerk_limits()) ratios.Merge(FiniteDifferenceJerk(model, tr.t, qdd, !given_qdd));
  // Ranges of rows on the solver's threads, each with its own worst ratios
  // and agreement, merged in order: the first of equals, as in one pass.
  struct Part {
    LimitRatios ratios;
    ColumnAgreement agreement;
  };
  const auto check_rows = [&](int begin, int end, RobotData& data, Part& part) {
    Eigen::VectorXd qddd;
    for (int k = begin; k < end; ++k) {
      const Eigen::VectorXd q = tr.q.row(k).transpose(), v = qd.row(k).transpose(), a = qdd.row(k).transpose();
      if (jerk_columns) qddd = tr.qddd.row(k).transpose();
      LimitRatios row = EvaluateLimits(model, data, q, v, a, torque, tr.t[k], nullptr, jerk_columns ? &qddd : nullptr);
      row[LimitKind::kVelocity].implied = !given_qd;
      row[LimitKind::kAcceleration].implied = !given_qdd;
      row[LimitKind::kTorque].implied = !given_qdd;
      part.ratios.Merge(row);
      if (k + 1 >= rows) continue;
      const double h = tr.t[k + 1] - tr.t[k], mid = tr.t[k] + 0.5 * h;
      const Eigen::VectorXd q1 = tr.q.row(k + 1).transpose(), v1 = qd.row(k + 1).transpose();
      // What the step implies: mean velocity from the positions, mean
      // acceleration from the velocities (or the positions' divided difference,
      // already the rows' accelerations), and the torque with it mid-step.
      LimitRatios between;
      for (int j = 0; j < n; ++j) {
        const DofLimits& l = model.limits()[j];
        const double mean_v = std::abs(q1[j] - q[j]) / h / l.velocity;
        if (!(mean_v <= between[LimitKind::kVelocity].ratio)) {
          between[LimitKind::kVelocity].ratio = mean_v;
          between[LimitKind::kVelocity].joint = j;
          between[LimitKind::kVelocity].time = mid;
        }
        if (given_qd) {
          const double mean_a = std::abs(v1[j] - v[j]) / h / l.acceleration;
          if (!(mean_a <= between[LimitKind::kAcceleration].ratio)) {
            between[LimitKind::kAcceleration].ratio = mean_a;
            between[LimitKind::kAcceleration].joint = j;
            between[LimitKind::kAcceleration].time = mid;
          }
          Agree(q1[j] - q[j], v[j], v1[j], l.acceleration, h,
                std::abs(q[j]) + std::abs(q1[j]) + 0.5 * h * (std::abs(v[j]) + std::abs(v1[j])), j, tr.t[k], true,
                part.agreement);
        }
        if (given_qdd && std::isfinite(l.jerk)) {
          Agree(v1[j] - v[j], a[j], qdd(k + 1, j), l.jerk, h,
                std::abs(v[j]) + std::abs(v1[j]) + 0.5 * h * (std::abs(a[j]) + std::abs(qdd(k + 1, j))), j, tr.t[k],
                false, part.agreement);
        }
      }
      between[LimitKind::kVelocity].implied = between[LimitKind::kAcceleration].implied = true;
      part.ratios.Merge(between);
      if (torque && given_qd) {
        const Eigen::VectorXd qm = 0.5 * (q + q1), vm = 0.5 * (v + v1), am = (v1 - v) / h;
        LimitRatios step = EvaluateLimits(model, data, qm, vm, am, torque, mid);
        step[LimitKind::kVelocity].ratio = step[LimitKind::kAcceleration].ratio = 0.0;  // only the torque is new here
        step.position_excess = 0.0;
        step[LimitKind::kTorque].implied = true;
        part.ratios.Merge(step);
      }
      if (torque) {
        const int sub = static_cast<int>(std::ceil(h * 1000.0 - 1e-9));
        const Eigen::VectorXd a1 = qdd.row(k + 1).transpose();
        for (int i = 1; i < sub; ++i) {
          const double w = static_cast<double>(i) / sub;
          LimitRatios inner = EvaluateLimits(model, data, (1 - w) * q + w * q1, (1 - w) * v + w * v1,
                                             (1 - w) * a + w * a1, torque, tr.t[k] + w * h);
          inner[LimitKind::kVelocity].implied = !given_qd;
          inner[LimitKind::kAcceleration].implied = !given_qdd;
          inner[LimitKind::kTorque].implied = !given_qdd;
          part.ratios.Merge(inner);
        }
      }
    }
  };
  constexpr int kRange = 250;
  std::vector<Part> parts(static_cast<size_t>(RangeCount(rows, kRange)));
  const auto make = [&] { return std::make_unique<RobotData>(model); };
  ForEachRange(rows, kRange, make, [&](int begin, int end, int r, RobotData& data) {
    check_rows(begin, end, data, parts[static_cast<size_t>(r)]);
  });
  for (const Part& part : parts) {
    ratios.Merge(part.ratios);
    MergeAgreement(part.agreement, check.agreement);
  }
  return check;
}

std::vector<double> CertificateTimes(const Trajectory& trajectory) {
  const double duration = trajectory.duration();
  if (!(duration > 0.0) || !std::isfinite(duration)) return {0.0};
  const long steps = static_cast<long>(std::floor(duration * 1000.0 + 1e-9));
  std::vector<double> times;
  times.reserve(steps + 2 + trajectory.scaling.segments());
  for (long k = 0; k <= steps; ++k) times.push_back(k / 1000.0);
  if (duration - times.back() > 1e-9) times.push_back(duration);
  // Segment boundaries, unless within a microsecond of a sample already there.
  const std::vector<double>& nodes = trajectory.scaling.node_times();
  bool added = false;
  for (size_t i = 1; i + 1 < nodes.size(); ++i) {
    const double node = nodes[i];
    if (std::abs(node - std::round(node * 1000.0) / 1000.0) > 1e-6 && node > 0.0 && node < duration) {
      times.push_back(node);
      added = true;
    }
  }
  if (added) std::sort(times.begin(), times.end());
  return times;
}

Expected<SampledTrajectory> CertificateSamples(const RobotModel& model, const Trajectory& trajectory) {
  if (!(trajectory.duration() > 0.0) || !std::isfinite(trajectory.duration())) {
    return InvalidInput("trajectory has no duration");
  }
  return SampleTrajectoryAt(model, trajectory, CertificateTimes(trajectory), false, nullptr);
}

Expected<SampleCheck> CheckResultSamples(const RobotModel& model, const Trajectory& trajectory, bool check_torque) {
  auto samples = CertificateSamples(model, trajectory);
  if (!samples.ok()) return samples.status();
  return CheckSamples(model, *samples, check_torque);
}

}  // namespace sketchmimic
