// Data-parallel loops on a small process-wide pool of worker threads.
//
// Stage 1 spends its time in loops over collocation points (kinematics,
// Jacobians, the clearance term's distances), each point independent of the
// others. ParallelFor hands out chunks of such a loop to the pool's threads
// and its caller as each becomes free (points do not cost the same). Which
// thread gets which point varies from run to run: a caller that keeps each
// item's result and combines them in item order gets the same result on
// every run and with any thread count.
//
// One loop at a time uses the pool: a loop started while another holds it
// (a second solve, a loop inside a loop) runs on its caller alone, so a
// caller never waits for the pool and nothing can deadlock.
#pragma once

#include <algorithm>
#include <atomic>
#include <functional>
#include <memory>
#include <vector>

namespace sketchmimic {

/// The threads a ParallelFor may use, the caller's included (>= 1). The
/// default is std::thread::hardware_concurrency() capped at 8, or the
/// SKETCHMIMIC_THREADS environment variable where set to 1..64.
int SolverThreads();
/// Sets it (clamped to 1..64); 1 runs every loop on its caller. Takes effect
/// for the next loop; call it between solves.
void SetSolverThreads(int threads);

/// The most slots a ParallelFor can hand out.
inline constexpr int kMaxSolverThreads = 64;

/// The ranges a loop over n items would be split into now: SolverThreads(),
/// fewer so that each gets at least min_per_thread items, at least 1. Size
/// per-slot scratch with it and pass it to ParallelFor.
int ParallelSlots(int n, int min_per_thread);

/// Calls body(begin, end, slot) over chunks that cover [0, n) once each, by
/// up to `slots` threads (slot 0 the caller; calls with one slot never
/// overlap), and returns when all are done: the number of slots used,
/// `slots`, or 1 (body(0, n, 0) on the caller) when the pool is busy with
/// another loop. body must not throw.
int ParallelFor(int n, int slots, const std::function<void(int begin, int end, int slot)>& body);

/// A loop that runs in parallel only where that gains: handing out a loop
/// costs ~2 us with the workers spinning and ~20 us to wake a sleeping one,
/// so a loop that takes less than kMinParallelSeconds on one thread stays on
/// its caller.
/// It remembers how long its last run took (its threads' time added up) and
/// decides the next run's split from that; the first run is on one thread.
class ParallelLoop {
 public:
  static constexpr double kMinParallelSeconds = 1e-4;
  /// The slots the next Run over n items will use (size per-slot scratch with it).
  int Slots(int n) const;
  /// ParallelFor(n, slots, body), timed; slots as Slots(n) returned.
  int Run(int n, int slots, const std::function<void(int begin, int end, int slot)>& body);

 private:
  double serial_seconds_ = 0.0;  ///< The last run's duration times the threads it used.
};

/// item(i, slot) for every i in [0, n), run by `loop` with one workspace per
/// thread: `slots` grows to the slots the run uses, each new one made by
/// make(). False if an item returned false (items after it in its chunk, and
/// in chunks not yet started, are then skipped).
template <typename Slot, typename Make, typename Item>
bool ForEachItem(ParallelLoop& loop, int n, std::vector<std::unique_ptr<Slot>>& slots, Make&& make, Item&& item) {
  const int want = loop.Slots(n);
  while (static_cast<int>(slots.size()) < want) slots.push_back(make());
  std::atomic<bool> ok{true};
  loop.Run(n, want, [&](int begin, int end, int slot) {
    Slot& workspace = *slots[static_cast<size_t>(slot)];
    for (int i = begin; i < end && ok.load(std::memory_order_relaxed); ++i) {
      if (!item(i, workspace)) ok.store(false, std::memory_order_relaxed);
    }
  });
  return ok.load();
}

/// Items [0, n) in consecutive ranges of `range` (the last one shorter), for
/// loops whose results are kept per range and merged in order afterwards so
/// that they do not depend on the thread count (the 1 kHz checks).
inline int RangeCount(int n, int range) { return n > 0 ? (n + range - 1) / range : 0; }

/// body(begin, end, r, workspace) for every range r of RangeCount(n, range)
/// on the solver's threads, one workspace per thread made by make() (a
/// std::unique_ptr). body must not throw.
template <typename Make, typename Body>
void ForEachRange(int n, int range, Make&& make, Body&& body) {
  const int ranges = RangeCount(n, range), slots = ParallelSlots(ranges, 1);
  std::vector<decltype(make())> workspace;
  for (int i = 0; i < slots; ++i) workspace.push_back(make());
  ParallelFor(ranges, slots, [&](int first, int last, int slot) {
    auto& w = *workspace[static_cast<size_t>(slot)];
    for (int r = first; r < last; ++r) body(r * range, std::min(n, (r + 1) * range), r, w);
  });
}

}  // namespace sketchmimic
