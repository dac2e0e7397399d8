#include "baselines/pollard.hpp"

#include <chrono>
#include <cmath>

#include "core/guard.hpp"
#include "ik/ik.hpp"
#include "robot/dynamics.hpp"
#include "robot/kinematics.hpp"
#include "solve/certificate.hpp"
#include "timing/feasibility.hpp"

namespace sketchmimic {

Expected<PollardResult> SolvePollard(std::shared_ptr<const RobotModel> model, const std::vector<MimicTarget>& targets,
                                     const PollardOptions& options, bool check_torque) {
  return GuardApi("tracking (Pollard)", [&]() -> Expected<PollardResult> {
    const auto t0 = std::chrono::steady_clock::now();
    if (!model) return InvalidInput("no robot model");
    const RobotModel& m = *model;
    SM_RETURN_IF_ERROR(CheckPlannable(m));
    SM_RETURN_IF_ERROR(ValidateTargets(m, targets));
    auto parameterized = ParameterizeTargets(targets);
    if (!parameterized.ok()) return parameterized.status();
    const SketchParameterization& param = *parameterized;
    const int n = m.nq();
    const double dt = 1.0 / options.rate_hz;
    const double duration = param.duration();
    const int steps = static_cast<int>(std::ceil(duration / dt));
    RobotData data(m);
    // Target configurations: IK of the sketch at each instant, continuous in time.
    std::vector<Eigen::VectorXd> target(steps + 1);
    std::vector<IkTarget> ik(targets.size());
    Eigen::VectorXd seed = m.NeutralConfiguration();
    for (int k = 0; k <= steps; ++k) {
      const double t = std::min(duration, k * dt);
      const double s = param.ParameterAtTime(t);
      for (size_t p = 0; p < targets.size(); ++p) {
        ik[p] = IkTarget{targets[p].point, param.PositionAt(static_cast<int>(p), s), targets[p].weight};
      }
      IkOptions io;
      io.max_iterations = k == 0 ? 200 : 20;
      auto sol = SolveIk(m, data, ik, seed, io);
      if (!sol.ok()) return sol.status();
      seed = sol->q;
      target[k] = sol->q;
    }
    // Track with a critically damped law, each step limited to what the robot can do.
    PollardResult result;
    SampledTrajectory& tr = result.trajectory;
    tr.joint_names = m.DofNames();
    tr.q.resize(steps + 1, n);
    tr.qd.resize(steps + 1, n);
    tr.qdd.resize(steps + 1, n);
    if (m.has_inertials()) tr.tau.resize(steps + 1, n);
    Eigen::VectorXd q = target[0], qd = Eigen::VectorXd::Zero(n), qdd(n), tau(n), bias(n), zero = Eigen::VectorXd::Zero(n);
    const double kp = options.gain, kd = 2.0 * std::sqrt(options.gain);
    for (int k = 0; k <= steps; ++k) {
      const Eigen::VectorXd target_qd = k < steps ? Eigen::VectorXd((target[k + 1] - target[k]) / dt) : zero;
      Eigen::VectorXd desired = kp * (target[k] - q) + kd * (target_qd - qd);
      // Velocity and position limits one step ahead, then acceleration limits.
      for (int j = 0; j < n; ++j) {
        const DofLimits& l = m.limits()[j];
        const double v_lo = std::max(-l.velocity, (l.lower - q[j]) / dt), v_hi = std::min(l.velocity, (l.upper - q[j]) / dt);
        desired[j] = std::clamp(desired[j], (v_lo - qd[j]) / dt, (v_hi - qd[j]) / dt);
        desired[j] = std::clamp(desired[j], -l.acceleration, l.acceleration);
      }
      // Torque limits: the largest fraction lambda of the desired acceleration
      // with |M (lambda qdd) + C + G| <= effort (torque is affine in lambda),
      // at the step's start and at its middle (where the certificate checks
      // the step's constant acceleration too).
      double lambda = 1.0;
      if (m.has_inertials()) {
        // The middle depends on lambda: a few passes settle it (to ~1e-12).
        for (int pass = 0; pass < 4; ++pass) {
          // The middle as the certificate takes it: the mean of the step's two positions and velocities.
          const double w = pass == 0 ? 0.0 : 0.5;
          const Eigen::VectorXd qa = q + w * (qd * dt + 0.5 * lambda * desired * dt * dt);
          const Eigen::VectorXd qda = qd + w * lambda * desired * dt;
          SM_RETURN_IF_ERROR(InverseDynamics(m, data, qa, qda, zero, bias));
          SM_RETURN_IF_ERROR(InverseDynamics(m, data, qa, qda, desired, tau));
          for (int j = 0; j < n; ++j) {
            const double e = m.limits()[j].effort, slope = tau[j] - bias[j];
            if (std::abs(bias[j] + lambda * slope) <= e || slope == 0.0) continue;
            const double bound = (slope > 0 ? e : -e) - bias[j];
            lambda = std::min(lambda, std::max(0.0, bound / slope));
          }
        }
      }
      qdd = lambda * desired;
      tr.t.push_back(k * dt);
      tr.q.row(k) = q.transpose();
      tr.qd.row(k) = qd.transpose();
      tr.qdd.row(k) = qdd.transpose();
      if (m.has_inertials()) {
        SM_RETURN_IF_ERROR(InverseDynamics(m, data, q, qd, qdd, tau));
        tr.tau.row(k) = tau.transpose();
      }
      // Constant acceleration over the step.
      q += qd * dt + 0.5 * qdd * dt * dt;
      qd += qdd * dt;
    }
    // eq. 3 with the sketch's own timing.
    double weight_sum = 0.0, geometric_mse = 0.0;
    for (const MimicTarget& t : targets) weight_sum += t.weight;
    const int samples = 1001;
    for (int i = 0; i < samples; ++i) {
      const double s = static_cast<double>(i) / (samples - 1);
      const double t = param.TimeAt(s);
      const int k = std::clamp(static_cast<int>(std::lround(t / dt)), 0, steps);
      SM_RETURN_IF_ERROR(ForwardKinematics(m, data, tr.q.row(k).transpose()));
      const double w = (i == 0 || i == samples - 1 ? 0.5 : 1.0) / (samples - 1);
      for (size_t p = 0; p < targets.size(); ++p) {
        geometric_mse += w * targets[p].weight *
                                (PointPosition(m, data, targets[p].point) - param.PositionAt(static_cast<int>(p), s)).squaredNorm();
      }
    }
    SolveMetrics& metrics = result.metrics;
    metrics.geometric_mse = geometric_mse / std::max(weight_sum, 1e-300);
    metrics.duration = metrics.sketch_duration = tr.t.back();
    // The certificate of the samples themselves (what `check` runs on the file).
    CertificateOptions certify;
    certify.torque = check_torque;
    const Certificate certificate = CertifySamples(m, tr, certify);
    metrics.ratios = certificate.limits.ratios;
    metrics.agreement = certificate.limits.agreement;
    metrics.torque_checked = certificate.limits.torque_checked;
    metrics.feasible = certificate.feasible();
    metrics.diagnostics.total_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    result.rate_hz = options.rate_hz;
    return result;
  });
}

}  // namespace sketchmimic
