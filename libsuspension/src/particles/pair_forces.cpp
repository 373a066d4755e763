// Per-chunk force buffers (see pair_forces.hpp).
#include <suspension/particles/pair_forces.hpp>

#include <algorithm>

namespace suspension::particles {

void ForceAccumulator::reset(std::size_t n, int chunks) {
  chunks_ = chunks < 1 ? 1 : chunks;
  n_ = n;
  fx_.resize(static_cast<std::size_t>(chunks_));
  fy_.resize(static_cast<std::size_t>(chunks_));
#pragma omp parallel num_threads(chunks_) if (chunks_ > 1)
  {
    for (int t = omp_get_thread_num(); t < chunks_; t += omp_get_num_threads()) {
      auto& bx = fx_[static_cast<std::size_t>(t)];
      auto& by = fy_[static_cast<std::size_t>(t)];
      if (bx.size() != n) {
        bx.assign(n, 0.0);
        by.assign(n, 0.0);
      } else {
        std::fill(bx.begin(), bx.end(), 0.0);
        std::fill(by.begin(), by.end(), 0.0);
      }
    }
  }
}

void ForceAccumulator::resize(std::size_t n) {
  if (fx_.size() != static_cast<std::size_t>(chunks_)) {
    fx_.resize(static_cast<std::size_t>(chunks_));
    fy_.resize(static_cast<std::size_t>(chunks_));
  }
  n_ = n;
  for (auto& b : fx_) b.resize(n);
  for (auto& b : fy_) b.resize(n);
}

void ForceAccumulator::reduce(std::vector<double>& fx, std::vector<double>& fy) const {
  fx.resize(n_);
  fy.resize(n_);
  const long n = static_cast<long>(n_);
#pragma omp parallel for schedule(static) num_threads(chunks_) if (chunks_ > 1)
  for (long i = 0; i < n; ++i) {
    const auto u = static_cast<std::size_t>(i);
    reduce_one(u, fx[u], fy[u]);
  }
}

}  // namespace suspension::particles
