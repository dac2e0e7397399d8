// The two tempos on the TX90L "hello" (docs/optimizer.md, "Tempo"): when the
// robot gets to each point of the path, t(s), against the sketch's t_x(s),
// and the tool's speed along the path, for --tempo relative and sketch.
//   sketchmimic_tempo_figure [--root DIR] [--out docs/images/tempo_hello.png]
#include <cstdio>
#include <string>

#include "io/robot_loader.hpp"
#include "io/sketch_io.hpp"
#include "plot/plot.hpp"
#include "solve/profiles.hpp"
#include "solve/sketch_solver.hpp"

using namespace sketchmimic;

int main(int argc, char** argv) {
  std::string root = SKETCHMIMIC_SOURCE_DIR, out;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--root") root = argv[i + 1];
    else if (flag == "--out") out = argv[i + 1];
    else {
      std::fprintf(stderr, "usage: %s [--root DIR] [--out PNG]\n", argv[0]);
      return 2;
    }
  }
  if (out.empty()) out = root + "/docs/images/tempo_hello.png";
  auto model = LoadRobot(root + "/robots/staubli_tx90l.urdf");
  auto sketch = ReadSketchCsv(root + "/assets/sketches/hello_tx90l.csv");
  if (!model.ok() || !sketch.ok()) {
    std::fprintf(stderr, "%s\n", (!model.ok() ? model.status() : sketch.status()).message().c_str());
    return 2;
  }
  const RobotPoint tool{*(*model)->FindLink("tool0"), Eigen::Vector3d::Zero()};
  PlotAxes timing, speed;
  timing.title = "hello: when the tool gets along the path";
  timing.x_label = "s (normalized path)";
  timing.y_label = "time (s)";
  timing.legend_corner = PlotAxes::Corner::kTopLeft;
  speed.title = "tool speed along the path";
  speed.x_label = "s (normalized path)";
  speed.y_label = "speed (m/s)";
  bool sketch_drawn = false;
  for (const Tempo tempo : {Tempo::kRelative, Tempo::kSketch}) {
    auto solver = SketchSolver::Create(*model, {MimicTarget{tool, *sketch, 1.0}});
    if (!solver.ok()) return std::fprintf(stderr, "%s\n", solver.status().message().c_str()), 1;
    SolveOptions options;
    options.geometric.alpha = 1e-9;
    options.geometric.control_points = 48;
    options.timing.beta = 1.0;
    options.timing.gamma = 0.01;
    options.timing.tempo = tempo;
    auto r = (*solver)->Solve(options);
    if (!r.ok()) return std::fprintf(stderr, "%s\n", r.status().message().c_str()), 1;
    const SketchParameterization& param = (*solver)->parameterization();
    auto profile = PointSpeedProfile(**model, param, 0, tool, r->trajectory, 400);
    if (!profile.ok()) return std::fprintf(stderr, "%s\n", profile.status().message().c_str()), 1;
    PlotSeries t_robot, v_robot, t_sketch, v_sketch;
    for (size_t k = 0; k < profile->s.size(); ++k) {
      const double s = profile->s[k];
      t_robot.x.push_back(s);
      t_robot.y.push_back(r->trajectory.scaling.TimeAt(s));
      t_sketch.x.push_back(s);
      t_sketch.y.push_back(param.TimeAt(s));
    }
    v_robot.x = v_sketch.x = profile->s;
    v_robot.y = profile->executed;
    v_sketch.y = profile->desired;
    const int colour = tempo == Tempo::kSketch ? 1 : 0;
    const std::string name = std::string("robot, tempo ") + TempoName(tempo);
    char label[96];
    std::snprintf(label, sizeof(label), "%s (%.2f s)", name.c_str(), r->metrics.duration);
    t_robot.label = v_robot.label = label;
    t_robot.color = v_robot.color = PlotColor(colour);
    if (!sketch_drawn) {
      std::snprintf(label, sizeof(label), "sketch (%.2f s)", r->metrics.sketch_duration);
      t_sketch.label = v_sketch.label = label;
      t_sketch.color = v_sketch.color = kPlotBlack;
      t_sketch.width = v_sketch.width = 2.5;
      timing.series.push_back(t_sketch);
      speed.series.push_back(v_sketch);
      sketch_drawn = true;
    }
    timing.series.push_back(t_robot);
    speed.series.push_back(v_robot);
    std::printf("tempo %-8s duration %.2f s (sketch %.2f s), geometric MSE %.3g m^2, solve %.0f ms\n", TempoName(tempo),
                r->metrics.duration, r->metrics.sketch_duration, r->metrics.geometric_mse,
                r->metrics.diagnostics.total_ms);
  }
  const Status s = WritePlotPng(out, RenderPlotGrid({timing, speed}, 2, 640, 400));
  if (!s.ok()) return std::fprintf(stderr, "%s\n", s.message().c_str()), 1;
  std::printf("wrote %s\n", out.c_str());
  return 0;
}
