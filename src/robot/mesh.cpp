#include "robot/mesh.hpp"

#include <cmath>

namespace sketchmimic {

std::pair<Eigen::Vector3f, Eigen::Vector3f> TriangleMesh::Bounds() const {
  if (positions.empty()) return {Eigen::Vector3f::Zero(), Eigen::Vector3f::Zero()};
  Eigen::Vector3f lo = positions[0], hi = positions[0];
  for (const auto& p : positions) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return {lo, hi};
}

TriangleMesh MakeBoxMesh(const Eigen::Vector3d& size) {
  TriangleMesh mesh;
  const Eigen::Vector3f h = (0.5 * size).cast<float>();
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign = -1; sign <= 1; sign += 2) {
      Eigen::Vector3f n = Eigen::Vector3f::Zero();
      n[axis] = static_cast<float>(sign);
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      const uint32_t base = static_cast<uint32_t>(mesh.positions.size());
      const float su[4] = {-1, 1, 1, -1}, sv[4] = {-1, -1, 1, 1};
      for (int k = 0; k < 4; ++k) {
        Eigen::Vector3f p;
        p[axis] = sign * h[axis];
        p[u] = su[k] * h[u];
        p[v] = sv[k] * h[v];
        mesh.positions.push_back(p);
        mesh.normals.push_back(n);
      }
      if (sign > 0) {
        mesh.indices.insert(mesh.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
      } else {
        mesh.indices.insert(mesh.indices.end(), {base, base + 2, base + 1, base, base + 3, base + 2});
      }
    }
  }
  return mesh;
}

TriangleMesh MakeCylinderMesh(double radius, double length, int segments) {
  TriangleMesh mesh;
  const float r = static_cast<float>(radius), hz = static_cast<float>(0.5 * length);
  for (int i = 0; i <= segments; ++i) {
    const float a = static_cast<float>(2.0 * M_PI * i / segments);
    const Eigen::Vector3f n(std::cos(a), std::sin(a), 0.0f);
    mesh.positions.push_back(Eigen::Vector3f(r * n.x(), r * n.y(), -hz));
    mesh.normals.push_back(n);
    mesh.positions.push_back(Eigen::Vector3f(r * n.x(), r * n.y(), hz));
    mesh.normals.push_back(n);
  }
  for (int i = 0; i < segments; ++i) {
    const uint32_t a = 2 * i, b = 2 * i + 1, c = 2 * i + 2, d = 2 * i + 3;
    mesh.indices.insert(mesh.indices.end(), {a, c, b, b, c, d});
  }
  for (int cap = 0; cap < 2; ++cap) {
    const float z = cap ? hz : -hz;
    const Eigen::Vector3f n(0, 0, cap ? 1.0f : -1.0f);
    const uint32_t centre = static_cast<uint32_t>(mesh.positions.size());
    mesh.positions.push_back(Eigen::Vector3f(0, 0, z));
    mesh.normals.push_back(n);
    for (int i = 0; i <= segments; ++i) {
      const float a = static_cast<float>(2.0 * M_PI * i / segments);
      mesh.positions.push_back(Eigen::Vector3f(r * std::cos(a), r * std::sin(a), z));
      mesh.normals.push_back(n);
    }
    for (int i = 0; i < segments; ++i) {
      const uint32_t p = centre + 1 + i, q = centre + 2 + i;
      if (cap) {
        mesh.indices.insert(mesh.indices.end(), {centre, p, q});
      } else {
        mesh.indices.insert(mesh.indices.end(), {centre, q, p});
      }
    }
  }
  return mesh;
}

TriangleMesh MakeSphereMesh(double radius, int rings, int segments) {
  TriangleMesh mesh;
  for (int i = 0; i <= rings; ++i) {
    const double theta = M_PI * i / rings;
    for (int j = 0; j <= segments; ++j) {
      const double phi = 2.0 * M_PI * j / segments;
      const Eigen::Vector3f n(static_cast<float>(std::sin(theta) * std::cos(phi)),
                              static_cast<float>(std::sin(theta) * std::sin(phi)),
                              static_cast<float>(std::cos(theta)));
      mesh.positions.push_back(static_cast<float>(radius) * n);
      mesh.normals.push_back(n);
    }
  }
  const uint32_t stride = segments + 1;
  for (int i = 0; i < rings; ++i) {
    for (int j = 0; j < segments; ++j) {
      const uint32_t a = i * stride + j, b = a + stride;
      mesh.indices.insert(mesh.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
    }
  }
  return mesh;
}

TriangleMesh MakePrimitiveMesh(const Geometry& geometry) {
  switch (geometry.kind) {
    case Geometry::Kind::kBox: return MakeBoxMesh(geometry.box_size);
    case Geometry::Kind::kCylinder: return MakeCylinderMesh(geometry.radius, geometry.length);
    case Geometry::Kind::kSphere: return MakeSphereMesh(geometry.radius);
    case Geometry::Kind::kMesh: break;
  }
  return {};
}

std::optional<double> IntersectRay(const TriangleMesh& mesh, const Transform& pose, const Eigen::Vector3d& origin,
                                   const Eigen::Vector3d& direction) {
  // Work in the mesh frame: transform the ray instead of every vertex.
  const Transform inv = pose.Inverse();
  const Eigen::Vector3d o = inv * origin;
  const Eigen::Vector3d d = inv.rotation * direction;
  std::optional<double> best;
  for (size_t k = 0; k + 2 < mesh.indices.size(); k += 3) {
    const Eigen::Vector3d a = mesh.positions[mesh.indices[k]].cast<double>();
    const Eigen::Vector3d b = mesh.positions[mesh.indices[k + 1]].cast<double>();
    const Eigen::Vector3d c = mesh.positions[mesh.indices[k + 2]].cast<double>();
    const Eigen::Vector3d e1 = b - a, e2 = c - a;
    const Eigen::Vector3d p = d.cross(e2);
    const double det = e1.dot(p);
    if (std::abs(det) < 1e-14) continue;
    const double inv_det = 1.0 / det;
    const Eigen::Vector3d s = o - a;
    const double u = s.dot(p) * inv_det;
    if (u < 0.0 || u > 1.0) continue;
    const Eigen::Vector3d qv = s.cross(e1);
    const double v = d.dot(qv) * inv_det;
    if (v < 0.0 || u + v > 1.0) continue;
    const double t = e2.dot(qv) * inv_det;
    if (t > 1e-9 && (!best || t < *best)) best = t;
  }
  return best;
}

}  // namespace sketchmimic
