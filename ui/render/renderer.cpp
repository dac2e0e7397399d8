#include "render/renderer.hpp"

#include "render/gl.hpp"
#include "render/shaders.hpp"

namespace sketchmimic::ui {

namespace {

std::string Compile(unsigned type, const char* source, unsigned& shader) {
  shader = glCreateShader(type);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok) return {};
  char log[2048] = {0};
  glGetShaderInfoLog(shader, sizeof(log) - 1, nullptr, log);
  return log;
}

std::string Link(const char* vertex, const char* fragment, unsigned& program) {
  unsigned vs = 0, fs = 0;
  std::string err = Compile(GL_VERTEX_SHADER, vertex, vs);
  if (err.empty()) err = Compile(GL_FRAGMENT_SHADER, fragment, fs);
  if (!err.empty()) return "shader compile error: " + err;
  program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok) return {};
  char log[2048] = {0};
  glGetProgramInfoLog(program, sizeof(log) - 1, nullptr, log);
  return std::string("shader link error: ") + log;
}

}  // namespace

Renderer::~Renderer() {
  if (mesh_program_) glDeleteProgram(mesh_program_);
  if (line_program_) glDeleteProgram(line_program_);
  if (line_vbo_) glDeleteBuffers(1, &line_vbo_);
  if (line_vao_) glDeleteVertexArrays(1, &line_vao_);
}

Status Renderer::Init() {
  std::string err = Link(shaders::kMeshVert, shaders::kMeshFrag, mesh_program_);
  if (err.empty()) err = Link(shaders::kLineVert, shaders::kLineFrag, line_program_);
  if (!err.empty()) return Status(StatusCode::kUnsupported, err);  // the GL driver refused our shaders
  glGenVertexArrays(1, &line_vao_);
  glGenBuffers(1, &line_vbo_);
  glBindVertexArray(line_vao_);
  glBindBuffer(GL_ARRAY_BUFFER, line_vbo_);
  const GLsizei stride = 11 * sizeof(float);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(0));
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(3 * sizeof(float)));
  glVertexAttribPointer(2, 1, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(6 * sizeof(float)));
  glVertexAttribPointer(3, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(7 * sizeof(float)));
  for (int i = 0; i < 4; ++i) glEnableVertexAttribArray(i);
  glBindVertexArray(0);
  return Status::Ok();
}

void Renderer::BeginFrame(int x, int y, int width, int height, const OrbitCamera& camera) {
  width_ = std::max(1, width);
  height_ = std::max(1, height);
  view_proj_ = camera.Projection(static_cast<double>(width_) / height_) * camera.View();
  eye_ = camera.Eye().cast<float>();
  glClearColor(0.16f, 0.17f, 0.19f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glViewport(x, y, width_, height_);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDisable(GL_CULL_FACE);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
}

GpuMesh Renderer::Upload(const TriangleMesh& mesh) {
  GpuMesh gpu;
  if (mesh.indices.empty()) return gpu;
  std::vector<float> interleaved;
  interleaved.reserve(mesh.positions.size() * 6);
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    const auto& p = mesh.positions[i];
    const auto& n = i < mesh.normals.size() ? mesh.normals[i] : Eigen::Vector3f(0, 0, 1);
    interleaved.insert(interleaved.end(), {p.x(), p.y(), p.z(), n.x(), n.y(), n.z()});
  }
  glGenVertexArrays(1, &gpu.vao);
  glGenBuffers(1, &gpu.vbo);
  glGenBuffers(1, &gpu.ebo);
  glBindVertexArray(gpu.vao);
  glBindBuffer(GL_ARRAY_BUFFER, gpu.vbo);
  glBufferData(GL_ARRAY_BUFFER, interleaved.size() * sizeof(float), interleaved.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gpu.ebo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, mesh.indices.size() * sizeof(uint32_t), mesh.indices.data(), GL_STATIC_DRAW);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(0));
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
  glEnableVertexAttribArray(0);
  glEnableVertexAttribArray(1);
  glBindVertexArray(0);
  gpu.index_count = static_cast<int>(mesh.indices.size());
  return gpu;
}

void Renderer::Release(GpuMesh& mesh) {
  if (!mesh.valid()) return;
  glDeleteBuffers(1, &mesh.vbo);
  glDeleteBuffers(1, &mesh.ebo);
  glDeleteVertexArrays(1, &mesh.vao);
  mesh = GpuMesh();
}

void Renderer::DrawMesh(const GpuMesh& mesh, const Eigen::Matrix4f& model, const Eigen::Vector4f& color) {
  if (!mesh.valid()) return;
  glUseProgram(mesh_program_);
  glUniformMatrix4fv(glGetUniformLocation(mesh_program_, "u_view_proj"), 1, GL_FALSE, view_proj_.data());
  glUniformMatrix4fv(glGetUniformLocation(mesh_program_, "u_model"), 1, GL_FALSE, model.data());
  glUniform4f(glGetUniformLocation(mesh_program_, "u_color"), color.x(), color.y(), color.z(), color.w());
  glUniform3f(glGetUniformLocation(mesh_program_, "u_eye"), eye_.x(), eye_.y(), eye_.z());
  glUniform3f(glGetUniformLocation(mesh_program_, "u_up"), 0.0f, 0.0f, 1.0f);
  glBindVertexArray(mesh.vao);
  glDrawElements(GL_TRIANGLES, mesh.index_count, GL_UNSIGNED_INT, nullptr);
  glBindVertexArray(0);
}

void Renderer::DrawLineQuads(const std::vector<float>& vertices, float width_px) {
  if (vertices.empty()) return;
  glUseProgram(line_program_);
  glUniformMatrix4fv(glGetUniformLocation(line_program_, "u_view_proj"), 1, GL_FALSE, view_proj_.data());
  glUniform2f(glGetUniformLocation(line_program_, "u_viewport"), static_cast<float>(width_), static_cast<float>(height_));
  glUniform1f(glGetUniformLocation(line_program_, "u_width"), width_px);
  glBindVertexArray(line_vao_);
  glBindBuffer(GL_ARRAY_BUFFER, line_vbo_);
  glBufferData(GL_ARRAY_BUFFER, vertices.size() * sizeof(float), vertices.data(), GL_STREAM_DRAW);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices.size() / 11));
  glBindVertexArray(0);
}

namespace {

void AppendSegment(std::vector<float>& out, const LinePoint& a, const LinePoint& b) {
  const auto push = [&out](const LinePoint& self, const LinePoint& other, float side) {
    out.insert(out.end(), {self.position.x(), self.position.y(), self.position.z(), other.position.x(),
                           other.position.y(), other.position.z(), side, self.color.x(), self.color.y(),
                           self.color.z(), self.color.w()});
  };
  // The far end sees the segment reversed, so its sides are flipped.
  push(a, b, 1.0f);
  push(a, b, -1.0f);
  push(b, a, -1.0f);
  push(a, b, -1.0f);
  push(b, a, 1.0f);
  push(b, a, -1.0f);
}

}  // namespace

void Renderer::DrawPolyline(const std::vector<LinePoint>& points, float width_px) {
  std::vector<float> vertices;
  vertices.reserve(points.size() * 66);
  for (size_t i = 1; i < points.size(); ++i) AppendSegment(vertices, points[i - 1], points[i]);
  DrawLineQuads(vertices, width_px);
}

void Renderer::DrawSegments(const std::vector<LinePoint>& points, float width_px) {
  std::vector<float> vertices;
  vertices.reserve(points.size() * 33);
  for (size_t i = 1; i < points.size(); i += 2) AppendSegment(vertices, points[i - 1], points[i]);
  DrawLineQuads(vertices, width_px);
}

void Renderer::DrawGrid(double extent, double spacing, double height) {
  const float z = static_cast<float>(height);
  std::vector<LinePoint> lines;
  const int n = static_cast<int>(extent / spacing);
  const Eigen::Vector4f minor(0.42f, 0.43f, 0.46f, 0.55f), major(0.55f, 0.56f, 0.60f, 0.8f);
  for (int i = -n; i <= n; ++i) {
    const float c = static_cast<float>(i * spacing), e = static_cast<float>(extent);
    const Eigen::Vector4f col = (i % 5 == 0) ? major : minor;
    if (i != 0) {
      lines.push_back({Eigen::Vector3f(c, -e, z), col});
      lines.push_back({Eigen::Vector3f(c, e, z), col});
      lines.push_back({Eigen::Vector3f(-e, c, z), col});
      lines.push_back({Eigen::Vector3f(e, c, z), col});
    }
  }
  DrawSegments(lines, 1.0f);
  const float a = static_cast<float>(std::max(spacing * 3, extent * 0.15));
  const std::vector<LinePoint> axes = {
      {Eigen::Vector3f(0, 0, 0), Eigen::Vector4f(0.9f, 0.25f, 0.25f, 1)}, {Eigen::Vector3f(a, 0, 0), Eigen::Vector4f(0.9f, 0.25f, 0.25f, 1)},
      {Eigen::Vector3f(0, 0, 0), Eigen::Vector4f(0.3f, 0.85f, 0.3f, 1)}, {Eigen::Vector3f(0, a, 0), Eigen::Vector4f(0.3f, 0.85f, 0.3f, 1)},
      {Eigen::Vector3f(0, 0, 0), Eigen::Vector4f(0.3f, 0.45f, 0.95f, 1)}, {Eigen::Vector3f(0, 0, a), Eigen::Vector4f(0.3f, 0.45f, 0.95f, 1)}};
  DrawSegments(axes, 2.5f);
}

std::vector<unsigned char> ReadPixels(int width, int height) {
  std::vector<unsigned char> rgba(static_cast<size_t>(width) * height * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  // GL's first row is the bottom one.
  std::vector<unsigned char> flipped(rgba.size());
  const size_t row = static_cast<size_t>(width) * 4;
  for (int y = 0; y < height; ++y) std::copy_n(&rgba[(height - 1 - y) * row], row, &flipped[y * row]);
  return flipped;
}

}  // namespace sketchmimic::ui
