#include "robot/reach_shell.hpp"

#include <algorithm>
#include <cmath>
#include <random>

namespace sketchmimic {

int ReachShell::Bin(const Eigen::Vector3d& u, int* a, int* h) const {
  const double azimuth = std::atan2(u.y(), u.x());  // [-pi, pi]
  *a = std::clamp(static_cast<int>((azimuth + M_PI) / (2.0 * M_PI) * kAzimuth), 0, kAzimuth - 1);
  *h = std::clamp(static_cast<int>((std::clamp(u.z(), -1.0, 1.0) + 1.0) * 0.5 * kHeight), 0, kHeight - 1);
  return *h * kAzimuth + *a;
}

ReachShell ReachShell::Sample(const RobotModel& model, const RobotPoint& point, int samples, uint32_t seed) {
  ReachShell shell;
  RobotData data(model);
  const Eigen::VectorXd neutral = model.NeutralConfiguration();
  // The centre: the joint nearest the base that moves the point, at rest.
  PoseBodies(model, data, neutral);
  int body = model.links()[point.link].body;
  while (body > 0 && model.bodies()[body].parent > 0) body = model.bodies()[body].parent;
  shell.centre_ = body > 0 ? data.world_from_body[body].translation : PointPosition(model, data, point);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int k = 0; k < samples; ++k) {
    Eigen::VectorXd q = SampleConfiguration(model, rng);
    // Extremes (an arm stretched out, a joint at its stop) have no volume in
    // joint space: a share of the joints is put at 0 or at a limit.
    for (int j = 0; j < model.nq(); ++j) {
      const double r = unit(rng);
      if (r > 0.3) continue;
      const DofLimits& l = model.limits()[j];
      const double lo = std::isfinite(l.lower) ? l.lower : -M_PI, hi = std::isfinite(l.upper) ? l.upper : M_PI;
      q[j] = r < 0.15 ? std::clamp(0.0, lo, hi) : (r < 0.225 ? lo : hi);
    }
    PoseBodies(model, data, q);
    const Eigen::Vector3d d = PointPosition(model, data, point) - shell.centre_;
    const double radius = d.norm();
    if (radius < 1e-9) continue;
    int a, h;
    double& bin = shell.radius_[shell.Bin(d / radius, &a, &h)];
    bin = std::max(bin, radius);
    shell.max_radius_ = std::max(shell.max_radius_, radius);
  }
  return shell;
}

double ReachShell::RadiusAlong(const Eigen::Vector3d& direction) const {
  const double norm = direction.norm();
  if (norm < 1e-12) return max_radius_;
  int a, h;
  (void)Bin(direction / norm, &a, &h);
  double r = 0.0;
  for (int dh = -1; dh <= 1; ++dh) {
    const int hh = h + dh;
    if (hh < 0 || hh >= kHeight) continue;
    for (int da = -1; da <= 1; ++da) r = std::max(r, radius_[hh * kAzimuth + (a + da + kAzimuth) % kAzimuth]);
  }
  return r;
}

bool ReachShell::Contains(const Eigen::Vector3d& p, double tolerance) const {
  const Eigen::Vector3d d = p - centre_;
  return d.norm() <= RadiusAlong(d) + tolerance;
}

std::vector<Eigen::Vector3d> ReachShell::PlaneCut(const Eigen::Vector3d& plane_point, const Eigen::Vector3d& normal,
                                                  int n) const {
  std::vector<Eigen::Vector3d> loop;
  const Eigen::Vector3d nz = normal.normalized();
  const Eigen::Vector3d c = centre_ - nz * nz.dot(centre_ - plane_point);  // the centre's projection
  const Eigen::Vector3d e1 = nz.unitOrthogonal(), e2 = nz.cross(e1);
  const double reach = 1.05 * max_radius_, step = max_radius_ / 200.0;
  if (!(step > 0.0)) return loop;
  for (int k = 0; k < n; ++k) {
    const double theta = 2.0 * M_PI * k / n;
    const Eigen::Vector3d u = std::cos(theta) * e1 + std::sin(theta) * e2;
    // Inwards from beyond the shell to its first point inside.
    for (double r = reach; r >= 0.0; r -= step) {
      if (Contains(c + r * u, 0.0)) {
        loop.push_back(c + r * u);
        break;
      }
    }
  }
  return loop;
}

}  // namespace sketchmimic
