// The time-aware path stage (decoupled+) against the decoupled method it
// starts from and the coupled optimization (paper eq. 9), on issue 15's
// cases: planar4's loops and hammer and the TX90L "hello", beta in {0, 1, 10},
// gamma = 0.01, the paper's piecewise-linear scaling (no jerk limits) and
// K = 60 time segments for every method, as in docs/results.md's Fig. 5.
//
//   sketchmimic_time_aware_bench [--coupled SECONDS] [--repeat N] [--outer N] [--trace]
//                                [--case loops|hammer|hello]
//
// Prints one markdown row per case and beta: J and compute time of each
// method (the median of N runs for the decoupled ones), their ratios
// measured in the same run, the outer steps and the 1 kHz check.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "baselines/baselines.hpp"
#include "io/robot_loader.hpp"
#include "io/sketch_io.hpp"
#include "solve/sketch_solver.hpp"

using namespace sketchmimic;

namespace {

struct Case {
  const char* name;
  const char* robot;
  const char* link;
  const char* sketch;
  double alpha;
  int control_points;
};

const Case kCases[] = {
    {"loops", "robots/planar4.urdf", "tip", "assets/sketches/planar4_loops.csv", 1e-8, 16},
    {"hammer", "robots/planar4.urdf", "tip", "assets/sketches/planar4_hammer.csv", 1e-7, 24},
    {"hello", "robots/staubli_tx90l.urdf", "tool0", "assets/sketches/hello_tx90l.csv", 1e-9, 48},
};

constexpr int kSegments = 60;
bool g_trace = false;  // --trace: every outer step on stderr
int g_outer = -1;      // --outer N: TimeAwareOptions::max_outer_iterations
constexpr double kGamma = 0.01;

std::string Root(const char* rel) { return std::string(SKETCHMIMIC_SOURCE_DIR) + "/" + rel; }

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

struct Run {
  SolveMetrics metrics;
  double ms = 0.0;
};

// The median compute time of `repeat` solves from scratch (a new solver each time).
Expected<Run> Solve(std::shared_ptr<const RobotModel> model, const std::vector<MimicTarget>& targets,
                    const SolveOptions& options, bool time_aware, int repeat) {
  Run run;
  std::vector<double> ms;
  for (int r = 0; r < repeat; ++r) {
    auto solver = SketchSolver::Create(model, targets);
    if (!solver.ok()) return solver.status();
    const ProgressCallback trace = [&](const ProgressReport& p) {
      if (p.stage == SolveStage::kTimeAware && g_trace) std::fprintf(stderr, "  %s\n", p.detail.c_str());
    };
    TimeAwareOptions ta;
    if (g_outer >= 0) ta.max_outer_iterations = g_outer;
    auto result = time_aware ? (*solver)->SolveTimeAware(options, ta, trace) : (*solver)->Solve(options);
    if (!result.ok()) return result.status();
    run.metrics = result->metrics;
    ms.push_back(result->metrics.diagnostics.total_ms);
  }
  run.ms = Median(ms);
  return run;
}

int RunCase(const Case& c, double coupled_seconds, int repeat) {
  auto loaded = LoadRobot(Root(c.robot));
  if (!loaded.ok()) {
    std::fprintf(stderr, "%s\n", loaded.status().message().c_str());
    return 1;
  }
  auto model = std::make_shared<const RobotModel>(WithoutJerkLimits(**loaded));
  auto sketch = ReadSketchCsv(Root(c.sketch));
  if (!sketch.ok()) {
    std::fprintf(stderr, "%s\n", sketch.status().message().c_str());
    return 1;
  }
  const std::vector<MimicTarget> targets{
      MimicTarget{RobotPoint{*model->FindLink(c.link), Eigen::Vector3d::Zero()}, *sketch, 1.0}};
  for (double beta : {0.0, 1.0, 10.0}) {
    SolveOptions o;
    o.geometric.alpha = c.alpha;
    o.geometric.control_points = c.control_points;
    o.timing.beta = beta;
    o.timing.gamma = kGamma;
    o.timing.segments = kSegments;
    auto d = Solve(model, targets, o, false, repeat);
    auto dp = Solve(model, targets, o, true, repeat);
    if (!d.ok() || !dp.ok()) {
      std::fprintf(stderr, "%s\n", (!d.ok() ? d.status() : dp.status()).message().c_str());
      return 1;
    }
    const SolveMetrics& m = dp->metrics;
    std::string coupled = " | | |";
    if (coupled_seconds > 0.0) {
      BaselineOptions bo;
      bo.beta = beta;
      bo.gamma = kGamma;
      bo.control_points = c.control_points;
      bo.segments = kSegments;
      bo.max_iterations = 3000;
      bo.max_seconds = coupled_seconds;
      auto rc = SolveCoupled(model, targets, bo);
      if (rc.ok()) {
        const double jc = WithObjective(rc->metrics, beta, kGamma).objective;
        char buffer[160];
        std::snprintf(buffer, sizeof(buffer), " %.4f | %.0f | %.3f |", jc, rc->compute_ms, m.objective / jc);
        coupled = buffer;
      } else {
        coupled = " failed | | |";
      }
    }
    std::printf("| %s | %g | %.4f | %.1f | %.4f | %.3g | %.3g | %.3f | %.1f | %.1f | %d |%s %s (%.4f) |\n", c.name,
                beta, d->metrics.objective, d->ms, m.objective, m.geometric_mse, m.temporal_mse, m.duration, dp->ms,
                dp->ms / d->ms, m.outer_iterations, coupled.c_str(), m.feasible ? "pass" : "FAIL", m.ratios.Max());
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  double coupled_seconds = 0.0;
  int repeat = 3;
  std::string only;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--coupled") && i + 1 < argc) {
      coupled_seconds = std::atof(argv[++i]);
    } else if (!std::strcmp(argv[i], "--repeat") && i + 1 < argc) {
      repeat = std::max(1, std::atoi(argv[++i]));
    } else if (!std::strcmp(argv[i], "--outer") && i + 1 < argc) {
      g_outer = std::max(0, std::atoi(argv[++i]));
    } else if (!std::strcmp(argv[i], "--trace")) {
      g_trace = true;
    } else if (!std::strcmp(argv[i], "--case") && i + 1 < argc) {
      only = argv[++i];
    } else {
      std::fprintf(stderr, "usage: %s [--coupled SECONDS] [--repeat N] [--outer N] [--trace] [--case loops|hammer|hello]\n",
                   argv[0]);
      return 2;
    }
  }
  std::printf("| case | β | J decoupled | ms | J decoupled+ | f_g (m²) | f_t (s²) | t_f (s) | ms | ms / decoupled | "
              "outer steps | J coupled | ms | J / J coupled | 1 kHz check |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n");
  for (const Case& c : kCases) {
    if (!only.empty() && only != c.name) continue;
    if (const int code = RunCase(c, coupled_seconds, repeat); code != 0) return code;
  }
  return 0;
}
