// Per-chunk force buffers (see pair_forces.hpp).
#include <suspension/particles/pair_forces.hpp>

#include <algorithm>

namespace suspension::particles {

void ForceAccumulator::reset(std::size_t n, int chunks) {
  chunks_ = chunks < 1 ? 1 : chunks;
  n_ = n;
  fx_.resize(static_cast<std::size_t>(chunks_));
  fy_.resize(static_cast<std::size_t>(chunks_));
#pragma omp parallel num_threads(chunks_)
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

void ForceAccumulator::reduce(std::vector<double>& fx, std::vector<double>& fy) const {
  fx.resize(n_);
  fy.resize(n_);
  const long n = static_cast<long>(n_);
#pragma omp parallel for schedule(static) num_threads(chunks_)
  for (long i = 0; i < n; ++i) {
    const auto u = static_cast<std::size_t>(i);
    double sx = fx_[0][u], sy = fy_[0][u];
    for (std::size_t t = 1; t < fx_.size(); ++t) {
      sx += fx_[t][u];
      sy += fy_[t][u];
    }
    fx[u] = sx;
    fy[u] = sy;
  }
}

}  // namespace suspension::particles
