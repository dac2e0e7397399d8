#include "collision/gjk.hpp"

#include <algorithm>
#include <cmath>

namespace sketchmimic {
namespace {

using Kind = CollisionShape::Kind;
using Vec = Eigen::Vector3d;

// One vertex of the simplex: a point of the Minkowski difference A - B and
// the points of A and B it came from.
struct Vertex {
  Vec w, a, b;
};

struct Simplex {
  Vertex v[4];
  double weight[4] = {0, 0, 0, 0};  // barycentric weights of the closest point
  int size = 0;

  // Keeps the vertices with a weight (in order) and returns the closest point.
  Vec Reduce() {
    int kept = 0;
    Vec point = Vec::Zero();
    for (int i = 0; i < size; ++i) {
      if (weight[i] <= 0.0) continue;
      v[kept] = v[i];
      weight[kept] = weight[i];
      point += weight[kept] * v[kept].w;
      ++kept;
    }
    size = kept;
    return point;
  }
};

void Segment(Simplex& s) {
  const Vec& a = s.v[0].w;
  const Vec ab = s.v[1].w - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp(-a.dot(ab) / len2, 0.0, 1.0) : 0.0;
  s.weight[0] = 1.0 - t;
  s.weight[1] = t;
}

// Ericson's ClosestPtPointTriangle for the origin: weights of a, b, c.
void Triangle(const Vec& a, const Vec& b, const Vec& c, double* weight) {
  const Vec ab = b - a, ac = c - a;
  const double d1 = -ab.dot(a), d2 = -ac.dot(a);
  weight[0] = weight[1] = weight[2] = 0.0;
  if (d1 <= 0.0 && d2 <= 0.0) {
    weight[0] = 1.0;
    return;
  }
  const double d3 = -ab.dot(b), d4 = -ac.dot(b);
  if (d3 >= 0.0 && d4 <= d3) {
    weight[1] = 1.0;
    return;
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double t = d1 / (d1 - d3);
    weight[0] = 1.0 - t;
    weight[1] = t;
    return;
  }
  const double d5 = -ab.dot(c), d6 = -ac.dot(c);
  if (d6 >= 0.0 && d5 <= d6) {
    weight[2] = 1.0;
    return;
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double t = d2 / (d2 - d6);
    weight[0] = 1.0 - t;
    weight[2] = t;
    return;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0) {
    const double t = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    weight[1] = 1.0 - t;
    weight[2] = t;
    return;
  }
  const double denom = 1.0 / (va + vb + vc);
  weight[1] = vb * denom;
  weight[2] = vc * denom;
  weight[0] = 1.0 - weight[1] - weight[2];
}

// Origin and d on opposite sides of the plane through a, b, c (false when
// the tetrahedron is flat: then no face is taken as separating).
bool Outside(const Vec& a, const Vec& b, const Vec& c, const Vec& d) {
  const Vec n = (b - a).cross(c - a);
  const double sign_origin = -n.dot(a), sign_d = n.dot(d - a);
  return sign_origin * sign_d < 0.0;
}

// The closest point of the tetrahedron's faces the origin is outside of;
// false when the origin is inside (the shapes overlap).
bool Tetrahedron(Simplex& s) {
  static constexpr int kFaces[4][4] = {{0, 1, 2, 3}, {0, 2, 3, 1}, {0, 3, 1, 2}, {1, 3, 2, 0}};
  double best = INFINITY;
  double best_weight[4] = {0, 0, 0, 0};
  bool outside = false;
  for (const auto& f : kFaces) {
    const Vec &a = s.v[f[0]].w, &b = s.v[f[1]].w, &c = s.v[f[2]].w;
    if (!Outside(a, b, c, s.v[f[3]].w)) continue;
    outside = true;
    double w[3];
    Triangle(a, b, c, w);
    const double d2 = (w[0] * a + w[1] * b + w[2] * c).squaredNorm();
    if (d2 < best) {
      best = d2;
      for (double& x : best_weight) x = 0.0;
      best_weight[f[0]] = w[0];
      best_weight[f[1]] = w[1];
      best_weight[f[2]] = w[2];
    }
  }
  for (int i = 0; i < 4; ++i) s.weight[i] = best_weight[i];
  return outside;
}

}  // namespace

Eigen::Vector3d ShapeSupport(const CollisionShape& shape, const Eigen::Vector3d& dir) {
  switch (shape.kind) {
    case Kind::kSphere: {
      const double n = dir.norm();
      return n > 0 ? Vec(shape.radius * dir / n) : Vec::Zero();
    }
    case Kind::kBox:
      return Vec((dir.x() >= 0 ? 0.5 : -0.5) * shape.box_size.x(), (dir.y() >= 0 ? 0.5 : -0.5) * shape.box_size.y(),
                 (dir.z() >= 0 ? 0.5 : -0.5) * shape.box_size.z());
    case Kind::kCylinder: {
      const double r = std::hypot(dir.x(), dir.y());
      Vec p(0, 0, (dir.z() >= 0 ? 0.5 : -0.5) * shape.length);
      if (r > 0) p.head<2>() = shape.radius * dir.head<2>() / r;
      return p;
    }
    case Kind::kCapsule: {
      const double n = dir.norm();
      Vec p(0, 0, (dir.z() >= 0 ? 0.5 : -0.5) * shape.length);
      if (n > 0) p += shape.radius * dir / n;
      return p;
    }
    case Kind::kConvex: {
      if (shape.vertices.empty()) return Vec::Zero();
      int best = 0;
      double best_dot = shape.vertices[0].dot(dir);
      for (int i = 1; i < static_cast<int>(shape.vertices.size()); ++i) {
        const double d = shape.vertices[i].dot(dir);
        if (d > best_dot) {
          best_dot = d;
          best = i;
        }
      }
      return shape.vertices[best];
    }
    case Kind::kPlane:
      break;
  }
  return Vec::Zero();
}

bool GjkDistance(const CollisionShape& a, const Transform& world_from_a, const CollisionShape& b,
                 const Transform& world_from_b, ShapeDistance* out, double min_distance) {
  if (a.kind == Kind::kPlane || b.kind == Kind::kPlane) return false;
  constexpr int kMaxIterations = 64;
  constexpr double kRelative = 1e-10;  // of |v|^2: the distance to ~5e-11 relative
  const auto vertex = [&](const Vec& direction) {  // support of A - B along direction
    Vertex v;
    v.a = world_from_a * ShapeSupport(a, world_from_a.rotation.transpose() * direction);
    v.b = world_from_b * ShapeSupport(b, world_from_b.rotation.transpose() * (-direction));
    v.w = v.a - v.b;
    return v;
  };
  Simplex s;
  Vec start = world_from_b.translation - world_from_a.translation;
  if (start.squaredNorm() == 0.0) start = Vec::UnitX();
  s.v[0] = vertex(start);
  s.weight[0] = 1.0;
  s.size = 1;
  Vec v = s.v[0].w;
  bool converged = false;
  double lower = 0.0;  // the best certified lower bound so far: v . w / |v|
  for (int it = 0; it < kMaxIterations; ++it) {
    const double vv = v.squaredNorm();
    if (vv <= min_distance * min_distance) return false;
    const Vertex w = vertex(-v);
    const double vw = v.dot(w.w);
    lower = std::max(lower, vw / std::sqrt(vv));
    if (vv - vw <= kRelative * vv) {
      converged = true;
      break;
    }
    // Rounding can stall GJK short of the gap test (w already in the simplex,
    // or no closer point): the distance is then the certified lower bound.
    bool repeated = false;
    for (int i = 0; i < s.size; ++i) repeated = repeated || (s.v[i].w - w.w).squaredNorm() <= 1e-24 + 1e-20 * vv;
    if (repeated) break;
    const Simplex before = s;
    s.v[s.size++] = w;
    switch (s.size) {
      case 2:
        Segment(s);
        break;
      case 3:
        Triangle(s.v[0].w, s.v[1].w, s.v[2].w, s.weight);
        break;
      default:
        if (!Tetrahedron(s)) return false;  // the origin is inside: overlap
        break;
    }
    const Vec next = s.Reduce();
    if (s.size == 0) return false;
    if (next.squaredNorm() >= vv) {  // no progress (rounding): v, and its simplex, are as close as it gets
      s = before;
      break;
    }
    v = next;
  }
  // Witness points from the simplex weights.
  double total = 0.0;
  Vec pa = Vec::Zero(), pb = Vec::Zero();
  for (int i = 0; i < s.size; ++i) total += s.weight[i];
  if (!(total > 0.0)) return false;
  for (int i = 0; i < s.size; ++i) {
    pa += (s.weight[i] / total) * s.v[i].a;
    pb += (s.weight[i] / total) * s.v[i].b;
  }
  const Vec d = pa - pb;
  const double gap = d.norm();
  // Converged: the witnesses' distance (within kRelative of the bound).
  // Stalled: the bound, never more than the true distance.
  const double distance = converged ? gap : lower;
  if (!(distance > min_distance) || !(gap > 0.0)) return false;
  out->distance = distance;
  out->point_a = pa;
  out->point_b = pb;
  out->normal = d / gap;
  return true;
}

}  // namespace sketchmimic
