#include "reference/toppra_reference.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "robot/dynamics.hpp"

namespace sketchmimic::testing {

namespace {

// Half-plane a x + b u <= c.
struct HalfPlane {
  double a, b, c;
};

// max of (cx x + cu u) over the polygon, by enumerating vertices.
std::optional<double> Lp2(const std::vector<HalfPlane>& hp, double cx, double cu) {
  std::optional<double> best;
  const auto feasible = [&hp](double x, double u) {
    for (const HalfPlane& h : hp) {
      if (h.a * x + h.b * u > h.c + 1e-9 * (1.0 + std::abs(h.c))) return false;
    }
    return true;
  };
  for (size_t i = 0; i < hp.size(); ++i) {
    for (size_t j = i + 1; j < hp.size(); ++j) {
      const double det = hp[i].a * hp[j].b - hp[i].b * hp[j].a;
      if (std::abs(det) < 1e-14) continue;
      const double x = (hp[i].c * hp[j].b - hp[i].b * hp[j].c) / det;
      const double u = (hp[i].a * hp[j].c - hp[i].c * hp[j].a) / det;
      if (!feasible(x, u)) continue;
      const double v = cx * x + cu * u;
      if (!best || v > *best) best = v;
    }
  }
  return best;
}

}  // namespace

ToppraResult ToppraTimeOptimal(const RobotModel& model, const JointPath& path, int n, bool torque) {
  const int nq = model.nq();
  const double ds = 1.0 / n;
  RobotData data(model);
  // Stage constraints in (x, u) at each grid point.
  std::vector<std::vector<HalfPlane>> stage(n + 1);
  for (int i = 0; i <= n; ++i) {
    Eigen::VectorXd q, dq, ddq, a(nq), b(nq), c(nq);
    path.Evaluate(i * ds, &q, &dq, &ddq);
    if (torque) (void)PathDynamics(model, data, q, dq, ddq, a, b, c);
    auto& hp = stage[i];
    hp.push_back({-1.0, 0.0, 0.0});  // x >= 0
    for (int j = 0; j < nq; ++j) {
      const DofLimits& l = model.limits()[j];
      if (std::abs(dq[j]) > 1e-12) hp.push_back({dq[j] * dq[j], 0.0, l.velocity * l.velocity});
      hp.push_back({ddq[j], dq[j], l.acceleration});
      hp.push_back({-ddq[j], -dq[j], l.acceleration});
      if (torque) {
        hp.push_back({b[j], a[j], l.effort - c[j]});
        hp.push_back({-b[j], -a[j], l.effort + c[j]});
      }
    }
    hp.push_back({1.0, 0.0, 1e12});  // keep the polygon bounded
    hp.push_back({0.0, 1.0, 1e12});
    hp.push_back({0.0, -1.0, 1e12});
  }
  // Backward pass: controllable sets K_i = [0, kmax_i].
  std::vector<double> kmax(n + 1, 0.0);
  ToppraResult result;
  for (int i = n - 1; i >= 0; --i) {
    std::vector<HalfPlane> hp = stage[i];
    hp.push_back({1.0, 2.0 * ds, kmax[i + 1]});   // x + 2 ds u <= kmax_{i+1}
    hp.push_back({-1.0, -2.0 * ds, 0.0});         // x + 2 ds u >= 0
    const auto best = Lp2(hp, 1.0, 0.0);
    if (!best) return result;
    kmax[i] = std::max(0.0, *best);
  }
  // Forward pass: greedy largest reachable x within the controllable sets.
  result.x.assign(n + 1, 0.0);
  for (int i = 0; i < n; ++i) {
    std::vector<HalfPlane> hp = stage[i];
    hp.push_back({1.0, 0.0, result.x[i]});
    hp.push_back({-1.0, 0.0, -result.x[i]});
    hp.push_back({1.0, 2.0 * ds, kmax[i + 1]});
    hp.push_back({-1.0, -2.0 * ds, 0.0});
    const auto u = Lp2(hp, 0.0, 1.0);
    if (!u) return result;
    result.x[i + 1] = std::max(0.0, result.x[i] + 2.0 * ds * *u);
  }
  result.x[n] = 0.0;
  for (int i = 0; i < n; ++i) {
    const double sum = std::sqrt(result.x[i]) + std::sqrt(result.x[i + 1]);
    if (!(sum > 0.0)) return result;
    result.duration += 2.0 * ds / sum;
  }
  result.feasible = true;
  return result;
}

}  // namespace sketchmimic::testing
