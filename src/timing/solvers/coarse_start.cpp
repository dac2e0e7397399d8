#include "timing/solvers/coarse_start.hpp"

#include <algorithm>
#include <utility>

#include "timing/scaling/smooth_profile.hpp"
#include "timing/solvers/smooth_rounds.hpp"

namespace sketchmimic {

int CoarserSegments(int segments) {
  // A factor that divides K nests the grids: the coarse profile is then one
  // of the fine grid's, resampled exactly.
  for (const int factor : {kCoarseFactor, 3, 5, 2}) {
    if (segments % factor == 0 && segments / factor >= kMinCoarseSegments) return segments / factor;
  }
  const int coarse = segments / kCoarseFactor;
  return coarse >= kMinCoarseSegments ? coarse : 0;
}

std::vector<double> ResampleNodes(const std::vector<double>& values, int segments) {
  const int k = static_cast<int>(values.size()) - 1;
  if (k < 1 || segments < 1) return {};
  std::vector<double> out(segments + 1);
  for (int i = 0; i <= segments; ++i) {
    const double u = static_cast<double>(i) * k / segments;
    const int j = std::min(k - 1, static_cast<int>(u));
    out[i] = values[j] + (u - j) * (values[j + 1] - values[j]);
  }
  return out;
}

Eigen::VectorXd ResampleProfile(const SmoothTerms& from, const Eigen::VectorXd& v, const SmoothTerms& to) {
  const SmoothProfile profile = from.Profile(v);
  const int kf = from.segments(), k = to.segments();
  const auto value_at = [&](double s) {
    const double u = std::clamp(s, 0.0, 1.0) * kf;
    const int segment = std::clamp(static_cast<int>(u) + 1, 1, kf);
    return profile.At(segment, std::clamp(u - (segment - 1), 0.0, 1.0));
  };
  const auto x_at = [&](double s) { return value_at(s).x; };
  // On segment m, x(middle) = c_m + x'' h^2 / 8 (smooth_profile.hpp): with
  // the coarse profile's x and x'' (= 2 sddd / sd) there, a fine segment
  // inside a coarse one gets the coarse quadratic itself.
  const double h = 1.0 / k;
  std::vector<double> coefficients(k);
  for (int m = 1; m <= k; ++m) {
    const ProfileValue p = value_at((m - 0.5) / k);
    const double ddx = p.sd > 0.0 ? 2.0 * p.sddd / p.sd : 0.0;
    coefficients[m - 1] = std::max(0.0, p.x - ddx * h * h / 8.0);
  }
  // The patches reach x_h = 3 c at their inner node.
  coefficients[0] = x_at(1.0 / k) / 3.0;
  coefficients[k - 1] = x_at(1.0 - 1.0 / k) / 3.0;
  return to.Free(SmoothProfile(std::move(coefficients)));
}

Expected<CoarseStart> SolveOnCoarserGrids(const FineProblem& fine, const SmoothTerms& fine_rows,
                                          const Eigen::VectorXd& node_guess, const RoundSettings& settings,
                                          const StopToken& stop) {
  const int k = fine_rows.segments(), kc = CoarserSegments(k);
  if (kc == 0) return NotFound("the grid has no coarser one");
  // The coarse problem: the same path, limits and time unit, and the
  // sketch's timing, the speed cap and the start guess at its own nodes.
  const std::vector<double> cap = fine.speed_cap.empty() ? std::vector<double>() : ResampleNodes(fine.speed_cap, kc);
  auto rows = SmoothTerms::Create(fine.model, *fine.path, kc, fine_rows.t_ref(), fine.torque, cap);
  if (!rows.ok()) return rows.status();
  SketchTiming timing;
  timing.duration = fine.timing->duration;
  if (fine.timing->normalized.size() == static_cast<size_t>(k + 1)) {
    timing.normalized = ResampleNodes(fine.timing->normalized, kc);
  }
  std::vector<double> guess(k + 1, 0.0);
  for (int i = 1; i < k && i - 1 < node_guess.size(); ++i) guess[i] = node_guess[i - 1];
  const std::vector<double> coarse_guess = ResampleNodes(guess, kc);
  const Eigen::VectorXd coarse_nodes =
      Eigen::Map<const Eigen::VectorXd>(coarse_guess.data() + 1, static_cast<Eigen::Index>(kc - 1));

  CoarseStart out;
  SmoothWarmStart warm;
  FineProblem coarse = fine;
  coarse.speed_cap = cap;
  coarse.timing = &timing;
  auto coarser = SolveOnCoarserGrids(coarse, *rows, coarse_nodes, settings, stop);
  if (coarser.ok()) {
    warm.valid = true;
    warm.v = coarser->v;
    out.iterations = coarser->iterations;
  } else if (coarser.status().code() != StatusCode::kNotFound) {
    return coarser.status();
  }
  const Eigen::VectorXd cold = warm.valid ? Eigen::VectorXd() : SmoothStartFromNodes(*rows, coarse_nodes);
  auto solved = SolveSmoothRound(*rows, timing, settings, cold, warm, {}, stop);
  if (!solved.ok()) return solved.status();
  out.v = ResampleProfile(*rows, solved->y, fine_rows);
  out.iterations += solved->iterations;
  return out;
}

}  // namespace sketchmimic
