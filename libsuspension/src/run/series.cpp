#include "series.hpp"

#include <suspension/core/error.hpp>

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

namespace {

// The sampled quantities besides the step: member, dataset name, units.
struct Column {
  std::vector<double> Series::*member;
  const char* name;
  const char* units;
};
const Column columns[] = {
    {&Series::time, "time", "model time"},
    {&Series::wall_time, "wall_time", "s (wall clock of computing, all segments)"},
    {&Series::cpu_time, "cpu_time",
     "s (CPU time of computing, all segments: the run's thread at 1 thread, else the process)"},
    {&Series::v_av, "v_av", "model length/time"},
    {&Series::kinetic_energy, "kinetic_energy", "model energy"},
    {&Series::potential_energy, "potential_energy", "model energy"},
    {&Series::temperature, "temperature", "model energy (thermal kinetic energy per fluid particle)"},
    {&Series::momentum_x, "momentum_x", "model mass length/time"},
    {&Series::momentum_y, "momentum_y", "model mass length/time"},
};

}  // namespace

void Series::write(h5::File& file, const std::string& group) const {
  file.write(group + "/step", step, "steps");
  for (const auto& c : columns) file.write(group + "/" + c.name, this->*c.member, c.units);
}

Series Series::read(const h5::File& file, const std::string& group) {
  Series s;
  s.step = file.read_ints(group + "/step");
  for (const auto& c : columns) {
    const std::string path = group + "/" + c.name;
    // Files written before the CPU time was recorded: NaN (unknown) for their samples.
    if (c.member == &Series::cpu_time && !file.exists(path)) {
      s.cpu_time.assign(s.step.size(), std::numeric_limits<double>::quiet_NaN());
      continue;
    }
    s.*c.member = file.read_doubles(path);
    if ((s.*c.member).size() != s.step.size()) {
      throw Error(file.path().string() + ": the datasets of " + group + " differ in length");
    }
  }
  return s;
}

}  // namespace suspension::channel
