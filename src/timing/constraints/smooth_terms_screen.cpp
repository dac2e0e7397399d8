// Screening of SmoothTerms: which of the terms far from binding an
// iterate comes near (timing/constraints/smooth_terms.hpp, ScreenTerms and Activate).
#include <algorithm>
#include <array>
#include <utility>
#include <cmath>
#include <limits>

#include "timing/constraints/smooth_terms.hpp"

namespace sketchmimic {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// (rho, 1 / sqrt(rho)) tried for a jerk term's reach (Look).
const std::array<std::pair<double, double>, 4> kReachRhos = {
    {{0.5, 1.4142135623730951}, {0.75, 1.1547005383792515}, {0.9, 1.0540925533894598}, {0.97, 1.0153461651336192}}};

}  // namespace

int SmoothTerms::ScreenTerms(const Eigen::VectorXd& v, bool& violated) {
  int added = 0;
  violated = Scan(v, kScreenUsage, true, &added) > 0;
  return added;
}

int SmoothTerms::Activate(const Eigen::VectorXd& v, double usage, int* added) {
  // What cannot reach kScreenUsage cannot reach a higher usage either.
  return Scan(v, usage, usage >= kScreenUsage, added);
}

// A term's value and use of its limit at v: the jerk ratio sqrt(y) L =
// -c sqrt(y) (c = offset + a.v without its root), or the share of the
// slack at rest taken; with `sides` 2, also those of the limit's other side
// (the next term: the same y, -a and no offset). And how far (summed
// parameter changes over its window, d >= |dv|_1) v can move before either
// side could reach kScreenUsage: an affine term changes by at most
// |a|_inf d; a jerk term c = offset + a.v + 1/sqrt(y) is convex (above its
// tangent), and with y kept above rho y0 (a move of at most
// (1 - rho) y0 / |y|_inf) its use stays below kScreenUsage while
// c0 - |grad|_inf d > (1 - kScreenUsage) / sqrt(rho y0); the best of a few
// rho is taken (rho = 1/2 alone left every term used more than 0.43 with
// no reach, to be looked at on every scan).
[[gnu::always_inline]] inline void SmoothTerms::Look(const Term& t, int sides, const Eigen::VectorXd& v,
                                                     double value[2], double use[2], double& reach) const {
  double c = t.offset, y = 0.0;
  for (int j = 0; j < t.window.count; ++j) {
    c += t.a[j] * v[t.window.first + j];
    y += t.y[j] * v[t.window.first + j];
  }
  if (!t.has_root) {
    value[0] = c;
    use[0] = t.offset > 0.0 ? 1.0 - c / t.offset : kInf;
    double a_inf = 0.0;
    for (int j = 0; j < t.window.count; ++j) a_inf = std::max(a_inf, std::abs(t.a[j]));
    reach = a_inf > 0.0 ? (value[0] - (1.0 - kScreenUsage) * t.offset) / a_inf : kInf;
    return;
  }
  if (!(y > 0.0)) {
    value[0] = value[1] = -kInf;
    use[0] = use[1] = kInf;
    reach = 0.0;
    return;
  }
  const double root = std::sqrt(y), inv_root = 1.0 / root;
  value[0] = c + inv_root;
  use[0] = -c * root;
  value[1] = -c + inv_root;  // sides == 2: offset 0, so the other side's linear part is -c
  use[1] = c * root;
  const double slope = -0.5 * inv_root * inv_root * inv_root;
  double y_inf = 0.0, g_inf = 0.0;
  for (int j = 0; j < t.window.count; ++j) {
    y_inf = std::max(y_inf, std::abs(t.y[j]));
    g_inf = std::max(g_inf, std::abs(t.a[j] + slope * t.y[j]));
    if (sides == 2) g_inf = std::max(g_inf, std::abs(-t.a[j] + slope * t.y[j]));
  }
  if (!(g_inf > 0.0)) {
    reach = 0.0;
    return;
  }
  const double by_y = y_inf > 0.0 ? y / y_inf : kInf;
  const double by_c = (sides == 2 ? std::min(value[0], value[1]) : value[0]) / g_inf;
  const double margin = (1.0 - kScreenUsage) * inv_root / g_inf;
  double best = 0.0;
  for (const auto& [rho, inv_sqrt_rho] : kReachRhos) {
    best = std::max(best, std::min((1.0 - rho) * by_y, by_c - margin * inv_sqrt_rho));
  }
  reach = best;
}

void SmoothTerms::BlockRecords() {
  // Records appended since the last scan form new blocks, looked at next time.
  size_t from = blocks_.empty() ? 0 : static_cast<size_t>(blocks_.back().end);
  while (from < inactive_.size()) {
    InactiveBlock b;
    b.begin = static_cast<int>(from);
    b.end = static_cast<int>(std::min(inactive_.size(), from + kBlockRecords));
    b.slack = -kInf;
    blocks_.push_back(b);
    from = static_cast<size_t>(b.end);
  }
}

void SmoothTerms::CompactRecords() {
  // Keeps each block's records together (their order, so activation order
  // stays the terms' order); blocks that lost records keep their bounds,
  // which still hold for the records left.
  size_t out = 0;
  for (InactiveBlock& b : blocks_) {
    const size_t begin = out;
    for (int r = b.begin; r < b.end; ++r) {
      if (inactive_[r].term >= 0) inactive_[out++] = inactive_[r];
    }
    b.begin = static_cast<int>(begin);
    b.end = static_cast<int>(out);
  }
  inactive_.resize(out);
  blocks_.erase(std::remove_if(blocks_.begin(), blocks_.end(), [](const InactiveBlock& b) { return b.begin == b.end; }),
                blocks_.end());
  dead_records_ = 0;
}

int SmoothTerms::Scan(const Eigen::VectorXd& v, double usage, bool screening, int* added) {
  const int n = static_cast<int>(v.size());
  if (last_screened_.size() == v.size()) {
    moved_ += (v - last_screened_).cwiseAbs();
  } else {
    moved_ = Eigen::VectorXd::Zero(v.size());
  }
  last_screened_ = v;
  moved_prefix_.resize(n + 1);
  moved_prefix_[0] = 0.0;
  for (int i = 0; i < n; ++i) moved_prefix_[i + 1] = moved_prefix_[i] + moved_[i];
  BlockRecords();
  int violated = 0;
  const size_t before = active_.size();
  for (InactiveBlock& b : blocks_) {
    // A block needs no look while the parameters its records touch have
    // moved, in sum, less than the least distance any of them had left:
    // each record's own window sum grew by no more than that.
    if (screening && moved_prefix_[b.hi] - moved_prefix_[b.lo] - b.moved_then < b.slack) continue;
    double slack = kInf;
    int lo = n, hi = 0;
    for (int r = b.begin; r < b.end; ++r) {
      Inactive& rec = inactive_[r];
      if (rec.term < 0) continue;
      ++records_visited_;
      const double moved = moved_prefix_[rec.first + rec.count] - moved_prefix_[rec.first];
      if (!screening || moved >= rec.recheck_at) {
        const Term& t = terms_[rec.term];
        double value[2], use[2], reach = 0.0;
        Look(t, rec.sides, v, value, use, reach);
        int left = rec.sides, keep = 0;
        for (int side = 0; side < rec.sides; ++side) {
          if (use[side] >= usage || !(value[side] > 0.0)) {
            // One side of a jerk limit: the other is far from binding where this
            // one is used (the Ipopt cross-check takes either as the limit's polynomial).
            ActivateTerm(rec.term + side);
            if (!(value[side] > 0.0)) ++violated;
            --left;
          } else {
            keep = side;
          }
        }
        if (left == 0) {
          rec.term = -1;
          ++dead_records_;
          continue;
        }
        if (left < rec.sides) {  // one side of a pair joined: the record keeps the other, looked at next scan
          rec.term += keep;
          rec.sides = 1;
          reach = 0.0;
        }
        rec.recheck_at = reach > 0.0 ? moved + reach : 0.0;
      }
      slack = std::min(slack, rec.recheck_at - moved);
      lo = std::min(lo, static_cast<int>(rec.first));
      hi = std::max(hi, rec.first + rec.count);
    }
    b.lo = std::min(lo, hi);
    b.hi = hi;
    b.moved_then = moved_prefix_[b.hi] - moved_prefix_[b.lo];
    b.slack = slack;
  }
  if (4 * dead_records_ > inactive_.size()) CompactRecords();
  if (added) *added = static_cast<int>(active_.size() - before);
  return violated;
}

}  // namespace sketchmimic
