// Per-chunk scalar buffers (see accumulator.hpp).
#include <suspension/methods/sph/accumulator.hpp>

#include <omp.h>

#include <algorithm>

namespace suspension::sph {

void ScalarAccumulator::reset(std::size_t n, int fields, int chunks) {
  chunks_ = chunks < 1 ? 1 : chunks;
  fields_ = fields < 1 ? 1 : fields;
  n_ = n;
  buffers_.resize(static_cast<std::size_t>(chunks_ * fields_));
  const int count = chunks_ * fields_;
#pragma omp parallel for schedule(static) num_threads(chunks_)
  for (int b = 0; b < count; ++b) {
    auto& buffer = buffers_[static_cast<std::size_t>(b)];
    if (buffer.size() != n) {
      buffer.assign(n, 0.0);
    } else {
      std::fill(buffer.begin(), buffer.end(), 0.0);
    }
  }
}

void ScalarAccumulator::reduce(int field, std::vector<double>& out, int threads) const {
  out.resize(n_);
  const long n = static_cast<long>(n_);
#pragma omp parallel for schedule(static) num_threads(threads < 1 ? 1 : threads)
  for (long i = 0; i < n; ++i) {
    const auto u = static_cast<std::size_t>(i);
    double sum = buffers_[static_cast<std::size_t>(field)][u];
    for (int t = 1; t < chunks_; ++t) sum += buffers_[static_cast<std::size_t>(t * fields_ + field)][u];
    out[u] = sum;
  }
}

}  // namespace suspension::sph
