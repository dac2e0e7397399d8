// sketchmimic-paper: reruns every experiment of the paper on our robots and
// strokes and writes docs/results.md with its tables and PNG figures, the
// example scenes the editor offers, and (when the editor binary is next to
// this one) renders of those scenes. Every trajectory is written at 1 kHz,
// read back and checked exactly as `sketchmimic check` does.
#pragma once

#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "collision/collision_world.hpp"
#include "core/status.hpp"
#include "plot/plot.hpp"
#include "robot/kinematics.hpp"
#include "sketch/parameterization.hpp"
#include "sketch/target.hpp"
#include "solve/settings.hpp"
#include "solve/sketch_solver.hpp"
#include "timing/sampling.hpp"

namespace sketchmimic::paper {

inline constexpr int kExitOk = 0, kExitFailure = 1, kExitBadInput = 2;

/// Prints "sketchmimic-paper: <message>" and returns the exit code (2 for input problems).
int ReportError(const Status& status);

struct PaperArgs {
  std::string root = SKETCHMIMIC_SOURCE_DIR;
  std::string out_dir, scenes_dir, editor, keep_trajectories;
  double budget = 40.0;
  bool quick = false, no_render = false;
  bool only_tracking = false;  ///< Rewrite the MuJoCo section of an existing results.md alone.
  bool only_standing = false;  ///< Write docs/standing.md (and its figure) alone.
};

/// Numbers in tables: 4 significant digits, exponent when small or large.
std::string Num(double v);
/// 1e-08 style, "0" for zero.
std::string Sci(double v);

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::string Markdown() const;
};

PlotSeries Line(std::vector<double> x, std::vector<double> y, Rgb color, std::string label, double width = 2.0);
/// Positions of a robot point along s (for path plots), axes picked by index.
std::pair<std::vector<double>, std::vector<double>> PointPath(const RobotModel& m, const RobotPoint& p,
                                                              const JointPath& path, int ax, int ay);
std::pair<std::vector<double>, std::vector<double>> SketchPath(const Sketch& s, int ax, int ay);

/// docs/standing.md and results/standing.png under `out_dir`: the standing G1's
/// golf swing with and without its balance rows, certified and replayed.
Status WriteStandingPage(const std::string& root, const std::string& out_dir);

/// The MuJoCo replay section (markdown, between its markers) of every scene in `scenes_dir` with a result.
Expected<std::string> TrackingMarkdown(const std::string& scenes_dir);

class Paper {
 public:
  explicit Paper(PaperArgs args) : a_(std::move(args)) {}
  int Run();
  /// The MuJoCo section alone, from the scenes as they stand (--only-tracking).
  int RunTrackingOnly();

 private:
  struct Example {
    std::shared_ptr<const RobotModel> model;        ///< Without jerk limits: the paper's methods.
    std::shared_ptr<const RobotModel> robot_model;  ///< As shipped (with its jerk limits): this tool's default.
    std::vector<MimicTarget> targets;
    std::shared_ptr<const SketchParameterization> param;
    std::string robot_rel;
  };
  struct Checked {
    bool pass = false;
    LimitRatios ratios;
  };
  struct MethodsRun;  // what Fig. 5's table collects for its figure and text

  std::string Root(const std::string& rel) const;
  void Emit(const std::string& text);
  Expected<Example> Load(const std::string& robot, const std::vector<std::pair<std::string, std::string>>& points);
  Expected<SolveResult> Decoupled(const Example& ex, double alpha, double beta, double gamma, int cps, int segments = 0);
  Checked Check(const Example& ex, const SampledTrajectory& sampled, const std::string& name);
  Checked Check(const Example& ex, const Trajectory& trajectory, const std::string& name);
  std::string CheckCell(const Checked& c) const;
  Status Figure(const std::string& name, const std::vector<PlotAxes>& panels, int columns, int w = 640, int h = 420);
  Status WriteScene(const std::string& name, const Example& ex, const SolveResult& r, double alpha, double beta,
                    double gamma, int cps);
  void Render(const std::string& scene_name, double time);
  Expected<SolveResult> DecoupledOn(std::shared_ptr<const RobotModel> model, const Example& ex, double alpha,
                                    double beta, double gamma, int cps,
                                    std::shared_ptr<const CollisionWorld> collision = nullptr);

  // One row of the collisions section per example scene: the scene's
  // collision setup against no collision checks, same weights.
  struct CollisionRow {
    std::string name, setup;
    double mse = 0.0, clear_mse = 0.0, duration = 0.0, clear_duration = 0.0, ms = 0.0, clear_ms = 0.0;
    double min_distance = 0.0;
    std::string min_pair, check;
    int refinements = 0, pairs = 0;
    bool collision_free = false, before_free = false;
    double before_min = 0.0;
  };
  std::vector<CollisionRow> collision_rows_;
  Status CollisionSection();

  // One row of the jerk-limited section per example scene.
  struct JerkRow {
    std::string name;
    double beta = 0.0;
    double duration = 0.0, jerk_duration = 0.0, jerk_free_optimum = 0.0, jerk_ratio = 0.0;
    double jerk_optimum = 0.0;  ///< The jerk-limited duration at beta = 0 (time-optimal along the same path).
    double ms = 0.0, jerk_ms = 0.0;
    std::string check;
  };
  std::vector<JerkRow> jerk_rows_;
  Status JerkSection();
  Status TrackingSection();

  Status TableOne();
  Status FigureFive();
  Status MethodRows(const Example& ex, double beta, Table& table, MethodsRun& run);
  Status MethodsFigure(const MethodsRun& run);
  Status PollardSection(const Example& ex, const MethodsRun& run);
  Status FigureSix();
  Status FigureSeven();
  Status Hello();

  PaperArgs a_;
  std::ostringstream md_;
  std::string fig_dir_, traj_dir_;
  int checked_ = 0, passed_ = 0;
  std::vector<std::string> rendered_;
};

}  // namespace sketchmimic::paper
