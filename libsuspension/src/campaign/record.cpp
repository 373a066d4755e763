// Reading a run's record from its result file (record.hpp).
#include <suspension/campaign/record.hpp>
#include <suspension/analysis/viscosity.hpp>
#include <suspension/core/error.hpp>
#include <suspension/io/hdf5.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>

namespace suspension::campaign {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

double scalar_or_nan(const h5::File& f, const std::string& path) {
  return f.exists(path) ? f.read_scalar(path) : nan;
}

// The record's members read from the scalars /result/<name> of a result file (NaN when a
// file has none: older files, runs without discs). Layout: src/run/README.md.
const std::pair<double RunRecord::*, const char*> result_scalars[] = {
    {&RunRecord::viscosity, "viscosity"},
    {&RunRecord::viscosity_stderr, "viscosity_stderr"},
    {&RunRecord::viscosity_profile, "viscosity_profile"},
    {&RunRecord::viscosity_profile_stderr, "viscosity_profile_stderr"},
    {&RunRecord::v_av, "v_av"},
    {&RunRecord::v_av_stderr, "v_av_stderr"},
    {&RunRecord::density, "density"},
    {&RunRecord::temperature, "temperature"},
    {&RunRecord::temperature_stderr, "temperature_stderr"},
    {&RunRecord::reynolds, "reynolds_number"},
    {&RunRecord::steady_start_time, "steady_start_time"},
    {&RunRecord::steady_start_wall, "steady_start_wall_time"},
    {&RunRecord::relaxation_time, "relaxation_time"},
    {&RunRecord::correlation_time, "correlation_time"},
    {&RunRecord::effective_samples, "effective_samples"},
    {&RunRecord::nominal_concentration, "concentration"},
    {&RunRecord::effective_concentration, "effective_concentration"},
    {&RunRecord::effective_concentration_stderr, "effective_concentration_stderr"},
    {&RunRecord::hydrodynamic_radius, "hydrodynamic_radius"},
    {&RunRecord::hydrodynamic_radius_stderr, "hydrodynamic_radius_stderr"},
    {&RunRecord::shear_weight, "shear_weight"},
    {&RunRecord::shear_weight_stderr, "shear_weight_stderr"},
    {&RunRecord::einstein_mu_r, "einstein_mu_r"},
};

void check_format(const h5::File& f, const std::filesystem::path& result) {
  if (!f.has_attribute("/", "format") || f.attribute_string("/", "format") != "suspension-channel-result") {
    throw Error(result.string() + " is not a result file of 'suspension run'");
  }
}

// Index of the first sample of the steady window (the sample whose time is the recorded
// steady_start_time; 0 when the run has none).
std::size_t steady_start_index(const std::vector<double>& time, double start_time) {
  if (!std::isfinite(start_time)) return 0;
  const auto it = std::lower_bound(time.begin(), time.end(), start_time);
  return static_cast<std::size_t>(it - time.begin());
}

}  // namespace

RunRecord record_of(const RunSpec& spec) {
  RunRecord r;
  r.index = spec.index;
  r.group = spec.group;
  r.method = spec.method;
  r.file = spec.file;
  r.label = spec.label;
  r.concentration = spec.concentration;
  r.realization = spec.realization;
  r.seed = spec.seed;
  return r;
}

RunRecord read_run_record(const std::filesystem::path& result, const RunSpec& spec) {
  RunRecord r = record_of(spec);

  const auto f = h5::File::open_read(result);
  check_format(f, result);
  r.status = f.read_string("/status");
  r.message = f.attribute_string("/status", "message");
  r.steps = f.attribute_int("/status", "step");
  for (const auto& [member, name] : result_scalars) r.*member = scalar_or_nan(f, std::string("/result/") + name);
  const double samples = scalar_or_nan(f, "/result/steady_samples");
  r.steady_samples = std::isfinite(samples) ? static_cast<std::int64_t>(samples) : 0;
  if (f.exists("/result")) {
    r.steady = f.attribute_int("/result", "steady_state_reliable") != 0;
    r.error_reliable = f.attribute_int("/result", "error_reliable") != 0;
  }
  const std::string ch = "/parameters/channel";
  r.body_force = f.attribute_double(ch, "body_force");
  r.length = f.attribute_double(ch, "length");
  r.fluid_particles = f.attribute_int(ch, "fluid_particles");
  r.discs = f.attribute_int(ch, "discs");
  r.time_step = f.attribute_double(ch, "time_step");
  if (!std::isfinite(r.density)) r.density = f.attribute_double(ch, "density");
  r.wall_seconds = f.read_scalar("/performance/wall_seconds");
  r.threads = static_cast<int>(f.attribute_int("/performance", "threads"));
  r.segments = f.attribute_int("/performance", "segments");

  if (r.discs == 0 && !std::isfinite(r.effective_concentration)) r.effective_concentration = 0.0;

  if (f.exists("/result/correlation_time_estimate")) {
    // The run applied the flux-mode floor itself (ChannelConstants::flux_mode_floor): its
    // correlation_time and errors are already the floored ones.
    r.correlation_time_estimate = f.read_scalar("/result/correlation_time_estimate");
    r.correlation_time_hydrodynamic = scalar_or_nan(f, "/result/correlation_time_floor");
    r.error_scale = scalar_or_nan(f, "/result/error_scale");
  } else {
    apply_hydrodynamic_floor(r);  // a result file of a binary before the run-side floor
  }

  const auto time = f.read_doubles("/series/time");
  const auto v = f.read_doubles("/series/v_av");
  r.simulated_time = time.empty() ? 0.0 : time.back();
  const std::size_t start = steady_start_index(time, r.steady_start_time);
  r.first_half = r.second_half = r.half_stderr = nan;
  if (start + 4 <= v.size()) {
    const std::size_t middle = start + (v.size() - start) / 2;
    double s1 = 0, s2 = 0;
    for (std::size_t i = start; i < middle; ++i) s1 += v[i];
    for (std::size_t i = middle; i < v.size(); ++i) s2 += v[i];
    s1 /= static_cast<double>(middle - start);
    s2 /= static_cast<double>(v.size() - middle);
    const double scale = r.density * r.body_force * r.length * r.length / 12.0;  // eq. (5)
    r.first_half = scale / s1;
    r.second_half = scale / s2;
    r.half_stderr = std::sqrt(2.0) * r.viscosity_stderr;
  }
  if (start < v.size()) {
    double sum = 0, sum2 = 0;
    r.v_av_min = r.v_av_max = v[start];
    for (std::size_t i = start; i < v.size(); ++i) {
      sum += v[i];
      r.v_av_min = std::min(r.v_av_min, v[i]);
      r.v_av_max = std::max(r.v_av_max, v[i]);
    }
    const double n = static_cast<double>(v.size() - start);
    const double mean = sum / n;
    for (std::size_t i = start; i < v.size(); ++i) sum2 += (v[i] - mean) * (v[i] - mean);
    r.v_av_std = n > 1 ? std::sqrt(sum2 / (n - 1)) : nan;
  } else {
    r.v_av_std = r.v_av_min = r.v_av_max = nan;
  }
  judge_run(r, spec.min_window, spec.require_steady);
  return r;
}

void apply_hydrodynamic_floor(RunRecord& r) {
  // The run-side floor's function (analysis::flux_mode_correlation_floor), on the values the
  // file stores; without a finite positive estimate the correlation time stays (NaN: such a
  // run is not accepted, judge_run).
  r.correlation_time_estimate = r.correlation_time;
  const auto f = analysis::flux_mode_correlation_floor(r.density, r.length, r.viscosity, r.correlation_time);
  r.correlation_time_hydrodynamic = f.floor;
  r.error_scale = f.error_scale;
  if (!(f.error_scale > 1)) return;
  const double estimate = r.correlation_time;
  r.correlation_time = f.time;
  // The errors grow as sqrt(tau_int), the effective samples T / (2 tau_int) fall as 1 / tau_int.
  r.viscosity_stderr *= r.error_scale;
  r.v_av_stderr *= r.error_scale;
  r.effective_samples /= f.time / estimate;
}

void judge_run(RunRecord& r, double min_window, bool require_steady) {
  r.window_correlation_times = std::isfinite(r.correlation_time) && r.correlation_time > 0
                                   ? (r.simulated_time - r.steady_start_time) / r.correlation_time
                                   : nan;
  r.rejection.clear();
  if (r.status != "finished") {
    r.rejection = "not finished (" + r.status + ")";
  } else if (!std::isfinite(r.viscosity) || !(r.viscosity > 0) || !std::isfinite(r.viscosity_stderr)) {
    r.rejection = "no viscosity";
  } else if (require_steady && !r.steady) {
    r.rejection = "steady state not reliable";
  } else if (!(r.window_correlation_times >= min_window)) {
    char b[96];
    std::snprintf(b, sizeof b, "window %.1f tau_int < %.0f", r.window_correlation_times, min_window);
    r.rejection = b;
  }
  r.accepted = r.rejection.empty();
}

std::int64_t continuation_steps(const RunRecord& r, std::int64_t max_steps, double min_window) {
  if (r.accepted || r.status != "finished" || max_steps <= r.steps || !(r.time_step > 0)) return 0;
  // Steady but short: the window must reach min_window tau_int (tau_int itself grows with
  // a longer series, hence 25% more); not steady: twice the run. At least 25% more steps.
  double target = 2.0 * static_cast<double>(r.steps);
  if (r.steady && std::isfinite(r.correlation_time) && r.correlation_time > 0) {
    target = (r.steady_start_time + 1.25 * min_window * r.correlation_time) / r.time_step;
  }
  target = std::max(target, 1.25 * static_cast<double>(r.steps));
  return std::min(max_steps, static_cast<std::int64_t>(std::ceil(target)));
}

SteadySeries read_steady_series(const std::filesystem::path& result) {
  const auto f = h5::File::open_read(result);
  check_format(f, result);
  SteadySeries s;
  const auto time = f.read_doubles("/series/time");
  const auto wall = f.read_doubles("/series/wall_time");
  const auto v = f.read_doubles("/series/v_av");
  const std::size_t start = steady_start_index(time, scalar_or_nan(f, "/result/steady_start_time"));
  if (start >= v.size()) throw Error(result.string() + ": no steady window in /series");
  s.v_av.assign(v.begin() + static_cast<std::ptrdiff_t>(start), v.end());
  s.wall_before = wall[start];
  const double steady_wall = wall.back() - wall[start];
  s.wall_per_sample = s.v_av.size() > 1 ? steady_wall / static_cast<double>(s.v_av.size() - 1) : 0.0;
  const std::string ch = "/parameters/channel";
  s.density = f.attribute_double(ch, "density");
  s.body_force = f.attribute_double(ch, "body_force");
  s.length = f.attribute_double(ch, "length");
  return s;
}

}  // namespace suspension::campaign
