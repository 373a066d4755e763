// The time series a run samples every `sample_interval` steps (/series in the result
// file): the quantities of channel::Sample, the step, and the wall and CPU seconds of
// computing up to the sample (for the error-against-run-time report; the CPU seconds are
// what the run cost when it shared the machine; NaN in samples of files written before
// the CPU time was recorded).
#pragma once

#include <suspension/engine/simulation.hpp>
#include <suspension/io/hdf5.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace suspension::channel {

struct Series {
  std::vector<std::int64_t> step;
  std::vector<double> time, wall_time, cpu_time, v_av, kinetic_energy, potential_energy, temperature,
      momentum_x, momentum_y;

  std::size_t size() const { return step.size(); }
  void append(std::int64_t step_count, double wall_seconds, double cpu_seconds, const Sample& sample);
  // Datasets group + "/step", "/time", ... with units attributes.
  void write(h5::File& file, const std::string& group) const;
  static Series read(const h5::File& file, const std::string& group);
};

}  // namespace suspension::channel
