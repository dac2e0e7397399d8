// Draws shaded meshes and screen-space thick lines with OpenGL 3.3 core.
// Knows nothing about robots or ImGui; needs a current GL context.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/status.hpp"
#include "render/camera.hpp"
#include "robot/mesh.hpp"

namespace sketchmimic::ui {

struct GpuMesh {
  unsigned vao = 0, vbo = 0, ebo = 0;
  int index_count = 0;
  bool valid() const { return vao != 0; }
};

struct LinePoint {
  Eigen::Vector3f position;
  Eigen::Vector4f color;
};

class Renderer {
 public:
  Renderer() = default;
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Compiles the shaders. Returns an empty string or the compiler's message.
  Status Init();

  /// Clears the framebuffer and sets up drawing into the viewport rectangle
  /// (x, y from the bottom-left, in pixels) seen through `camera`.
  void BeginFrame(int x, int y, int width, int height, const OrbitCamera& camera);
  GpuMesh Upload(const TriangleMesh& mesh);
  void Release(GpuMesh& mesh);
  void DrawMesh(const GpuMesh& mesh, const Eigen::Matrix4f& model, const Eigen::Vector4f& color);
  /// A connected polyline, one colour per point.
  void DrawPolyline(const std::vector<LinePoint>& points, float width_px);
  /// Independent segments: points [2k, 2k+1].
  void DrawSegments(const std::vector<LinePoint>& points, float width_px);
  /// Ground grid in the plane z = height, with x/y/z axes at the origin.
  void DrawGrid(double extent, double spacing, double height = 0.0);

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  void DrawLineQuads(const std::vector<float>& vertices, float width_px);

  unsigned mesh_program_ = 0, line_program_ = 0;
  unsigned line_vao_ = 0, line_vbo_ = 0;
  int width_ = 1, height_ = 1;
  Eigen::Matrix4f view_proj_ = Eigen::Matrix4f::Identity();
  Eigen::Vector3f eye_ = Eigen::Vector3f::Zero();
};

/// Reads the current framebuffer (RGBA, top row first).
std::vector<unsigned char> ReadPixels(int width, int height);

}  // namespace sketchmimic::ui
