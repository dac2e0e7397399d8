#include "timing/solvers/piecewise_rounds.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/text.hpp"
#include "optim/barrier_solver.hpp"

namespace sketchmimic {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The barrier problem for fixed weights on the current rows. Every feasible
// profile lies below the time-optimal one (the pointwise largest), so the box
// [0, y*] bounds the variables and rows that cannot bind anywhere in it are
// dropped: most of them.
BarrierProblem MakeBarrierProblem(const PiecewiseRows& rows, const SketchTiming& timing, const Eigen::VectorXd& fastest,
                                  const RoundSettings& settings, std::vector<BarrierRow>& binding) {
  const int k = rows.segments();
  const double t_ref = rows.t_ref();
  BarrierProblem bp;
  bp.k = k;
  bp.h = rows.ds();
  const double scale = 1.0 / (settings.gamma * t_ref + settings.beta * t_ref * t_ref);
  bp.beta = scale * settings.beta * t_ref * t_ref;
  bp.gamma = scale * settings.gamma * t_ref;
  bp.c = timing.normalized;
  bp.upper.resize(k - 1);
  for (int i = 0; i < k - 1; ++i) bp.upper[i] = std::min(rows.node_upper()[i + 1], fastest[i] * (1.0 + 1e-6) + 1e-12);
  binding.clear();
  binding.reserve(rows.rows().size());
  for (const BarrierRow& row : rows.rows()) {
    const double up_prev = row.prev >= 0 ? bp.upper[row.prev] : 0.0, up_next = row.next >= 0 ? bp.upper[row.next] : 0.0;
    const double hi = std::max(0.0, row.c_prev) * up_prev + std::max(0.0, row.c_next) * up_next;
    const double lo = std::min(0.0, row.c_prev) * up_prev + std::min(0.0, row.c_next) * up_next;
    if (hi > row.upper || lo < row.lower) binding.push_back(row);
  }
  bp.rows = &binding;
  return bp;
}

}  // namespace

Eigen::VectorXd SketchTimingGuess(const PiecewiseRows& rows, Reachability& reach, const SketchTiming& timing) {
  const int k = rows.segments();
  const double h = rows.ds(), t_ref = rows.t_ref();
  const Eigen::VectorXd fastest = reach.TimeOptimal();
  double tau_fastest = 0.0;
  for (int i = 1; i <= k; ++i) {
    const double a = i > 1 ? fastest[i - 2] : 0.0, b = i < k ? fastest[i - 1] : 0.0;
    tau_fastest += 2.0 * h / (std::sqrt(a) + std::sqrt(b));
  }
  Eigen::VectorXd guess(k - 1);
  for (int i = 1; i < k; ++i) {
    double sd = 1.0 / t_ref;
    if (!timing.initial_speed.empty()) sd = timing.initial_speed[i];
    double yi = sd * sd * t_ref * t_ref;
    if (!(yi > 0.0) || !std::isfinite(yi)) yi = 1.0;
    guess[i - 1] = yi;
  }
  // The sketch takes tau = 1 (t_ref units); a robot slower than that keeps the relative timing.
  if (std::isfinite(tau_fastest) && tau_fastest > 1.0) guess /= tau_fastest * tau_fastest;
  return reach.ForwardPass(guess);
}

Expected<TimingRound> SolveTimeOptimalRound(const PiecewiseRows& rows, Reachability& reach,
                                            const RoundSettings& settings, TimingWarmStart& warm,
                                            const ProgressCallback& progress, const StopToken& stop) {
  if (stop.stop_requested()) return Status(StatusCode::kCancelled, "solve cancelled");
  TimingRound round;
  round.y = reach.TimeOptimal();
  SM_RETURN_IF_ERROR(CheckMinimumDuration(round.y, rows.t_ref(), settings.max_duration));
  if (progress) progress(ProgressReport{SolveStage::kTiming, settings.round, 0.0, 0.0, {}});
  round.status = TimingStatus::kTimeOptimal;
  round.detail = StrFormat("reachability: %d nodes, %zu rows", rows.segments() - 1, rows.rows().size());
  warm.point.x = round.y.cwiseMax(0.0).cwiseSqrt();
  warm.point.z_lower.resize(0);
  warm.valid = true;
  warm.ipopt_temporal = false;
  return round;
}

Expected<TimingRound> SolveBarrierRound(const PiecewiseRows& rows, Reachability& reach, const SketchTiming& timing,
                                        const RoundSettings& settings, TimingWarmStart& warm,
                                        const ProgressCallback& progress, const StopToken& stop) {
  const int k = rows.segments();
  Eigen::VectorXd start_y =
      warm.valid ? Eigen::VectorXd(warm.point.x.head(k - 1).cwiseAbs2()) : SketchTimingGuess(rows, reach, timing);
  const Eigen::VectorXd fastest = reach.TimeOptimal();
  SM_RETURN_IF_ERROR(CheckMinimumDuration(fastest, rows.t_ref(), settings.max_duration));
  std::vector<BarrierRow> binding;
  const BarrierProblem bp = MakeBarrierProblem(rows, timing, fastest, settings, binding);
  start_y = start_y.cwiseMin(Eigen::Map<const Eigen::VectorXd>(bp.upper.data(), k - 1));
  BarrierOptions bo;
  const bool warm_duals = warm.valid && warm.barrier_z.size() > 0 && warm.barrier_rows == binding.size();
  bo.mu_initial = warm.valid ? 1e-6 : 1e-3;
  bo.objective_tolerance = settings.objective_tolerance;
  bo.max_iterations = std::min(bo.max_iterations, settings.max_iterations);
  // Start strictly inside: rows hold strictly at rest, so shrinking the
  // speeds towards 0 gets there; a warm start shrinks as little as it can.
  // Every node strictly positive but inside its box, however small the box is.
  Eigen::VectorXd y0 = start_y;
  for (int i = 0; i < k - 1; ++i) y0[i] = std::max(y0[i], 1e-6 * bp.upper[i]);
  double shrink = warm_duals ? 1e-6 : 0.02;
  BarrierResult br;
  for (int attempt = 0; attempt < 40; ++attempt) {
    br = SolveTemporalBarrier(bp, (1.0 - shrink) * y0, bo, progress, stop, warm_duals ? &warm.barrier_z : nullptr);
    if (br.started() || br.status == BarrierStatus::kCancelled) break;
    shrink = std::min(0.5, shrink * 10.0);  // start was not strictly feasible
  }
  warm.barrier_z = br.z;
  warm.barrier_rows = binding.size();
  if (br.status == BarrierStatus::kCancelled) return Status(StatusCode::kCancelled, "solve cancelled");
  if (!br.started() || !br.y.allFinite()) {
    warm.valid = false;
    return Status(StatusCode::kNotConverged, "time scaling failed (no strictly feasible start found)");
  }
  TimingRound round;
  round.y = br.y;
  round.iterations = br.iterations;
  round.status = br.status == BarrierStatus::kConverged ? TimingStatus::kConverged : TimingStatus::kNotConverged;
  round.detail = StrFormat("barrier: %d variables, %zu of %zu rows, %d iterations, %s", k - 1, binding.size(),
                           rows.rows().size(), br.iterations, BarrierStatusName(br.status));
  warm.point.x = br.y.cwiseMax(0.0).cwiseSqrt();
  warm.point.z_lower.resize(0);
  warm.valid = true;
  warm.ipopt_temporal = false;
  return round;
}

Expected<TimingRound> PiecewiseRounds::Solve(const RoundSettings& settings, const ProgressCallback& progress,
                                             const StopToken& stop) {
  const bool temporal = settings.beta > 0.0;
  if (!temporal && time_optimal_ == TimeOptimalSolver::kReachability) {
    return SolveTimeOptimalRound(rows_, reach_, settings, warm_, progress, stop);
  }
  if (temporal && temporal_ == TemporalSolver::kBarrier) {
    return SolveBarrierRound(rows_, reach_, timing_, settings, warm_, progress, stop);
  }
  return SolveIpoptRound(rows_, reach_, timing_, settings, warm_, progress, stop);
}

}  // namespace sketchmimic
