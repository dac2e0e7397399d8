// sketchmimic_stroke_bench: solve speed on strokes nobody tuned for (issue 13).
//
// Reads bench/strokes/strokes.json (written by bench/strokes/make_strokes.py)
// and solves every stroke as a new user would: the CLI's default settings
// (alpha 1e-8, beta 1, gamma 0.01, the default control-point count), jerk
// limits on, the floor and self-collision checked. For each stroke it times
// the full solve (median of --repetitions fresh solvers) and a beta/gamma
// re-tune (median of --retunes, alternating two settings as a slider does),
// and records stage 1's iterations and whether it hit its cap, stage 2's
// refinement rounds, the collision rounds, the fit and whether the result
// passed the 1 kHz checks. Then, per robot: median, 95th percentile and worst.
//
// --drawing also replays each stroke as the editor fits it while it is drawn
// (SimulateDrawing): stage 1 on the growing stroke whenever the worker is
// free, each fit grown from the one before, then the full solve at release.
// It reports the release-to-result latency (the wait for a fit still running
// at release plus the final solve) and the fit against the cold solve's.
//
// --simulate replays each certified cold solve in MuJoCo (stroke_replay.hpp).
// --toppra times each cold solve's path time-optimally (beta = 0, no jerk
// limits, torque limits on) and compares the duration with an independent
// TOPP-RA on a 4000-point grid (bench/reference/toppra_reference.hpp); ours is
// certified by the dense 1 kHz check, the reference only at its grid points.
//
// --trace FILE appends, per stroke, stage 1's objective at each iteration of
// its first solve (all collision rounds in order) as a JSON line.
//
// --no-coarse-start starts stage 2's cold solves from their guess rather than
// from the coarser grids' solution (timing/solvers/coarse_start.hpp), to compare.
//
//   build/bin/sketchmimic_stroke_bench [--robot planar4] [--repetitions 3]
//                                      [--markdown docs/strokes_bench.md] [--trace FILE]
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/parallel.hpp"
#include "io/collision_io.hpp"
#include "io/robot_loader.hpp"
#include "io/sketch_io.hpp"
#include "solve/drawing_fit.hpp"
#include "solve/sketch_solver.hpp"
#include "reference/toppra_reference.hpp"
#include "stroke_replay.hpp"

namespace sketchmimic {
namespace {

using Clock = std::chrono::steady_clock;

struct Row {
  std::string name, kind, robot;
  bool reachable = true;
  int control_points = 0;
  double full_ms = 0.0, stage1_ms = 0.0, stage2_ms = 0.0, retune_ms = 0.0;
  int stage1_iterations = 0, stage2_iterations = 0;
  SolveDiagnostics::StageTwoProfile stage2;  ///< Field-wise medians over the full solves.
  SolveDiagnostics::StageTwoProfile retune2;  ///< The same over the re-tunes.
  int retune_iterations = 0;              ///< Stage-2 iterations of the re-tunes (median).
  bool stage1_capped = false;
  int refinements = 0, collision_rounds = 0;
  double rms = 0.0, duration = 0.0;
  bool feasible = false, clear = false, said_out_of_reach = false, said_too_few = false;
  // --drawing
  double drawn_latency_ms = NAN, drawn_rms = NAN, drawn_stage1_ms = NAN, drawn_stage2_ms = NAN;
  // The editor's preview at release (SketchSolver::Preview): of the last fit
  // while drawing (--drawing), and of a cold solve's path (stage 1 + preview).
  double drawn_preview_ms = NAN, preview_ms = NAN;
  int drawn_fits = 0, drawn_cold_fits = 0, drawn_stage1_iterations = 0;
  bool drawn_feasible = false;
  // --trace: stage 1's objective at each iteration of the first solve (every round).
  std::vector<double> stage1_trace;
  ReplayFigures replay;  // --simulate
  // --toppra
  double toppra_ratio = NAN;
  bool toppra_certified = false;
  std::string error;
};

double Median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// The nearest-rank 95th percentile.
double Percentile95(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const size_t rank = static_cast<size_t>(std::ceil(0.95 * v.size()));
  return v[std::max<size_t>(rank, 1) - 1];
}

double Ms(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

struct RobotSetup {
  std::shared_ptr<const RobotModel> model;
  std::shared_ptr<const CollisionWorld> world;
};

Expected<RobotSetup> LoadSetup(const std::string& urdf, bool collisions) {
  RobotSetup s;
  auto model = LoadRobot(urdf);
  if (!model.ok()) return model.status();
  s.model = *model;
  if (!collisions) return s;
  std::vector<std::string> warnings;
  auto shapes = LoadRobotCollisionShapes(*s.model, &warnings);
  if (!shapes.ok()) return shapes.status();
  auto pairs = LoadCollisionPairsFor(*s.model, *shapes, &warnings);
  if (!pairs.ok()) return pairs.status();
  CollisionSettings setup;  // self and the floor, as the editor checks by default
  auto world = SceneCollisionWorld(*s.model, *shapes, *pairs, setup);
  if (!world.ok()) return world.status();
  s.world = *world;
  return s;
}

// The strokes as drawn up to `seconds` after their first sample.
std::vector<MimicTarget> Prefix(const std::vector<MimicTarget>& targets, double seconds) {
  std::vector<MimicTarget> out = targets;
  for (MimicTarget& t : out) t.stroke = SketchUntil(t.stroke, seconds);
  return out;
}

// Stage 1 on the growing strokes whenever the (simulated) worker is free: a
// fit that starts at sketch time t and takes d ms lets the next start at
// t + max(d, one 60 Hz frame). At release (the strokes' end) the editor's
// solve stops a fit still running (as here: a timer stops it then) and grows
// from the last one finished.
void SimulateDrawing(const std::vector<MimicTarget>& targets, const RobotSetup& setup, const SolveOptions& options,
                     Row& row) {
  constexpr double kFirstFit = 0.2, kFrame = 1.0 / 60.0;  // s of stroke before the first fit (as the editor); one frame
  double end = 0.0;
  for (const MimicTarget& t : targets) end = std::max(end, t.stroke.duration());
  DrawingFit fit;
  for (double t = kFirstFit; t < end;) {
    StopSource release;
    std::mutex m;
    std::condition_variable cv;
    bool done = false;
    std::thread timer([&] {
      std::unique_lock<std::mutex> lock(m);
      if (!cv.wait_for(lock, std::chrono::duration<double>(end - t), [&] { return done; })) release.RequestStop();
    });
    const auto t0 = Clock::now();
    fit.Update(setup.model, Prefix(targets, t), options, release.token()).ok();  // a failed fit keeps the one before
    const double ms = Ms(t0, Clock::now());
    {
      std::lock_guard<std::mutex> lock(m);
      done = true;
    }
    cv.notify_all();
    timer.join();
    t += std::max(1e-3 * ms, kFrame);
  }
  row.drawn_fits = fit.fits();
  row.drawn_cold_fits = fit.cold_fits();
  // As the editor's worker does at release: a preview of the last fit, then
  // the solve grown from it (which previews its own path too).
  const auto t0 = Clock::now();
  if (fit.Preview(options).ok()) row.drawn_preview_ms = Ms(t0, Clock::now());
  auto solver = fit.Finish(setup.model, targets, options);
  if (!solver.ok()) return;
  const PathReadyCallback path_ready = [&](const SketchSolver& s) { (void)s.Preview(options); };
  auto result = (*solver)->Solve(options, {}, {}, path_ready);
  if (!result.ok()) return;
  row.drawn_latency_ms = Ms(t0, Clock::now());
  row.drawn_rms = std::sqrt(result->metrics.geometric_mse);
  row.drawn_stage1_ms = result->metrics.diagnostics.geometric_ms;
  row.drawn_stage2_ms = result->metrics.diagnostics.timing_ms;
  row.drawn_stage1_iterations = result->metrics.diagnostics.geometric_iterations;
  row.drawn_feasible = result->metrics.feasible && result->metrics.collision_free();
}

// beta = 0 on the cold solve's path against TOPP-RA on a 4000-point grid.
void CompareWithToppra(const RobotSetup& setup, const SketchSolver& solver, const JointPath& path, Row& row) {
  TimingOptions options;
  options.beta = 0.0;
  options.gamma = 1.0;
  options.jerk_limits = false;
  const SketchParameterization& param = solver.parameterization();
  const int k = DefaultTimingSegments(param.duration(), path.basis.num_control_points());
  auto timing = TimingSolver::Create(setup.model, path, MakeSketchTiming(param, k), options);
  if (!timing.ok()) return;
  auto ours = (*timing)->Solve(0.0, 1.0);
  const testing::ToppraResult reference = testing::ToppraTimeOptimal(*setup.model, path, 4000, true);
  if (!ours.ok() || !reference.feasible) return;
  row.toppra_ratio = ours->scaling.duration() / reference.duration;
  row.toppra_certified = ours->feasible;
}

// What every stroke is run with (the command line's).
struct RunSettings {
  int repetitions = 3, retunes = 5;
  bool drawing = false, toppra = false, simulate = false;
  bool coarse_start = true;  ///< TimingOptions::coarse_start (--no-coarse-start: off, for A/B runs).
};

Row Run(const nlohmann::json& stroke, const std::string& root, const RobotSetup& setup, const RunSettings& run) {
  Row row;
  row.name = stroke.at("name");
  row.kind = stroke.at("kind");
  row.reachable = stroke.value("reachable", true);
  std::vector<MimicTarget> targets;
  for (const auto& p : stroke.at("points")) {
    auto link = setup.model->FindLink(p.at("link").get<std::string>());
    auto sketch = ReadSketchCsv(root + "/bench/strokes/" + p.at("sketch").get<std::string>());
    if (!link || !sketch.ok()) {
      row.error = !link ? "unknown link" : sketch.status().message();
      return row;
    }
    const auto& o = p.at("offset");
    targets.push_back(MimicTarget{RobotPoint{*link, Eigen::Vector3d(o[0], o[1], o[2])}, *sketch, 1.0});
  }
  SolveOptions options;  // the CLI's defaults
  options.geometric.alpha = 1e-8;
  options.geometric.collision = setup.world;
  options.timing.beta = 1.0;
  options.timing.gamma = 0.01;
  options.timing.coarse_start = run.coarse_start;
  std::vector<double> full, stage1, stage2, retune;
  std::vector<SolveDiagnostics::StageTwoProfile> profiles, retune_profiles;
  std::vector<double> retune_its;
  std::unique_ptr<SketchSolver> kept;
  for (int r = 0; r < run.repetitions; ++r) {
    const auto t0 = Clock::now();
    auto solver = SketchSolver::Create(setup.model, targets);
    if (!solver.ok()) {
      row.error = solver.status().message();
      return row;
    }
    std::vector<double> trace;
    const ProgressCallback record = [&](const ProgressReport& p) {
      if (p.stage == SolveStage::kGeometric && p.detail.empty()) trace.push_back(p.objective);
    };
    auto result = (*solver)->Solve(options, r == 0 ? record : ProgressCallback{});
    const auto t1 = Clock::now();
    if (r == 0) row.stage1_trace = std::move(trace);
    if (!result.ok()) {
      row.error = result.status().message();
      return row;
    }
    full.push_back(Ms(t0, t1));
    const SolveMetrics& m = result->metrics;
    stage1.push_back(m.diagnostics.geometric_ms);
    stage2.push_back(m.diagnostics.timing_ms);
    profiles.push_back(m.diagnostics.stage2);
    row.stage1_iterations = m.diagnostics.geometric_iterations;
    row.stage2_iterations = m.diagnostics.timing_iterations;
    row.stage1_capped = m.diagnostics.geometric_status == PathFitStatus::kIterationLimit;
    row.refinements = m.diagnostics.timing_refinements;
    row.collision_rounds = m.diagnostics.collision_refinements;
    row.rms = std::sqrt(m.geometric_mse);
    row.duration = m.duration;
    row.feasible = m.feasible;
    row.clear = m.collision_free();
    row.said_out_of_reach = row.said_too_few = false;
    for (const auto& w : m.warnings) {
      if (w.find("out of reach") != std::string::npos) row.said_out_of_reach = true;
      if (w.find("too few for this stroke") != std::string::npos) row.said_too_few = true;
    }
    row.control_points = m.control_points;
    if (run.toppra && r == 0) CompareWithToppra(setup, **solver, result->trajectory.path, row);
    if (run.simulate && r == 0 && m.feasible && m.collision_free()) {
      row.replay = ReplayInMujoco(*setup.model, setup.world.get(), targets, result->trajectory);
    }
    kept = std::move(*solver);
  }
  for (int k = 0; k < run.retunes; ++k) {
    SolveOptions o = options;
    o.timing.beta = (k % 2) ? 1.0 : 1.5;
    o.timing.gamma = (k % 2) ? 0.01 : 0.02;
    const auto t0 = Clock::now();
    auto result = kept->Solve(o);
    const auto t1 = Clock::now();
    if (!result.ok()) {
      row.error = "re-tune: " + result.status().message();
      return row;
    }
    retune.push_back(Ms(t0, t1));
    retune_profiles.push_back(result->metrics.diagnostics.stage2);
    retune_its.push_back(result->metrics.diagnostics.timing_iterations);
  }
  {
    const auto t0 = Clock::now();
    if (kept->Preview(options).ok()) row.preview_ms = Ms(t0, Clock::now());
  }
  if (run.drawing) SimulateDrawing(targets, setup, options, row);
  row.full_ms = Median(full);
  row.stage1_ms = Median(stage1);
  row.stage2_ms = Median(stage2);
  row.retune_ms = Median(retune);
  const auto median_of = [](const std::vector<SolveDiagnostics::StageTwoProfile>& of,
                             double SolveDiagnostics::StageTwoProfile::*field) {
    std::vector<double> v;
    for (const auto& p : of) v.push_back(p.*field);
    return Median(v);
  };
  using P = SolveDiagnostics::StageTwoProfile;
  for (double P::*field : {&P::setup, &P::rounds, &P::check, &P::certificate, &P::clearance, &P::refit, &P::finish}) {
    row.stage2.*field = median_of(profiles, field);
    row.retune2.*field = median_of(retune_profiles, field);
  }
  row.retune_iterations = static_cast<int>(Median(retune_its));
  return row;
}

std::string Fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// One robot's summary line set, as markdown.
std::string Summary(const std::string& robot, const std::vector<Row>& rows) {
  std::vector<double> full, retune, s1, s2, its, preview;
  int no_preview = 0;
  int capped = 0, refine_le1 = 0, feasible = 0, clear = 0, ok = 0, false_reach = 0, rounds = 0;
  for (const Row& r : rows) {
    if (!r.error.empty()) continue;
    ++ok;
    full.push_back(r.full_ms);
    retune.push_back(r.retune_ms);
    s1.push_back(r.stage1_ms);
    s2.push_back(r.stage2_ms);
    its.push_back(r.stage1_iterations);
    if (!std::isnan(r.preview_ms)) preview.push_back(r.stage1_ms + r.preview_ms);
    else ++no_preview;
    capped += r.stage1_capped;
    refine_le1 += r.refinements <= 1;
    feasible += r.feasible;
    clear += r.clear;
    rounds += r.collision_rounds > 0;
    false_reach += r.reachable && r.said_out_of_reach;
  }
  std::ostringstream o;
  auto three = [&](const std::vector<double>& v) {
    return Fmt("%.1f", Median(v)) + " / " + Fmt("%.1f", Percentile95(v)) + " / " +
           Fmt("%.1f", v.empty() ? NAN : *std::max_element(v.begin(), v.end()));
  };
  o << "| " << robot << " | " << ok << "/" << rows.size() << " | " << three(full) << " | " << three(retune)
    << " | " << Fmt("%.1f", Median(s1)) << " / " << Fmt("%.1f", Median(s2)) << " | " << three(preview) << (no_preview ? " (" + std::to_string(no_preview) + " failed)" : std::string()) << " | "
    << Fmt("%.0f", Median(its))
    << " (" << capped << " capped) | " << refine_le1 << "/" << ok << " | " << rounds << " | " << feasible << "/"
    << ok << " feasible, " << clear << "/" << ok << " clear | " << false_reach << " |\n";
  return o.str();
}

// Where stage 2 goes, per robot: medians over the strokes of each part, of
// the full solves or (retune) of the beta/gamma re-tunes.
std::string ProfileSummary(const std::string& robot, const std::vector<Row>& rows, bool retune) {
  using P = SolveDiagnostics::StageTwoProfile;
  const std::vector<double P::*> fields = {&P::setup, &P::rounds, &P::check, &P::certificate,
                                           &P::clearance, &P::refit, &P::finish};
  std::ostringstream o;
  o << "| " << robot;
  std::vector<double> total, its;
  for (const Row& r : rows) {
    if (!r.error.empty()) continue;
    total.push_back(retune ? r.retune_ms : r.stage2_ms);
    its.push_back(retune ? r.retune_iterations : r.stage2_iterations);
  }
  for (double P::*field : fields) {
    std::vector<double> v;
    for (const Row& r : rows) {
      if (r.error.empty()) v.push_back((retune ? r.retune2 : r.stage2).*field);
    }
    o << " | " << Fmt("%.1f", Median(v));
  }
  o << " | " << Fmt("%.1f", Median(total)) << " | " << Fmt("%.0f", Median(its)) << " |\n";
  return o.str();
}

// Solve while drawing, per robot (--drawing).
std::string DrawingSummary(const std::string& robot, const std::vector<Row>& rows) {
  std::vector<double> latency, speedup, rms_ratio, fits, preview;
  int good = 0, n = 0;
  for (const Row& r : rows) {
    if (!r.error.empty() || std::isnan(r.drawn_latency_ms)) continue;
    ++n;
    latency.push_back(r.drawn_latency_ms);
    if (!std::isnan(r.drawn_preview_ms)) preview.push_back(r.drawn_preview_ms);
    speedup.push_back(r.full_ms / r.drawn_latency_ms);
    rms_ratio.push_back(r.drawn_rms / std::max(r.rms, 1e-9));
    fits.push_back(r.drawn_fits);
    good += r.drawn_feasible;
  }
  const auto worst = [](const std::vector<double>& v) { return v.empty() ? NAN : *std::max_element(v.begin(), v.end()); };
  std::ostringstream o;
  o << "| " << robot << " | " << n << "/" << rows.size() << " | " << Fmt("%.1f", Median(latency)) << " / "
    << Fmt("%.1f", Percentile95(latency)) << " / " << Fmt("%.1f", worst(latency)) << " | " << Fmt("%.1f", Median(preview))
    << " / " << Fmt("%.1f", Percentile95(preview)) << " / " << Fmt("%.1f", worst(preview)) << " | "
    << Fmt("%.2f", Median(speedup)) << "x | " << Fmt("%.3f", Median(rms_ratio)) << " / " << Fmt("%.3f", worst(rms_ratio))
    << " | " << Fmt("%.0f", Median(fits)) << " | " << good << "/" << n << " |\n";
  return o.str();
}

// The verdict column of a stroke's row.
std::string ChecksText(const Row& row) {
  if (!row.error.empty()) return "ERROR " + row.error;
  return std::string(row.feasible ? "feasible" : "INFEASIBLE") + (row.clear ? "" : " COLLIDES") +
         (row.stage1_capped ? " CAPPED" : "") + (row.said_too_few ? " under-resolved" : "") +
         (row.said_out_of_reach ? (row.reachable ? " FALSE-OUT-OF-REACH" : " out-of-reach") : "");
}

// A stroke's line on the terminal (and its TOPP-RA and drawing lines when asked).
void PrintStroke(const std::string& name, const Row& row, const std::string& checks, const RunSettings& run) {
  std::printf("%-34s %-15s %4d %8.1f %8.1f %8.1f %8.1f %5d %4d %4d %9.4f %7.2f %s\n", name.c_str(),
              row.kind.c_str(), row.control_points, row.full_ms, row.stage1_ms, row.stage2_ms, row.retune_ms, row.stage1_iterations, row.refinements,
              row.collision_rounds, row.rms, row.duration, checks.c_str());
  if (run.toppra) {
    if (std::isnan(row.toppra_ratio)) {
      std::printf("%-34s beta = 0: not compared (a solve failed or the reference found no feasible timing)\n", "");
    } else {
      std::printf("%-34s beta = 0: %.5f x TOPP-RA at 4000 points%s\n", "", row.toppra_ratio,
                  row.toppra_certified ? ", passes at 1 kHz" : ", FAILS the 1 kHz check");
    }
  }
  if (run.simulate && row.replay.simulated) std::printf("%-34s %s\n", "", ReplayLine(row.replay).c_str());
  if (run.drawing) {
    std::printf("%-34s drawn: %d fits while drawing (%d cold), release-to-preview %.1f ms, release-to-result %.1f ms "
                "(stage 1 %.1f ms, %d its; stage 2 %.1f ms; cold %.1f ms), RMS %.4f (cold %.4f)%s\n",
                "", row.drawn_fits, row.drawn_cold_fits, row.drawn_preview_ms, row.drawn_latency_ms,
                row.drawn_stage1_ms, row.drawn_stage1_iterations,
                row.drawn_stage2_ms, row.full_ms, row.drawn_rms, row.rms,
                row.drawn_feasible ? "" : " NOT FEASIBLE/CLEAR");
  }
}

// A stroke's row of the markdown table.
std::string CaseRow(const std::string& name, const Row& row, const std::string& checks) {
  std::ostringstream cases;
  cases << "| " << name << " | " << row.kind << " | " << row.control_points << " | " << Fmt("%.1f", row.full_ms) << " | "
        << Fmt("%.1f", row.stage1_ms) << " / " << Fmt("%.1f", row.stage2_ms) << " | " << Fmt("%.1f", row.retune_ms)
        << " | " << row.stage1_iterations << " | " << row.refinements << " | " << row.collision_rounds << " | "
        << Fmt("%.4f", row.rms) << " | " << Fmt("%.2f", row.duration) << " | " << checks << " |\n";
  return cases.str();
}

// beta = 0 against TOPP-RA per robot (--toppra).
std::string ToppraSummary(const std::vector<std::string>& order, std::map<std::string, std::vector<Row>>& by_robot) {
  std::ostringstream summary;
  summary << "\nbeta = 0 against TOPP-RA on a 4000-point grid (jerk limits off, torque limits on):\n\n"
             "| robot | compared | ours / TOPP-RA: median / p95 / worst | ≤ 1.005 | best | passes at 1 kHz |\n"
             "|---|---|---|---|---|---|\n";
  for (const auto& urdf : order) {
    std::vector<double> ratios;
    int within = 0, certified = 0;
    for (const Row& r : by_robot[urdf]) {
      if (std::isnan(r.toppra_ratio)) continue;
      ratios.push_back(r.toppra_ratio);
      within += r.toppra_ratio <= 1.005;
      certified += r.toppra_certified;
    }
    const size_t n = ratios.size();
    summary << "| " << urdf << " | " << n << "/" << by_robot[urdf].size() << " | " << Fmt("%.4f", Median(ratios))
            << " / " << Fmt("%.4f", Percentile95(ratios)) << " / "
            << Fmt("%.4f", n ? *std::max_element(ratios.begin(), ratios.end()) : NAN) << " | " << within << "/" << n
            << " | " << Fmt("%.4f", n ? *std::min_element(ratios.begin(), ratios.end()) : NAN) << " | " << certified
            << "/" << n << " |\n";
  }
  return summary.str();
}

int Main(int argc, char** argv) {
  CLI::App app{"Solve every stroke of bench/strokes/strokes.json and report speed per robot"};
  std::string root = SKETCHMIMIC_SOURCE_DIR, set, robot_filter, markdown, name_filter;
  RunSettings run;
  bool no_collision = false, no_coarse_start = false;
  app.add_option("--root", root, "Repository root");
  app.add_option("--set", set, "Stroke set (default ROOT/bench/strokes/strokes.json)");
  app.add_option("--robot", robot_filter, "Only robots whose URDF path contains this");
  app.add_option("--name", name_filter, "Only strokes whose name contains this");
  app.add_option("--repetitions", run.repetitions, "Full solves per stroke (median)")->check(CLI::PositiveNumber);
  app.add_option("--retunes", run.retunes, "beta/gamma re-tunes per stroke (median)")->check(CLI::PositiveNumber);
  app.add_flag("--no-collision", no_collision, "Check neither the floor nor self-collision");
  app.add_flag("--drawing", run.drawing, "Also replay each stroke as the editor fits it while it is drawn");
  app.add_flag("--toppra", run.toppra, "Also compare beta = 0 on each path with TOPP-RA on a 4000-point grid");
  app.add_flag("--simulate", run.simulate, "Also replay each certified result in MuJoCo, and at twice its speed");
  app.add_flag("--no-coarse-start", no_coarse_start,
               "Start stage 2's cold solves from the guess itself, not from coarser grids (A/B runs)");
  app.add_option("--markdown", markdown, "Also write the tables as markdown here");
  int threads = 0;
  app.add_option("--threads", threads, "Solver threads (default: SKETCHMIMIC_THREADS, else the cores up to 8)")
      ->check(CLI::Range(1, kMaxSolverThreads));
  std::string trace_file;
  app.add_option("--trace", trace_file, "Write stage 1's objective per iteration of each stroke's first solve (JSON lines)");
  CLI11_PARSE(app, argc, argv);
  run.coarse_start = !no_coarse_start;
  if (threads > 0) SetSolverThreads(threads);
  std::printf("solver threads: %d\n", SolverThreads());
  if (set.empty()) set = root + "/bench/strokes/strokes.json";
  std::ifstream in(set);
  if (!in) {
    std::fprintf(stderr, "stroke bench: cannot read %s\n", set.c_str());
    return 2;
  }
  nlohmann::json manifest;
  try {
    manifest = nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "stroke bench: %s: %s\n", set.c_str(), e.what());
    return 2;
  }
  std::map<std::string, RobotSetup> setups;
  std::map<std::string, std::vector<Row>> by_robot;
  std::vector<std::string> order;
  std::ostringstream cases;
  cases << "| stroke | kind | control points | full ms | stage 1 / 2 ms | re-tune ms | stage-1 its | refinements "
           "| collision rounds | RMS (m) | t_f (s) | checks |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  std::printf("%-34s %-15s %4s %8s %8s %8s %8s %5s %4s %4s %9s %7s %s\n", "stroke", "kind", "cps", "full", "stage1",
              "stage2", "retune", "its", "ref", "col", "rms", "t_f", "checks");
  for (const auto& stroke : manifest.at("strokes")) {
    const std::string urdf = stroke.at("robot");
    const std::string name = stroke.at("name");
    if (urdf.find(robot_filter) == std::string::npos || name.find(name_filter) == std::string::npos) continue;
    if (!setups.count(urdf)) {
      auto s = LoadSetup(root + "/" + urdf, !no_collision);
      if (!s.ok()) {
        std::fprintf(stderr, "stroke bench: %s: %s\n", urdf.c_str(), s.status().message().c_str());
        return 1;
      }
      setups[urdf] = *s;
      order.push_back(urdf);
    }
    Row row = Run(stroke, root, setups[urdf], run);
    row.robot = urdf;
    const std::string checks = ChecksText(row);
    PrintStroke(name, row, checks, run);
    std::fflush(stdout);
    if (!trace_file.empty()) {
      std::ofstream trace(trace_file, std::ios::app);
      trace << nlohmann::json{{"robot", urdf}, {"name", name}, {"rms", row.rms}, {"t_f", row.duration},
                              {"f", row.stage1_trace}}.dump()
            << "\n";
    }
    cases << CaseRow(name, row, checks);
    by_robot[urdf].push_back(row);
  }
  std::ostringstream summary;
  summary << "| robot | solved | full solve ms: median / p95 / worst | re-tune ms: median / p95 / worst "
             "| stage 1 / 2 ms (medians) | preview (stage 1 + jerk-free timing) ms: median / p95 / worst "
             "| stage-1 iterations (median) | ≤ 1 refinement round | collision rounds > 0 "
             "| 1 kHz checks | reachable strokes called out of reach |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& urdf : order) summary << Summary(urdf, by_robot[urdf]);
  summary << "\nWhere stage 2 goes (ms, medians over the strokes; setup is outside the stage-2 figure):\n\n"
             "| robot | setup (rows) | solver rounds | dense checks | certificate | clearance 1 kHz | stage-1 refits "
             "| verdict and metrics | stage 2 | stage-2 iterations |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& urdf : order) summary << ProfileSummary(urdf, by_robot[urdf], false);
  summary << "\nWhere a re-tune goes (ms, medians over the strokes; the last columns are the whole re-tune and its "
             "iterations):\n\n"
             "| robot | setup (rows) | solver rounds | dense checks | certificate | clearance 1 kHz | stage-1 refits "
             "| verdict and metrics | re-tune | stage-2 iterations |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& urdf : order) summary << ProfileSummary(urdf, by_robot[urdf], true);
  if (run.toppra) summary << ToppraSummary(order, by_robot);
  if (run.simulate) summary << kReplayTableHeader;
  for (const auto& urdf : run.simulate ? order : std::vector<std::string>{}) {
    std::vector<ReplayFigures> figures;
    for (const Row& r : by_robot[urdf]) figures.push_back(r.replay);
    summary << ReplaySummary(urdf, figures);
  }
  if (run.drawing) {
    summary << "\nSolve while drawing (stage 1 on the growing stroke, the final solve grown from it):\n\n"
               "| robot | replayed | release-to-result ms: median / p95 / worst "
               "| release-to-preview ms: median / p95 / worst | cold full solve / latency (median) "
               "| RMS drawn / cold: median / worst | fits while drawing (median) | feasible and clear |\n"
               "|---|---|---|---|---|---|---|---|\n";
    for (const auto& urdf : order) summary << DrawingSummary(urdf, by_robot[urdf]);
  }
  std::printf("\n%s", summary.str().c_str());
  if (!markdown.empty()) {
    std::ofstream out(markdown);
    out << summary.str() << "\n" << cases.str();
    if (!out) {
      std::fprintf(stderr, "stroke bench: cannot write %s\n", markdown.c_str());
      return 1;
    }
  }
  return 0;
}

}  // namespace
}  // namespace sketchmimic

int main(int argc, char** argv) { return sketchmimic::Main(argc, argv); }
