#include "solve/certificate.hpp"

#include <algorithm>
#include <cmath>

#include "core/guard.hpp"
#include "core/text.hpp"

namespace sketchmimic {

namespace {

// Rows and, between rows more than 1 ms apart, positions interpolated at 1 kHz.
void DenseConfigurations(const SampledTrajectory& tr, std::vector<Eigen::VectorXd>* q, std::vector<double>* t) {
  const int rows = tr.samples();
  for (int k = 0; k < rows; ++k) {
    q->push_back(tr.q.row(k).transpose());
    t->push_back(tr.t[k]);
    if (k + 1 >= rows) break;
    const double h = tr.t[k + 1] - tr.t[k];
    const int sub = static_cast<int>(std::ceil(h * 1000.0 - 1e-9));
    for (int i = 1; i < sub; ++i) {
      const double w = static_cast<double>(i) / sub;
      q->push_back(((1 - w) * tr.q.row(k) + w * tr.q.row(k + 1)).transpose());
      t->push_back(tr.t[k] + w * h);
    }
  }
}

}  // namespace

Certificate CertifySamples(const RobotModel& model, const SampledTrajectory& samples, const CertificateOptions& options) {
  Certificate c;
  c.tolerance = options.tolerance;
  c.limits = CheckSamples(model, samples, options.torque);
  if (options.world) {
    std::vector<Eigen::VectorXd> q;
    std::vector<double> t;
    DenseConfigurations(samples, &q, &t);
    c.clearance = CheckClearance(model, *options.world, q, t);
  }
  return c;
}

Expected<Certificate> CertifyTrajectory(const RobotModel& model, const Trajectory& trajectory,
                                        const CertificateOptions& options, const ClearanceReport* clearance,
                                        const SampleCheck* limits) {
  return GuardApi("certifying a trajectory", [&]() -> Expected<Certificate> {
    if (limits && (clearance || !options.world)) {
      Certificate c;
      c.tolerance = options.tolerance;
      c.limits = *limits;
      if (clearance) c.clearance = *clearance;
      return c;
    }
    auto samples = CertificateSamples(model, trajectory);
    if (!samples.ok()) return samples.status();
    CertificateOptions o = options;
    if (clearance) o.world.reset();
    Certificate c = CertifySamples(model, *samples, o);
    if (clearance) c.clearance = *clearance;
    return c;
  });
}

std::string DescribeAgreement(const RobotModel& model, const ColumnAgreement& a, double tolerance) {
  if (a.joint < 0 || a.ratio <= 1.0 + tolerance) return {};
  const bool prismatic = model.bodies()[a.joint + 1].type == JointType::kPrismatic;
  const char* unit = a.positions ? (prismatic ? "m" : "rad") : (prismatic ? "m/s" : "rad/s");
  return StrFormat("%s disagree: %s %s %.6g %s from t = %.4f s to %.4f s where its %s integrate to %.6g %s (a motion "
                   "within its %s limit differs by at most %.3g %s)",
                   a.positions ? "positions and velocities" : "velocities and accelerations",
                   model.DofName(a.joint).c_str(), a.positions ? "moves" : "changes speed by", a.changed, unit,
                   a.time, a.time + a.step, a.positions ? "velocities" : "accelerations", a.integrated, unit,
                   a.positions ? "acceleration" : "jerk", a.allowed, unit);
}

std::string DescribeLimits(const RobotModel& model, const LimitRatios& ratios, const ColumnAgreement& agreement,
                           bool torque_checked) {
  std::string out = DescribeRatios(model, ratios, torque_checked);
  const std::string disagree = DescribeAgreement(model, agreement, CertificateOptions{}.tolerance);
  return disagree.empty() ? out : out + "; " + disagree;
}

}  // namespace sketchmimic
