#include "collision/proxy.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <utility>

namespace sketchmimic {
namespace {

using Kind = CollisionShape::Kind;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Slabs along an axis of length `length` and width `width`: thin enough that
// a sphere round each slab overshoots the cross-section by little.
int SlabCount(double length, double width, int max_spheres) {
  if (!(length > 0.0)) return 1;
  const double n = std::ceil(1.5 * length / std::max(width, 1e-6));
  return static_cast<int>(std::clamp(n, 1.0, static_cast<double>(std::max(1, max_spheres))));
}

// A sphere round `points` (centre: the middle of their bounding box).
ProxySphere Round(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d lo = points.front(), hi = points.front();
  for (const Eigen::Vector3d& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  ProxySphere s;
  s.center = 0.5 * (lo + hi);
  for (const Eigen::Vector3d& p : points) s.radius = std::max(s.radius, (p - s.center).norm());
  s.radius += 1e-9 * (1.0 + s.radius);  // rounding: the sphere holds its points
  return s;
}

std::vector<ProxySphere> SlabSpheres(const std::vector<Eigen::Vector3d>& vertices,
                                     const std::vector<std::pair<int, int>>& edges, const std::vector<double>& u,
                                     double lo, double length, int n);

// The farthest any of `directions` points on each sphere lies outside the
// shape, by `outside` (a signed distance or a lower bound on it).
double Reach(const std::vector<ProxySphere>& spheres, const std::function<double(const Eigen::Vector3d&)>& outside,
             int directions) {
  double worst = 0.0;
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (const ProxySphere& sphere : spheres) {
    for (int k = 0; k < directions; ++k) {  // a Fibonacci sphere of directions
      const double z = 1.0 - (2.0 * k + 1.0) / directions, r = std::sqrt(1.0 - z * z);
      const Eigen::Vector3d u(r * std::cos(golden * k), r * std::sin(golden * k), z);
      worst = std::max(worst, outside(sphere.center + sphere.radius * u));
    }
  }
  return worst;
}

// Spheres for a convex polytope given by its vertices and edges: slabs across
// the longest principal axis; a slab of a convex polytope is the convex hull
// of the vertices inside it and the edges' crossings of its two planes, so a
// sphere round those holds it.
std::vector<ProxySphere> PolytopeSpheres(const std::vector<Eigen::Vector3d>& vertices,
                                         const std::vector<std::pair<int, int>>& edges, int max_spheres,
                                         const std::function<double(const Eigen::Vector3d&)>& outside) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& v : vertices) mean += v;
  mean /= static_cast<double>(vertices.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& v : vertices) covariance += (v - mean) * (v - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
  const Eigen::Matrix3d axes = eigen.eigenvectors();  // ascending: column 2 is the longest
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(kInf), hi = -lo;
  for (const Eigen::Vector3d& v : vertices) {
    const Eigen::Vector3d u = axes.transpose() * v;
    lo = lo.cwiseMin(u);
    hi = hi.cwiseMax(u);
  }
  const Eigen::Vector3d extent = hi - lo;
  const Eigen::Vector3d axis = axes.col(2);
  std::vector<double> u(vertices.size());
  for (size_t i = 0; i < vertices.size(); ++i) u[i] = axis.dot(vertices[i]);
  // The fewest slabs whose spheres reach within 15 % of the least any count
  // reaches beyond the shape (a cube is best held by one sphere, a bar by
  // several): measured on 48 directions per sphere, outside distances by
  // `outside` (the face planes' bound for a hull).
  std::vector<std::vector<ProxySphere>> candidates;
  std::vector<double> reach;
  for (int n = 1; n <= std::max(1, max_spheres); ++n) {
    candidates.push_back(SlabSpheres(vertices, edges, u, lo[2], extent[2], n));
    reach.push_back(Reach(candidates.back(), outside, 48));
  }
  const double least = *std::min_element(reach.begin(), reach.end());
  for (size_t n = 0; n < candidates.size(); ++n) {
    if (reach[n] <= 1.15 * least + 1e-6) return candidates[n];
  }
  return candidates.back();
}

std::vector<ProxySphere> SlabSpheres(const std::vector<Eigen::Vector3d>& vertices,
                                     const std::vector<std::pair<int, int>>& edges, const std::vector<double>& u,
                                     double lo, double length, int n) {
  std::vector<ProxySphere> out;
  std::vector<Eigen::Vector3d> points;
  for (int k = 0; k < n; ++k) {
    const double u0 = k == 0 ? -kInf : lo + length * k / n;
    const double u1 = k == n - 1 ? kInf : lo + length * (k + 1) / n;
    points.clear();
    for (size_t i = 0; i < vertices.size(); ++i) {
      if (u[i] >= u0 && u[i] <= u1) points.push_back(vertices[i]);
    }
    for (const auto& [a, b] : edges) {
      for (const double cut : {u0, u1}) {
        if (!std::isfinite(cut) || (u[a] - cut) * (u[b] - cut) >= 0.0) continue;
        const double t = (cut - u[a]) / (u[b] - u[a]);
        points.push_back(vertices[a] + t * (vertices[b] - vertices[a]));
      }
    }
    if (!points.empty()) out.push_back(Round(points));
  }
  return out;
}

// Spheres centred on the z axis from z0 to z1 (count of them, both ends
// included when `ends`), each holding a disc of radius r over its share.
std::vector<ProxySphere> AxisSpheres(double z0, double z1, double r, int count, bool ends) {
  std::vector<ProxySphere> out;
  if (ends) {  // capsule: balls of radius r on the segment; spacing h needs sqrt(r^2 + h^2/4)
    const double h = count > 1 ? (z1 - z0) / (count - 1) : 0.0;
    for (int k = 0; k < count; ++k) {
      out.push_back({Eigen::Vector3d(0, 0, count > 1 ? z0 + h * k : 0.5 * (z0 + z1)), std::hypot(r, 0.5 * h)});
    }
  } else {  // cylinder: slabs of height h, each a disc of radius r times h
    const double h = (z1 - z0) / count;
    for (int k = 0; k < count; ++k) out.push_back({Eigen::Vector3d(0, 0, z0 + h * (k + 0.5)), std::hypot(r, 0.5 * h)});
  }
  for (ProxySphere& s : out) s.radius += 1e-9 * (1.0 + s.radius);
  return out;
}

// One plane per face, through the hull's outermost vertex along the face's
// normal: every vertex is on its inner side whatever the normal's rounding (a
// sliver face of a merged hull can tilt far), so the planes' largest distance
// never exceeds the true one.
std::vector<Eigen::Vector4d> FacePlanes(const CollisionShape& shape) {
  std::vector<Eigen::Vector4d> planes;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& v : shape.vertices) centroid += v;
  centroid /= static_cast<double>(std::max<size_t>(1, shape.vertices.size()));
  for (size_t f = 0; f < shape.faces.size();) {
    const int count = shape.faces[f];
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // Newell's method
    for (int i = 0; i < count; ++i) {
      const Eigen::Vector3d& a = shape.vertices[shape.faces[f + 1 + i]];
      const Eigen::Vector3d& b = shape.vertices[shape.faces[f + 1 + (i + 1) % count]];
      normal += (a - b).cross(a + b);
    }
    f += 1 + count;
    if (!(normal.norm() > 0.0)) continue;
    normal.normalize();
    if (normal.dot(shape.vertices[shape.faces[f - count]] - centroid) < 0.0) normal = -normal;  // outward
    double d = -kInf;
    for (const Eigen::Vector3d& v : shape.vertices) d = std::max(d, normal.dot(v));
    planes.emplace_back(normal.x(), normal.y(), normal.z(), d);
  }
  return planes;
}

// Distance from p to the segment a-b.
double SegmentDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

// Exact distance from an outside point to a convex hull: the nearest of its
// faces (polygons).
double ConvexDistance(const CollisionShape& shape, const Eigen::Vector3d& p) {
  double best = kInf;
  for (size_t f = 0; f < shape.faces.size();) {
    const int count = shape.faces[f];
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();
    for (int i = 0; i < count; ++i) {
      const Eigen::Vector3d& a = shape.vertices[shape.faces[f + 1 + i]];
      const Eigen::Vector3d& b = shape.vertices[shape.faces[f + 1 + (i + 1) % count]];
      normal += (a - b).cross(a + b);
    }
    if (normal.norm() > 0.0) {
      normal.normalize();
      const Eigen::Vector3d& v0 = shape.vertices[shape.faces[f + 1]];
      const Eigen::Vector3d projected = p - normal.dot(p - v0) * normal;
      bool inside = true;
      int sign = 0;
      for (int i = 0; i < count && inside; ++i) {
        const Eigen::Vector3d& a = shape.vertices[shape.faces[f + 1 + i]];
        const Eigen::Vector3d& b = shape.vertices[shape.faces[f + 1 + (i + 1) % count]];
        const double side = normal.dot((b - a).cross(projected - a));
        const int s = side > 0 ? 1 : (side < 0 ? -1 : 0);
        if (s != 0 && sign != 0 && s != sign) inside = false;
        if (s != 0) sign = s;
      }
      if (inside) best = std::min(best, std::abs(normal.dot(p - v0)));
      for (int i = 0; i < count; ++i) {
        best = std::min(best, SegmentDistance(p, shape.vertices[shape.faces[f + 1 + i]],
                                              shape.vertices[shape.faces[f + 1 + (i + 1) % count]]));
      }
    }
    f += 1 + count;
  }
  return best;
}

}  // namespace

ShapeProxy MakeShapeProxy(const CollisionShape& shape, int max_spheres) {
  max_spheres = std::max(1, max_spheres);
  ShapeProxy proxy;
  switch (shape.kind) {
    case Kind::kPlane:
      break;
    case Kind::kSphere:
      proxy.spheres.push_back({Eigen::Vector3d::Zero(), shape.radius});
      break;
    case Kind::kCapsule:
      proxy.spheres = AxisSpheres(-0.5 * shape.length, 0.5 * shape.length, shape.radius,
                                  shape.length > 0.0 ? SlabCount(shape.length, 2.0 * shape.radius, max_spheres - 1) + 1 : 1,
                                  /*ends=*/true);
      break;
    case Kind::kCylinder:
      proxy.spheres = AxisSpheres(-0.5 * shape.length, 0.5 * shape.length, shape.radius,
                                  SlabCount(shape.length, 2.0 * shape.radius, max_spheres), /*ends=*/false);
      break;
    case Kind::kBox: {
      std::vector<Eigen::Vector3d> corners;
      for (int c = 0; c < 8; ++c) {
        corners.push_back(0.5 * Eigen::Vector3d((c & 1) ? shape.box_size.x() : -shape.box_size.x(),
                                                (c & 2) ? shape.box_size.y() : -shape.box_size.y(),
                                                (c & 4) ? shape.box_size.z() : -shape.box_size.z()));
      }
      std::vector<std::pair<int, int>> edges;
      for (int a = 0; a < 8; ++a) {
        for (int bit : {1, 2, 4}) {
          if (!(a & bit)) edges.emplace_back(a, a | bit);
        }
      }
      proxy.spheres = PolytopeSpheres(corners, edges, max_spheres,
                                      [&](const Eigen::Vector3d& p) { return PointLowerBound(shape, proxy, p); });
      break;
    }
    case Kind::kConvex: {
      if (shape.vertices.empty()) break;
      std::vector<std::pair<int, int>> edges;
      for (size_t f = 0; f < shape.faces.size();) {
        const int count = shape.faces[f];
        for (int i = 0; i < count; ++i) {
          const int a = shape.faces[f + 1 + i], b = shape.faces[f + 1 + (i + 1) % count];
          if (a < b) edges.emplace_back(a, b);  // each edge once (its two faces list it both ways)
        }
        f += 1 + count;
      }
      if (edges.empty()) {  // no faces given: every pair of vertices is inside the hull
        for (int a = 0; a < static_cast<int>(shape.vertices.size()); ++a) {
          for (int b = a + 1; b < static_cast<int>(shape.vertices.size()); ++b) edges.emplace_back(a, b);
        }
      }
      proxy.planes = FacePlanes(shape);
      proxy.spheres = PolytopeSpheres(shape.vertices, edges, max_spheres,
                                      [&](const Eigen::Vector3d& p) { return PointLowerBound(shape, proxy, p); });
      break;
    }
  }
  return proxy;
}

double PointLowerBound(const CollisionShape& shape, const ShapeProxy& proxy, const Eigen::Vector3d& p) {
  switch (shape.kind) {
    case Kind::kPlane:
      return -kInf;
    case Kind::kSphere:
      return p.norm() - shape.radius;
    case Kind::kCapsule: {
      const double z = std::clamp(p.z(), -0.5 * shape.length, 0.5 * shape.length);
      return (p - Eigen::Vector3d(0, 0, z)).norm() - shape.radius;
    }
    case Kind::kCylinder: {
      const double dr = std::hypot(p.x(), p.y()) - shape.radius, dz = std::abs(p.z()) - 0.5 * shape.length;
      return dr <= 0.0 && dz <= 0.0 ? std::max(dr, dz) : std::hypot(std::max(dr, 0.0), std::max(dz, 0.0));
    }
    case Kind::kBox: {
      const Eigen::Vector3d d = p.cwiseAbs() - 0.5 * shape.box_size;
      const double inside = d.maxCoeff();
      return inside <= 0.0 ? inside : d.cwiseMax(0.0).norm();
    }
    case Kind::kConvex: {
      if (proxy.planes.empty()) break;
      double bound = -kInf;
      for (const Eigen::Vector4d& plane : proxy.planes) bound = std::max(bound, plane.head<3>().dot(p) - plane[3]);
      return bound;
    }
  }
  return -kInf;
}

double ProxyOvershoot(const CollisionShape& shape, const ShapeProxy& proxy, int directions) {
  return Reach(proxy.spheres,
               [&](const Eigen::Vector3d& p) {
                 const double d = PointLowerBound(shape, proxy, p);
                 return shape.kind == Kind::kConvex && d > 0.0 ? ConvexDistance(shape, p) : d;
               },
               directions);
}

}  // namespace sketchmimic
