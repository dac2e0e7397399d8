#include "timing/solvers/reachability.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "timing/scaling/time_scaling.hpp"

namespace sketchmimic {

void Reachability::IndexRows() {
  const std::vector<BarrierRow>& rows = rows_->rows();
  if (rows_indexed_ == rows.size() && !segment_rows_.empty()) return;
  segment_rows_.assign(rows_->segments() + 1, {});
  for (int r = 0; r < static_cast<int>(rows.size()); ++r) {
    // A row couples y_prev (node i - 1) and y_next (node i) of segment i.
    const BarrierRow& row = rows[r];
    const int segment = row.next >= 0 ? row.next + 1 : (row.prev >= 0 ? row.prev + 2 : -1);
    if (segment >= 1) segment_rows_[segment].push_back(r);
  }
  rows_indexed_ = rows.size();
}

// Interval of y at node i (segment i's far end) given y_prev at node i - 1,
// from segment i's rows and the box [0, cap]; empty if lo > hi.
std::pair<double, double> Reachability::NextInterval(int segment, double y_prev, double cap) const {
  const std::vector<BarrierRow>& rows = rows_->rows();
  double lo = 0.0, hi = cap;
  for (int r : segment_rows_[segment]) {
    const BarrierRow& row = rows[r];
    const double base = row.prev >= 0 ? row.c_prev * y_prev : 0.0;
    if (row.next < 0 || row.c_next == 0.0) {
      if (base < row.lower - 1e-12 || base > row.upper + 1e-12) return {1.0, 0.0};
      continue;
    }
    double a = (row.lower - base) / row.c_next, b = (row.upper - base) / row.c_next;
    if (row.c_next < 0.0) std::swap(a, b);
    lo = std::max(lo, a);
    hi = std::min(hi, b);
  }
  return {lo, hi};
}

// The largest y_prev from which segment `segment` leaves some y_next in
// [0, cap], from hi (where it leaves none). The interval's ends are a convex
// (lo) and a concave (hi) piecewise-linear function of y_prev, so g = lo - hi
// is convex, and a Newton step on the binding pair of lines never passes the
// answer; on a piecewise-linear g it lands on it in a few steps (TX90L rows:
// the 60 bisections this replaces were a quarter of `retime --no-jerk`).
// Rows on y_prev alone (no y_next) clip it to their end. Returns NaN where
// this does not reach a y the bisection's test accepts (the caller bisects).
double Reachability::LargestFeasible(int segment, double cap, double hi) const {
  const std::vector<BarrierRow>& rows = rows_->rows();
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  double y = hi;
  for (int it = 0; it < 64; ++it) {
    double lo = 0.0, lo_slope = 0.0, up = cap, up_slope = 0.0, clip = std::numeric_limits<double>::infinity();
    for (int r : segment_rows_[segment]) {
      const BarrierRow& row = rows[r];
      const double cp = row.prev >= 0 ? row.c_prev : 0.0, base = cp * y;
      if (row.next < 0 || row.c_next == 0.0) {
        if (base >= row.lower - 1e-12 && base <= row.upper + 1e-12) continue;
        if (cp > 0.0 && base > row.upper + 1e-12) {
          clip = std::min(clip, row.upper / cp);
        } else if (cp < 0.0 && base < row.lower - 1e-12) {
          clip = std::min(clip, row.lower / cp);
        } else {
          return kNaN;  // broken at every smaller y_prev too
        }
        continue;
      }
      double a = (row.lower - base) / row.c_next, b = (row.upper - base) / row.c_next;
      if (row.c_next < 0.0) std::swap(a, b);
      const double slope = -cp / row.c_next;
      if (a > lo) {
        lo = a;
        lo_slope = slope;
      }
      if (b < up) {
        up = b;
        up_slope = slope;
      }
    }
    double next = y;
    if (std::isfinite(clip)) {
      next = clip;
    } else if (lo <= up + 1e-12 * std::max(1.0, up)) {
      return y;
    } else if (lo_slope - up_slope > 0.0) {
      next = y - (lo - up) / (lo_slope - up_slope);
    }
    if (!(next < y) || !(next >= 0.0)) return kNaN;
    y = next;
  }
  return kNaN;
}

// Backward pass: controllable[i] = max y_i such that some y_{i+1} in
// [0, controllable[i+1]] satisfies segment i+1 (a convex condition in y_i,
// true at y_i = 0: LargestFeasible finds its end, bisection where it cannot).
void Reachability::ComputeControllable() {
  IndexRows();
  // The rows only grow: the sets of the same rows are the ones computed
  // last (SketchTimingGuess, the jerk-free optimum and the re-tunes'
  // passes would each run the bisections again).
  if (controllable_valid_ && controllable_rows_ == rows_->rows().size()) return;
  controllable_valid_ = true;
  controllable_rows_ = rows_->rows().size();
  const int k = rows_->segments();
  controllable_.assign(k + 1, 0.0);
  for (int i = k - 1; i >= 1; --i) {
    const double next_cap = i + 1 == k ? 0.0 : controllable_[i + 1];
    const auto feasible = [&](double y) {
      const auto [lo, hi] = NextInterval(i + 1, y, next_cap);
      return lo <= hi + 1e-12 * std::max(1.0, hi);
    };
    double hi = rows_->node_upper()[i];
    if (!std::isfinite(hi)) {
      hi = 1.0;
      while (feasible(hi) && hi < 1e12) hi *= 4.0;
    }
    if (feasible(hi)) {
      controllable_[i] = hi;
      continue;
    }
    const double newton = LargestFeasible(i + 1, next_cap, hi);
    if (std::isfinite(newton)) {
      controllable_[i] = newton;
      continue;
    }
    double lo = 0.0;
    for (int it = 0; it < 60 && hi - lo > 1e-13 * hi; ++it) {
      const double mid = 0.5 * (lo + hi);
      (feasible(mid) ? lo : hi) = mid;
    }
    controllable_[i] = lo;
  }
}

Eigen::VectorXd Reachability::ForwardPass(const Eigen::VectorXd& guess) {
  ComputeControllable();
  const int k = rows_->segments();
  Eigen::VectorXd y(k - 1);
  double prev = 0.0;
  for (int i = 1; i < k; ++i) {
    auto [lo, hi] = NextInterval(i, prev, controllable_[i]);
    if (lo > hi) lo = hi;  // numerical slack; hi is the safe side
    const double v = std::clamp(guess[i - 1], std::max(lo, 0.0), std::max(hi, 0.0));
    y[i - 1] = v;
    prev = v;
  }
  return y;
}

Eigen::VectorXd Reachability::TimeOptimal() {
  return ForwardPass(Eigen::VectorXd::Constant(rows_->segments() - 1, std::numeric_limits<double>::infinity()));
}

Status CheckMinimumDuration(const Eigen::VectorXd& y, double t_ref, double max_duration) {
  const int k = static_cast<int>(y.size()) + 1;
  const TimeScaling scaling = ScalingFromScaledSpeeds(y, t_ref);
  const double fastest = scaling.duration();
  if (std::isfinite(fastest) && fastest <= max_duration) return Status::Ok();
  char buffer[240];
  if (!std::isfinite(fastest)) {
    // Two neighbouring nodes where not even the slowest motion is allowed.
    const std::vector<double>& x = scaling.x();
    int stuck = 1;
    while (stuck < k - 1 && !(x[stuck] <= 0.0 && x[stuck + 1] <= 0.0)) ++stuck;
    std::snprintf(buffer, sizeof(buffer),
                  "no feasible timing exists for this path: near s = %.3f the limits allow no motion at all "
                  "(typically a joint whose torque limit cannot hold the arm there against gravity)",
                  static_cast<double>(stuck) / k);
    return Status(StatusCode::kInfeasible, buffer);
  }
  std::snprintf(buffer, sizeof(buffer),
                "the limits are too tight for this path: even the fastest feasible timing takes %.4g s (%.3g h), "
                "more than the %.4g s allowed (the max duration setting)",
                fastest, fastest / 3600.0, max_duration);
  // Where the time goes: one place that takes most of it is a crawl (a
  // pose the limits barely allow at all), not limits small everywhere.
  const std::vector<double>& t = scaling.node_times();
  int slowest = 0;
  for (int m = 1; m + 1 < static_cast<int>(t.size()); ++m) {
    if (t[m + 1] - t[m] > t[slowest + 1] - t[slowest]) slowest = m;
  }
  const double share = t.size() >= 2 ? (t[slowest + 1] - t[slowest]) / fastest : 0.0;
  std::string where;
  if (share > 0.5) {
    char more[300];
    const double s = (slowest + 0.5) / static_cast<double>(t.size() - 1);
    const char* place = s > 0.98 ? "at the path's end" : s < 0.02 ? "at the path's start" : "along the path";
    std::snprintf(more, sizeof(more),
                  "; %.0f %% of it %s (s = %.3f), where the limits allow almost no motion (typically a joint whose "
                  "torque limit barely holds the arm there against gravity)",
                  100.0 * share, place, s);
    where = more;
  }
  return Status(StatusCode::kInfeasible, buffer + where);
}

}  // namespace sketchmimic
