// Work sharing inside one OpenMP parallel region (the PD step runs a whole advance()
// in one region; see src/methods/pd/README.md "Performance").
//
// Work is cut into `chunks` fixed pieces (the run's thread count), never into "whatever
// the team is": chunk c is done by thread c mod team size, so a piece of work and the
// floating-point order inside it depend only on the chunk count (determinism rule),
// and the code is correct for any team size, also for a team of one outside a region
// (orphaned `omp for/single/barrier` then bind to that one thread).
#pragma once

#include <omp.h>

#include <atomic>
#include <cstdlib>
#include <cstddef>
#include <utility>

namespace suspension::particles {

// Elements [first, second) of chunk c of n elements cut into `chunks` equal pieces.
inline std::pair<std::size_t, std::size_t> chunk_range(std::size_t n, int c, int chunks) {
  const auto m = static_cast<std::size_t>(chunks);
  const auto k = static_cast<std::size_t>(c);
  return {n * k / m, n * (k + 1) / m};
}

// f(c) for every chunk c of `chunks` that belongs to the calling thread.
template <class F>
void for_own_chunks(int chunks, F&& f) {
  const int size = omp_get_num_threads();
  for (int c = omp_get_thread_num(); c < chunks; c += size) f(c);
}

// A double on its own cache line (per-chunk partial results written by different threads).
struct alignas(64) PaddedDouble {
  double value = 0;
};

// A barrier for a team of `size` threads that spins only briefly (~10 us), then sleeps
// in the kernel (futex, through std::atomic::wait). libgomp's barriers spin much longer
// before sleeping (GOMP_SPINCOUNT): on a machine shared with other processes a thread
// that waits for a descheduled partner then burns the core the partner could run on; a
// 2-thread PD step took 5x longer than with OMP_WAIT_POLICY=passive (measured, load ~8
// on 2 cores). With the short spin a barrier on an idle machine, where the partner
// arrives within microseconds, still needs no system call.
class TeamBarrier {
 public:
  explicit TeamBarrier(int size = 1) : size_(size) {}
  void wait() noexcept {
    const unsigned generation = generation_.load(std::memory_order_acquire);
    if (arrived_.fetch_add(1, std::memory_order_acq_rel) + 1 == size_) {
      arrived_.store(0, std::memory_order_relaxed);
      generation_.fetch_add(1, std::memory_order_release);
      generation_.notify_all();
      return;
    }
    for (int k = 0; k < spins; ++k) {
      if (generation_.load(std::memory_order_acquire) != generation) return;
#if defined(__x86_64__) || defined(__i386__)
      __builtin_ia32_pause();
#endif
    }
    while (generation_.load(std::memory_order_acquire) == generation) generation_.wait(generation, std::memory_order_acquire);
  }
  // Pause instructions before sleeping (~10 us; tuning: environment variable
  // SUSPENSION_BARRIER_SPINS). Measured at load 8 on 2 cores, N = 1e4, 2 threads:
  // 0 / 200 / 2000 / 20000 spins gave 9.7e6 / 9.1e6 / 6.9e6 / 1.9e6 particle-steps/s.
  static inline const int spins = [] {
    const char* text = std::getenv("SUSPENSION_BARRIER_SPINS");
    return text ? std::atoi(text) : 300;
  }();

 private:
  int size_;
  alignas(64) std::atomic<int> arrived_{0};
  alignas(64) std::atomic<unsigned> generation_{0};
};

// The barrier that team_barrier() uses on this thread (nullptr: an OpenMP barrier).
inline thread_local TeamBarrier* current_team_barrier = nullptr;

// Installs `barrier` for the calling thread for the lifetime of the scope.
class TeamBarrierScope {
 public:
  explicit TeamBarrierScope(TeamBarrier& barrier) : previous_(current_team_barrier) { current_team_barrier = &barrier; }
  ~TeamBarrierScope() { current_team_barrier = previous_; }
  TeamBarrierScope(const TeamBarrierScope&) = delete;
  TeamBarrierScope& operator=(const TeamBarrierScope&) = delete;

 private:
  TeamBarrier* previous_;
};

// A barrier of the current team (a no-op for a team of one outside a region).
inline void team_barrier() {
  if (TeamBarrier* b = current_team_barrier) {
    b->wait();
  } else {
#pragma omp barrier
  }
}

// f() on thread 0 of the team, then a barrier (as `omp single`).
template <class F>
void team_single(F&& f) {
  if (omp_get_thread_num() == 0) f();
  team_barrier();
}

}  // namespace suspension::particles
