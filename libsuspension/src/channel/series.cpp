#include "series.hpp"

#include <suspension/common/error.hpp>

#include <limits>

namespace suspension::channel {

void Series::append(std::int64_t step_count, double wall_seconds, double cpu_seconds, const Sample& sample) {
  step.push_back(step_count);
  time.push_back(sample.time);
  wall_time.push_back(wall_seconds);
  cpu_time.push_back(cpu_seconds);
  v_av.push_back(sample.v_av);
  kinetic_energy.push_back(sample.kinetic_energy);
  potential_energy.push_back(sample.potential_energy);
  temperature.push_back(sample.temperature);
  momentum_x.push_back(sample.momentum_x);
  momentum_y.push_back(sample.momentum_y);
}

void Series::write(h5::File& file, const std::string& group) const {
  file.write(group + "/step", step, "steps");
  file.write(group + "/time", time, "model time");
  file.write(group + "/wall_time", wall_time, "s (wall clock of computing, all segments)");
  file.write(group + "/cpu_time", cpu_time,
             "s (CPU time of computing, all segments: the run's thread at 1 thread, else the process)");
  file.write(group + "/v_av", v_av, "model length/time");
  file.write(group + "/kinetic_energy", kinetic_energy, "model energy");
  file.write(group + "/potential_energy", potential_energy, "model energy");
  file.write(group + "/temperature", temperature, "model energy (thermal kinetic energy per fluid particle)");
  file.write(group + "/momentum_x", momentum_x, "model mass length/time");
  file.write(group + "/momentum_y", momentum_y, "model mass length/time");
}

Series Series::read(const h5::File& file, const std::string& group) {
  Series s;
  s.step = file.read_ints(group + "/step");
  s.time = file.read_doubles(group + "/time");
  s.wall_time = file.read_doubles(group + "/wall_time");
  // Files written before the CPU time was recorded: NaN (unknown) for their samples.
  s.cpu_time = file.exists(group + "/cpu_time")
                   ? file.read_doubles(group + "/cpu_time")
                   : std::vector<double>(s.step.size(), std::numeric_limits<double>::quiet_NaN());
  s.v_av = file.read_doubles(group + "/v_av");
  s.kinetic_energy = file.read_doubles(group + "/kinetic_energy");
  s.potential_energy = file.read_doubles(group + "/potential_energy");
  s.temperature = file.read_doubles(group + "/temperature");
  s.momentum_x = file.read_doubles(group + "/momentum_x");
  s.momentum_y = file.read_doubles(group + "/momentum_y");
  const auto n = s.step.size();
  for (const auto* v : {&s.time, &s.wall_time, &s.cpu_time, &s.v_av, &s.kinetic_energy, &s.potential_energy,
                        &s.temperature, &s.momentum_x, &s.momentum_y}) {
    if (v->size() != n) {
      throw Error(file.path().string() + ": the datasets of " + group + " differ in length");
    }
  }
  return s;
}

}  // namespace suspension::channel
