// Soak: many solves of random strokes in one process, as a long editing
// session would run them; no crash, every result feasible or a clean error,
// and no growth in resident memory. SKETCHMIMIC_SOAK_SOLVES sets the count
// (default 1000; the sanitizer run uses fewer).
#include <gtest/gtest.h>
#include <malloc.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>

#include "solve/sketch_solver.hpp"
#include "support/test_support.hpp"
#include "timing/feasibility.hpp"

namespace sketchmimic {
namespace {

double ResidentMiB() {
  ::malloc_trim(0);
  std::ifstream statm("/proc/self/statm");
  long size = 0, resident = 0;
  statm >> size >> resident;
  return resident * static_cast<double>(::sysconf(_SC_PAGESIZE)) / (1 << 20);
}

// A smooth random stroke in planar4's reach (x-z plane), 1 to 4 s at 60 Hz.
Sketch RandomStroke(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double duration = 1.0 + 3.0 * u(rng);
  const Eigen::Vector3d centre(2.0 + 2.0 * u(rng), 0.0, 0.5 + 2.0 * u(rng));
  double ax[3], az[3], fx[3], fz[3], px[3], pz[3];
  for (int k = 0; k < 3; ++k) {
    ax[k] = 0.6 * u(rng) / (k + 1);
    az[k] = 0.6 * u(rng) / (k + 1);
    fx[k] = (k + 1) * (0.3 + u(rng));
    fz[k] = (k + 1) * (0.3 + u(rng));
    px[k] = 6.28 * u(rng);
    pz[k] = 6.28 * u(rng);
  }
  // Uneven tempo: time runs through a random monotone warp.
  const double warp = 0.8 * u(rng);
  Sketch s;
  s.source = "random stroke";
  const int n = static_cast<int>(duration * 60);
  for (int i = 0; i <= n; ++i) {
    const double t = duration * i / n;
    const double w = t / duration;
    const double phase = 2 * M_PI * (w + warp * std::sin(2 * M_PI * w) / (2 * M_PI));
    Eigen::Vector3d x = centre;
    for (int k = 0; k < 3; ++k) {
      x.x() += ax[k] * std::sin(fx[k] * phase + px[k]);
      x.z() += az[k] * std::sin(fz[k] * phase + pz[k]);
    }
    s.t.push_back(t);
    s.x.push_back(x);
  }
  return s;
}

TEST(Soak, ThousandRandomSolvesWithoutCrashOrMemoryGrowth) {
  const char* env = std::getenv("SKETCHMIMIC_SOAK_SOLVES");
  const int solves = env ? std::max(20, std::atoi(env)) : 1000;
  const int warmup = std::max(10, solves / 10);
  auto model = testing::LoadOrDie(testing::SourcePath("robots/planar4.urdf"));
  const RobotPoint tip{*model->FindLink("tip"), Eigen::Vector3d::Zero()};
  std::mt19937_64 rng(20261214);
  const double alphas[] = {0.0, 1e-8, 1e-6}, betas[] = {0.0, 1.0, 10.0}, gammas[] = {0.01, 0.1};
  double rss_start = 0.0;
  int ok = 0, errors = 0, infeasible = 0;
  for (int i = 0; i < solves; ++i) {
    if (i == warmup) rss_start = ResidentMiB();
    auto solver = SketchSolver::Create(model, {MimicTarget{tip, RandomStroke(rng), 1.0}});
    ASSERT_TRUE(solver.ok()) << solver.status().message();
    SolveOptions o;
    o.geometric.alpha = alphas[rng() % 3];
    o.geometric.control_points = 8 + static_cast<int>(rng() % 17);
    o.timing.beta = betas[rng() % 3];
    o.timing.gamma = gammas[rng() % 2];
    auto r = (*solver)->Solve(o);
    if (!r.ok()) {
      // A clean, named failure is allowed; an internal error is a bug.
      EXPECT_NE(r.status().code(), StatusCode::kInternal) << i << ": " << r.status().message();
      ++errors;
      continue;
    }
    ++ok;
    if (!r->metrics.feasible) {
      ++infeasible;
      ADD_FAILURE() << "solve " << i << " (alpha " << o.geometric.alpha << ", " << o.geometric.control_points
                    << " control points, beta " << o.timing.beta << ", gamma " << o.timing.gamma
                    << ") is not feasible at 1 kHz: " << DescribeRatios(*model, r->metrics.ratios, true)
                    << "; refinements " << r->metrics.diagnostics.timing_refinements;
    }
    // Every tenth: re-tune beta on the same solver (the editor's slider path).
    if (i % 10 == 0) {
      o.timing.beta = o.timing.beta == 0.0 ? 1.0 : 0.0;
      auto retuned = (*solver)->Solve(o);
      EXPECT_TRUE(retuned.ok()) << i << ": " << retuned.status().message();
    }
  }
  const double rss_end = ResidentMiB();
  std::printf("soak: %d solves (%d ok, %d clean errors, %d infeasible); resident memory %.1f MiB after %d solves, "
              "%.1f MiB after %d\n",
              solves, ok, errors, infeasible, rss_start, warmup, rss_end, solves);
  EXPECT_EQ(infeasible, 0);
  EXPECT_GE(ok, solves * 9 / 10);
  // A leak of 5 KiB per solve would show as several MiB here. Under
  // AddressSanitizer freed memory sits in its quarantine, so resident memory
  // says nothing there; LeakSanitizer checks for leaks at exit instead.
#if defined(__SANITIZE_ADDRESS__)
  constexpr bool kAsan = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
  constexpr bool kAsan = true;
#else
  constexpr bool kAsan = false;
#endif
#else
  constexpr bool kAsan = false;
#endif
  if (!kAsan) {
    EXPECT_LT(rss_end - rss_start, 4.0) << "resident memory grew from " << rss_start << " to " << rss_end << " MiB";
  }
}

}  // namespace
}  // namespace sketchmimic
