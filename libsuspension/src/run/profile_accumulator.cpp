#include "profile_accumulator.hpp"

#include <suspension/core/error.hpp>

#include <algorithm>
#include <limits>
#include <type_traits>

namespace suspension::channel {

ProfileAccumulator::ProfileAccumulator(double length, int bins, std::int64_t block_samples)
    : length_(length), bins_(bins), block_samples_(block_samples) {
  current_.length = length;
  current_.bins = bins;
  clear_current();
}

void ProfileAccumulator::clear_current() {
  const auto n = static_cast<std::size_t>(bins_);
  current_.count.assign(n, 0.0);
  current_.sum_vx.assign(n, 0.0);
  current_.sum_vx2.assign(n, 0.0);
  current_.sum_thermal.assign(n, 0.0);
  current_first_ = -1;
  current_samples_ = 0;
}

void ProfileAccumulator::end_sample(std::int64_t sample_index) {
  if (current_first_ < 0) current_first_ = sample_index;
  ++current_samples_;
  if (current_samples_ < block_samples_) return;
  block_first_.push_back(current_first_);
  block_samples_count_.push_back(current_samples_);
  count_.insert(count_.end(), current_.count.begin(), current_.count.end());
  sum_vx_.insert(sum_vx_.end(), current_.sum_vx.begin(), current_.sum_vx.end());
  sum_vx2_.insert(sum_vx2_.end(), current_.sum_vx2.begin(), current_.sum_vx2.end());
  sum_thermal_.insert(sum_thermal_.end(), current_.sum_thermal.begin(), current_.sum_thermal.end());
  clear_current();
}

SteadyProfile ProfileAccumulator::steady(std::int64_t first_sample) const {
  const auto n = static_cast<std::size_t>(bins_);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  SteadyProfile p;
  p.y.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    p.y[i] = (static_cast<double>(i) + 0.5) * length_ / static_cast<double>(bins_);
  }
  std::vector<double> count(n, 0.0), vx(n, 0.0), vx2(n, 0.0), thermal(n, 0.0);
  auto add = [&](const double* c, const double* v, const double* v2, const double* t) {
    for (std::size_t i = 0; i < n; ++i) {
      count[i] += c[i];
      vx[i] += v[i];
      vx2[i] += v2[i];
      thermal[i] += t[i];
    }
  };
  for (std::size_t b = 0; b < block_first_.size(); ++b) {
    if (block_first_[b] < first_sample) continue;
    const double* c = &count_[b * n];
    const double* v = &sum_vx_[b * n];
    const double* t = &sum_thermal_[b * n];
    add(c, v, &sum_vx2_[b * n], t);
    for (std::size_t i = 0; i < n; ++i) {
      p.block_vx.push_back(c[i] > 0 ? v[i] / c[i] : nan);
      p.block_temperature.push_back(c[i] > 0 ? t[i] / c[i] : nan);
    }
    ++p.blocks;
    p.samples += block_samples_count_[b];
  }
  if (current_samples_ > 0 && current_first_ >= first_sample) {
    add(current_.count.data(), current_.sum_vx.data(), current_.sum_vx2.data(), current_.sum_thermal.data());
    p.samples += current_samples_;
  }
  p.vx.assign(n, nan);
  p.temperature.assign(n, nan);
  p.particles.assign(n, 0.0);
  p.vx_stderr.assign(n, nan);
  p.vx_variance.assign(n, nan);
  p.particle_samples = count;
  p.temperature_stderr.assign(n, nan);
  for (std::size_t i = 0; i < n; ++i) {
    if (count[i] > 0) {
      p.vx[i] = vx[i] / count[i];
      p.temperature[i] = thermal[i] / count[i];
      if (count[i] > 1) {
        p.vx_variance[i] = std::max(0.0, (vx2[i] - vx[i] * vx[i] / count[i]) / (count[i] - 1));
      }
    }
    if (p.samples > 0) p.particles[i] = count[i] / static_cast<double>(p.samples);
  }
  return p;
}

void ProfileAccumulator::write(h5::File& file, const std::string& group) const {
  file.create_group(group);
  file.set_attribute(group, "length", length_);
  file.set_attribute(group, "bins", static_cast<std::int64_t>(bins_));
  file.set_attribute(group, "block_samples", block_samples_);
  file.set_attribute(group, "current_first", current_first_);
  file.set_attribute(group, "current_samples", current_samples_);
  for_each_array(*this, [&](const char* name, const auto& values) { file.write(group + "/" + name, values); });
}

ProfileAccumulator ProfileAccumulator::read(const h5::File& file, const std::string& group) {
  ProfileAccumulator a(file.attribute_double(group, "length"),
                       static_cast<int>(file.attribute_int(group, "bins")),
                       file.attribute_int(group, "block_samples"));
  a.current_first_ = file.attribute_int(group, "current_first");
  a.current_samples_ = file.attribute_int(group, "current_samples");
  for_each_array(a, [&](const char* name, auto& values) {
    if constexpr (std::is_same_v<std::remove_reference_t<decltype(values)>, std::vector<double>>) {
      values = file.read_doubles(group + "/" + name);
    } else {
      values = file.read_ints(group + "/" + name);
    }
  });
  const auto n = static_cast<std::size_t>(a.bins_);
  const auto blocks = a.block_first_.size();
  if (a.current_.count.size() != n || a.count_.size() != blocks * n || a.sum_vx_.size() != blocks * n ||
      a.sum_vx2_.size() != blocks * n || a.sum_thermal_.size() != blocks * n ||
      a.block_samples_count_.size() != blocks) {
    throw Error(file.path().string() + ": the profile checkpoint in " + group + " is inconsistent");
  }
  return a;
}

}  // namespace suspension::channel
