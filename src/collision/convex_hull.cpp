// The only file that sees qhull.
#include "collision/convex_hull.hpp"

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include <cstdio>
#include <map>

namespace sketchmimic {
namespace {

// Captures qhull's messages instead of printing them.
class MessageBuffer {
 public:
  MessageBuffer() : file_(open_memstream(&text_, &size_)) {}
  ~MessageBuffer() {
    if (file_) std::fclose(file_);
    std::free(text_);
  }
  FILE* file() const { return file_; }
  std::string FirstLine() {
    if (!file_) return {};
    std::fflush(file_);
    std::string all = text_ ? std::string(text_, size_) : std::string();
    const size_t start = all.find_first_not_of(" \n");
    if (start == std::string::npos) return {};
    return all.substr(start, all.find('\n', start) - start);
  }

 private:
  char* text_ = nullptr;
  size_t size_ = 0;
  FILE* file_;
};

}  // namespace

Expected<CollisionShape> ConvexHullShape(const std::vector<Eigen::Vector3d>& points, const std::string& what) {
  if (points.size() < 4) {
    return InvalidInput(what + ": needs at least 4 vertices for a convex hull, has " +
                                std::to_string(points.size()));
  }
  std::vector<coordT> coordinates;
  coordinates.reserve(points.size() * 3);
  for (const Eigen::Vector3d& p : points) {
    if (!p.allFinite()) return InvalidInput(what + ": has a vertex that is not a finite number");
    coordinates.insert(coordinates.end(), {p.x(), p.y(), p.z()});
  }
  MessageBuffer messages;
  qhT qh_storage;
  qhT* qh = &qh_storage;
  qh_zero(qh, messages.file());
  char options[] = "qhull Qt C-0.002";  // facets within 2 mm merged: far fewer vertices
  const int code = qh_new_qhull(qh, 3, static_cast<int>(points.size()), coordinates.data(), False, options, nullptr,
                                messages.file());
  CollisionShape shape;
  shape.kind = CollisionShape::Kind::kConvex;
  if (code == 0) {
    std::map<int, int> index_of;  // qhull point id -> hull vertex index
    vertexT* vertex;
    FORALLvertices {
      const int id = qh_pointid(qh, vertex->point);
      index_of[id] = static_cast<int>(shape.vertices.size());
      shape.vertices.push_back(points[static_cast<size_t>(id)]);
    }
    facetT* facet;
    FORALLfacets {
      std::vector<int> face;
      vertexT** vertexp;
      FOREACHvertex_(facet->vertices) face.push_back(index_of[qh_pointid(qh, vertex->point)]);
      if (face.size() != 3) continue;
      // Counter-clockwise seen from outside: the face normal along qhull's outward normal.
      const Eigen::Vector3d n(facet->normal[0], facet->normal[1], facet->normal[2]);
      const Eigen::Vector3d& a = shape.vertices[face[0]];
      if ((shape.vertices[face[1]] - a).cross(shape.vertices[face[2]] - a).dot(n) < 0) std::swap(face[1], face[2]);
      shape.faces.insert(shape.faces.end(), {3, face[0], face[1], face[2]});
    }
  }
  const std::string message = code == 0 ? std::string() : messages.FirstLine();
  qh_freeqhull(qh, !qh_ALL);
  int curlong = 0, totlong = 0;
  qh_memfreeshort(qh, &curlong, &totlong);
  if (code != 0) {
    return InvalidInput(what + ": has no volume (its vertices are flat or coincide), so it has no convex hull" +
                                (message.empty() ? std::string() : " (qhull: " + message + ")"));
  }
  return shape;
}

}  // namespace sketchmimic
