// The solver's thread pool: every item once, a fixed split, no deadlock when
// loops nest or race.
#include "core/parallel.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

namespace sketchmimic {
namespace {

class ParallelTest : public testing::Test {
 protected:
  void SetUp() override { saved_ = SolverThreads(); }
  void TearDown() override { SetSolverThreads(saved_); }
  int saved_ = 1;
};

TEST_F(ParallelTest, EveryItemOnceAndEachSlotOnOneThreadAtATime) {
  for (const int threads : {1, 2, 3, 8}) {
    SetSolverThreads(threads);
    for (const int n : {0, 1, 5, 16, 17, 1000}) {
      const int slots = ParallelSlots(n, 4);
      ASSERT_GE(slots, 1);
      ASSERT_LE(slots, threads);
      std::vector<std::atomic<int>> visits(n);
      std::vector<std::atomic<int>> inside(slots);
      std::atomic<bool> overlapped{false};
      const int used = ParallelFor(n, slots, [&](int begin, int end, int slot) {
        ASSERT_LT(slot, slots);
        if (inside[slot]++ != 0) overlapped = true;
        for (int i = begin; i < end; ++i) ++visits[i];
        --inside[slot];
      });
      EXPECT_EQ(used, n == 0 ? 1 : slots) << threads << " threads, n " << n;
      EXPECT_FALSE(overlapped) << "two threads ran one slot";
      for (int i = 0; i < n; ++i) EXPECT_EQ(visits[i].load(), 1) << i;
    }
  }
}

TEST_F(ParallelTest, FewItemsPerThreadStayOnTheCaller) {
  SetSolverThreads(4);
  EXPECT_EQ(ParallelSlots(10, 16), 1);
  EXPECT_EQ(ParallelSlots(40, 16), 2);
  EXPECT_EQ(ParallelSlots(1000, 16), 4);
  SetSolverThreads(1);
  EXPECT_EQ(ParallelSlots(1000, 1), 1);
}

// A loop inside a loop (or a second solve's loop) finds the pool busy and
// runs on its own caller: it finishes, and every item is still done once.
TEST_F(ParallelTest, NestedAndConcurrentLoopsRunOnTheirCallers) {
  SetSolverThreads(2);
  std::atomic<int> inner_items{0}, outer_items{0};
  ParallelFor(4, 2, [&](int begin, int end, int) {
    for (int i = begin; i < end; ++i) {
      ++outer_items;
      const int used = ParallelFor(100, 2, [&](int b, int e, int slot) {
        EXPECT_EQ(slot, 0);
        inner_items += e - b;
      });
      EXPECT_EQ(used, 1);
    }
  });
  EXPECT_EQ(outer_items.load(), 4);
  EXPECT_EQ(inner_items.load(), 400);
  std::atomic<long long> total{0};
  std::vector<std::thread> callers;
  for (int c = 0; c < 4; ++c) {
    callers.emplace_back([&] {
      for (int r = 0; r < 200; ++r) {
        ParallelFor(64, 2, [&](int b, int e, int) {
          for (int i = b; i < e; ++i) total += i;
        });
      }
    });
  }
  for (std::thread& t : callers) t.join();
  EXPECT_EQ(total.load(), 4LL * 200 * (63 * 64 / 2));
}

// Handing out a loop costs more than a short loop gains: a loop stays on its
// caller until a run of it has taken ParallelLoop::kMinParallelSeconds.
TEST_F(ParallelTest, ALoopGoesParallelOnlyOnceItsWorkIsLong) {
  SetSolverThreads(2);
  ParallelLoop loop;
  EXPECT_EQ(loop.Slots(100), 1);  // nothing measured yet
  EXPECT_EQ(loop.Run(100, loop.Slots(100), [](int, int, int) {}), 1);
  EXPECT_EQ(loop.Slots(100), 1);  // microseconds
  loop.Run(100, 1, [](int, int, int) { std::this_thread::sleep_for(std::chrono::milliseconds(3)); });
  EXPECT_EQ(loop.Slots(100), 2);
  EXPECT_EQ(loop.Slots(1), 1);  // one item is one range
  SetSolverThreads(1);
  EXPECT_EQ(loop.Slots(100), 1);
}

}  // namespace
}  // namespace sketchmimic
