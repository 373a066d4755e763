// The profile across the channel, accumulated in blocks of consecutive samples so that
// the steady profile can be formed after the fact from the blocks that lie in the steady
// window (the steady state is detected at the end, on the v_av series), and its error
// estimated from the block-to-block scatter.
#pragma once

#include <suspension/engine/simulation.hpp>
#include <suspension/io/hdf5.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace suspension::channel {

// The steady profile: per bin, the mean over the steady window and its standard error.
struct SteadyProfile {
  std::vector<double> y;                       // bin centres, model length
  std::vector<double> vx, vx_stderr;           // mean x-velocity, model length/time
  std::vector<double> temperature, temperature_stderr;  // thermal kinetic energy per particle
  std::vector<double> particles;               // mean fluid particles per bin per sample
  std::vector<double> vx_variance;             // variance of single-particle vx in the bin
  std::vector<double> particle_samples;        // particle-samples in the bin (sum of counts)
  std::int64_t blocks = 0;                     // blocks averaged
  std::int64_t samples = 0;                    // samples averaged
  // Per bin, the block means of vx and temperature (blocks x bins, row-major) for the
  // error estimate; blocks with an empty bin hold NaN there.
  std::vector<double> block_vx, block_temperature;
};

class ProfileAccumulator {
 public:
  static constexpr std::int64_t default_block_samples = 50;

  ProfileAccumulator() = default;
  ProfileAccumulator(double length, int bins, std::int64_t block_samples = default_block_samples);

  // The bins the method adds the current sample to; call end_sample() after each sample.
  ProfileBins& current() { return current_; }
  void end_sample(std::int64_t sample_index);

  int bins() const { return bins_; }
  double length() const { return length_; }
  std::int64_t complete_blocks() const { return static_cast<std::int64_t>(block_first_.size()); }

  // Mean over the blocks that start at or after `first_sample` (the partial block at
  // the end included in the mean, not in the block list used for errors).
  SteadyProfile steady(std::int64_t first_sample) const;

  // Complete accumulator state (checkpoint), bit-exact.
  void write(h5::File& file, const std::string& group) const;
  static ProfileAccumulator read(const h5::File& file, const std::string& group);

 private:
  void clear_current();
  // f(name, dataset) for each array of the state, in the order of the checkpoint
  // (Self: const or not, for write and read).
  template <class Self, class F>
  static void for_each_array(Self& a, F&& f) {
    f("current_count", a.current_.count);
    f("current_sum_vx", a.current_.sum_vx);
    f("current_sum_vx2", a.current_.sum_vx2);
    f("current_sum_thermal", a.current_.sum_thermal);
    f("block_first", a.block_first_);
    f("block_samples", a.block_samples_count_);
    f("count", a.count_);
    f("sum_vx", a.sum_vx_);
    f("sum_vx2", a.sum_vx2_);
    f("sum_thermal", a.sum_thermal_);
  }
  double length_ = 1;
  int bins_ = 0;
  std::int64_t block_samples_ = default_block_samples;
  ProfileBins current_;
  std::int64_t current_first_ = -1;  // sample index of the first sample in current_
  std::int64_t current_samples_ = 0;
  std::vector<std::int64_t> block_first_, block_samples_count_;
  std::vector<double> count_, sum_vx_, sum_vx2_, sum_thermal_;  // blocks x bins
};

}  // namespace suspension::channel
