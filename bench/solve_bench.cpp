// Solve speed on the paper's two interactive cases: planar4 following the
// Fig. 2-like stroke (3 s, 16 control points) and the TX90L writing "hello"
// (3.7 m, 12.1 s, 48 control points): a full decoupled solve, and a beta/gamma
// re-tune that re-runs only stage 2 from its previous solution. Each with
// the robots' shipped jerk limits (the default: a smooth, jerk-limited
// scaling) and without them (`_nojerk`: the paper's scaling).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>

#include "io/robot_loader.hpp"
#include "io/sketch_io.hpp"
#include "solve/sketch_solver.hpp"

namespace sketchmimic {
namespace {

struct Case {
  std::shared_ptr<const RobotModel> model;
  std::vector<MimicTarget> targets;
  SolveOptions options;
};

Case MakeCase(const std::string& robot, const std::string& link, const std::string& sketch, int control_points,
              double alpha, bool jerk) {
  const std::string root = SKETCHMIMIC_SOURCE_DIR;
  auto model = LoadRobot(root + "/robots/" + robot + ".urdf");
  auto s = ReadSketchCsv(root + "/assets/sketches/" + sketch);
  if (!model.ok() || !s.ok()) {
    std::fprintf(stderr, "bench: %s\n", (!model.ok() ? model.status() : s.status()).message().c_str());
    std::abort();
  }
  Case c;
  c.model = jerk ? *model : std::make_shared<const RobotModel>(WithoutJerkLimits(**model));
  c.targets = {MimicTarget{RobotPoint{*(*model)->FindLink(link), Eigen::Vector3d::Zero()}, *s, 1.0}};
  c.options.geometric.control_points = control_points;
  c.options.geometric.alpha = alpha;
  c.options.timing.beta = 1.0;
  c.options.timing.gamma = 0.01;
  return c;
}

const Case& Planar4(double alpha, bool jerk = true) {
  static std::map<std::pair<double, bool>, Case> cases;
  if (!cases.count({alpha, jerk})) cases[{alpha, jerk}] = MakeCase("planar4", "tip", "planar4_loops.csv", 16, alpha, jerk);
  return cases[{alpha, jerk}];
}

const Case& Hello(bool jerk = true) {
  static std::map<bool, Case> cases;
  if (!cases.count(jerk)) cases[jerk] = MakeCase("staubli_tx90l", "tool0", "hello_tx90l.csv", 48, 1e-9, jerk);
  return cases[jerk];
}

void Report(benchmark::State& state, const SolveMetrics& m) {
  state.counters["geometric_ms"] = m.diagnostics.geometric_ms;
  state.counters["timing_ms"] = m.diagnostics.timing_ms;
  state.counters["feasible"] = m.feasible;
  state.counters["duration_s"] = m.duration;
}

void FullSolve(benchmark::State& state, const Case& c) {
  SolveMetrics last;
  for (auto _ : state) {
    auto solver = SketchSolver::Create(c.model, c.targets);
    auto result = (*solver)->Solve(c.options);
    if (!result.ok()) {
      state.SkipWithError(result.status().message().c_str());
      return;
    }
    last = result->metrics;
  }
  Report(state, last);
}

void Retune(benchmark::State& state, const Case& c) {
  auto solver = SketchSolver::Create(c.model, c.targets);
  SolveOptions options = c.options;
  if (!(*solver)->Solve(options).ok()) {
    state.SkipWithError("first solve failed");
    return;
  }
  SolveMetrics last;
  int k = 0;
  for (auto _ : state) {
    // Alternate between two beta/gamma settings, as a user dragging a slider does.
    options.timing.beta = (k % 2) ? 1.0 : 1.5;
    options.timing.gamma = (k % 2) ? 0.01 : 0.02;
    ++k;
    auto result = (*solver)->Solve(options);
    if (!result.ok() || result->metrics.diagnostics.geometric_iterations != 0) {
      state.SkipWithError("re-tune failed or re-ran stage 1");
      return;
    }
    last = result->metrics;
  }
  Report(state, last);
}

BENCHMARK_CAPTURE(FullSolve, planar4_alpha1e-7, Planar4(1e-7))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(FullSolve, planar4_alpha1e-8, Planar4(1e-8))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Retune, planar4_alpha1e-7, Planar4(1e-7))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(FullSolve, tx90l_hello, Hello())->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Retune, tx90l_hello, Hello())->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(FullSolve, planar4_alpha1e-7_nojerk, Planar4(1e-7, false))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Retune, planar4_alpha1e-7_nojerk, Planar4(1e-7, false))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(FullSolve, tx90l_hello_nojerk, Hello(false))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Retune, tx90l_hello_nojerk, Hello(false))->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace sketchmimic
