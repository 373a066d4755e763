// Per-chunk scalar buffers for the SPH density and wall passes, reduced in a fixed order
// (the same determinism rule as particles::ForceAccumulator: the result depends on the
// chunk count, i.e. the thread count of the run, never on scheduling).
#pragma once

#include <cstddef>
#include <vector>

namespace suspension::sph {

class ScalarAccumulator {
 public:
  // n values per field, `fields` fields, `chunks` chunks; all zero.
  void reset(std::size_t n, int fields, int chunks);
  int chunks() const { return chunks_; }
  std::size_t size() const { return n_; }
  double* data(int chunk, int field) {
    return buffers_[static_cast<std::size_t>(chunk * fields_ + field)].data();
  }
  // out[i] = sum over chunks 0, 1, ... of field `field` (out is resized and overwritten).
  void reduce(int field, std::vector<double>& out, int threads) const;

 private:
  int chunks_ = 1, fields_ = 1;
  std::size_t n_ = 0;
  std::vector<std::vector<double>> buffers_;
};

}  // namespace suspension::sph
