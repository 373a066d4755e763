// Work sharing inside one OpenMP parallel region (the PD step runs a whole advance()
// in one region; see src/pd/README.md "Performance").
//
// Work is cut into `chunks` fixed pieces (the run's thread count), never into "whatever
// the team is": chunk c is done by thread c mod team size, so a piece of work and the
// floating-point order inside it depend only on the chunk count (determinism rule),
// and the code is correct for any team size, also for a team of one outside a region
// (orphaned `omp for/single/barrier` then bind to that one thread).
#pragma once

#include <omp.h>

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

}  // namespace suspension::particles
