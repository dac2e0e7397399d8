#include "core/parallel.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <mutex>
#include <thread>
#include <vector>

namespace sketchmimic {

namespace {

int DefaultThreads() {
  if (const char* env = std::getenv("SKETCHMIMIC_THREADS")) {
    char* end = nullptr;
    const long n = std::strtol(env, &end, 10);
    if (end != env && *end == '\0' && n >= 1 && n <= kMaxSolverThreads) return static_cast<int>(n);
  }
  const unsigned hw = std::thread::hardware_concurrency();
  return std::clamp(static_cast<int>(hw == 0 ? 1 : hw), 1, 8);
}

std::atomic<int> g_threads{DefaultThreads()};

// Workers wait for a loop to be posted (generation changes), claim chunks
// of it with the caller until none is left, and count down. Waking a sleeping thread costs ~20 us here, as much as a
// small loop's work, so both sides first spin briefly (a solve posts its
// loops back to back) and only then sleep. The pool lives until the process
// ends (a function-local static pointer, never destroyed), so no loop can
// race a shutdown.
class Pool {
 public:
  static Pool& Get() {
    static Pool* pool = new Pool();
    return *pool;
  }

  // Runs body over `ranges` slots (slot 0 here); false if the pool is busy.
  bool Run(int n, int ranges, const std::function<void(int, int, int)>& body) {
    // A flag, not a mutex: a loop nested on the caller's own thread must see
    // "busy" too (try_lock on a mutex the thread holds is undefined).
    bool idle = false;
    if (!busy_.compare_exchange_strong(idle, true, std::memory_order_acquire)) return false;
    Grow(ranges - 1);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      body_ = &body;
      n_ = n;
      ranges_ = ranges;
      chunk_ = std::max(1, n / (8 * ranges));
      next_.store(0, std::memory_order_relaxed);
      pending_.store(ranges - 1, std::memory_order_relaxed);
      generation_.fetch_add(1, std::memory_order_release);
    }
    wake_.notify_all();
    Share(body, 0);
    if (!SpinUntil([&] { return pending_.load(std::memory_order_acquire) == 0; })) {
      std::unique_lock<std::mutex> lock(mutex_);
      done_.wait(lock, [&] { return pending_.load(std::memory_order_acquire) == 0; });
    }
    busy_.store(false, std::memory_order_release);
    return true;
  }

 private:
  // Claims chunks of the loop until none is left: the points of a path do
  // not cost the same (a hand near the torso for half of the stroke), so
  // fixed halves would leave one thread idle.
  void Share(const std::function<void(int, int, int)>& body, int slot) {
    for (;;) {
      const int begin = next_.fetch_add(chunk_, std::memory_order_relaxed);
      if (begin >= n_) return;
      body(begin, std::min(n_, begin + chunk_), slot);
    }
  }

  // Spins up to ~50 us for done(); false if it did not come.
  template <typename Done>
  static bool SpinUntil(Done&& done) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::microseconds(50);
    for (int k = 0;; ++k) {
      if (done()) return true;
      if ((k & 63) == 63 && std::chrono::steady_clock::now() > until) return false;
    }
  }

  void Grow(int workers) {
    while (workers_ < workers) {
      const int slot = ++workers_;
      std::thread([this, slot] { Work(slot); }).detach();
    }
  }

  void Work(int slot) {
    unsigned long long seen = 0;
    for (;;) {
      const auto posted = [&] { return generation_.load(std::memory_order_acquire) != seen; };
      if (!SpinUntil(posted)) {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait(lock, posted);
      }
      const std::function<void(int, int, int)>* body = nullptr;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        seen = generation_.load(std::memory_order_relaxed);
        if (slot >= ranges_) continue;  // this loop has fewer ranges than workers
        body = body_;
      }
      Share(*body, slot);
      if (pending_.fetch_sub(1, std::memory_order_acq_rel) == 1) {
        std::lock_guard<std::mutex> lock(mutex_);  // the caller may be about to sleep
        done_.notify_one();
      }
    }
  }

  std::atomic<bool> busy_{false};  // a loop is using the pool
  std::mutex mutex_;               // guards body_, n_, ranges_ and the sleeps
  std::condition_variable wake_, done_;
  const std::function<void(int, int, int)>* body_ = nullptr;
  int n_ = 0, ranges_ = 0, chunk_ = 1;  // set before a loop is posted, read while it runs
  std::atomic<int> next_{0};            // the next item no slot has claimed
  std::atomic<int> pending_{0};
  std::atomic<unsigned long long> generation_{0};
  int workers_ = 0;  // only the loop holding busy_ grows it
};

}  // namespace

int SolverThreads() { return g_threads.load(); }

void SetSolverThreads(int threads) { g_threads.store(std::clamp(threads, 1, kMaxSolverThreads)); }

int ParallelSlots(int n, int min_per_thread) {
  return std::clamp(std::min(SolverThreads(), n / std::max(1, min_per_thread)), 1, kMaxSolverThreads);
}

int ParallelLoop::Slots(int n) const {
  return serial_seconds_ >= kMinParallelSeconds ? ParallelSlots(n, 1) : 1;
}

int ParallelLoop::Run(int n, int slots, const std::function<void(int, int, int)>& body) {
  const auto start = std::chrono::steady_clock::now();
  const int used = ParallelFor(n, slots, body);
  serial_seconds_ = used * std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return used;
}

int ParallelFor(int n, int slots, const std::function<void(int, int, int)>& body) {
  if (n <= 0) return 1;
  slots = std::clamp(slots, 1, std::min(n, kMaxSolverThreads));
  if (slots > 1 && Pool::Get().Run(n, slots, body)) return slots;
  body(0, n, 0);
  return 1;
}

}  // namespace sketchmimic
