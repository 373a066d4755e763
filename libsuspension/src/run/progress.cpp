// The progress line and the final summary of a run (run.hpp).
#include <suspension/run/run.hpp>

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

namespace suspension::channel {
namespace {

std::string format(const char* fmt, double a) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, fmt, a);
  return buffer;
}

std::string duration(double seconds) {
  if (!(seconds >= 0) || !std::isfinite(seconds)) return "?";
  const auto s = static_cast<long long>(std::llround(seconds));
  char buffer[48];
  if (s >= 86400) {
    std::snprintf(buffer, sizeof buffer, "%lldd%02lldh", s / 86400, (s % 86400) / 3600);
  } else if (s >= 3600) {
    std::snprintf(buffer, sizeof buffer, "%lldh%02lldm", s / 3600, (s % 3600) / 60);
  } else if (s >= 60) {
    std::snprintf(buffer, sizeof buffer, "%lldm%02llds", s / 60, s % 60);
  } else {
    std::snprintf(buffer, sizeof buffer, "%llds", s);
  }
  return buffer;
}

std::string viscosity_text(const Estimates& e, double target) {
  if (!e.steady || !std::isfinite(e.viscosity)) return "mu_s: relaxing";
  std::string text = "mu_s = " + format("%.5g", e.viscosity) + " +- " + format("%.2g", e.viscosity_stderr) +
                     " (" + format("%.2f", 100 * e.relative_error()) + "%";
  if (!e.error_reliable) text += ", error not yet reliable";
  if (target > 0) text += ", target " + format("%.2g", 100 * target) + "%";
  return text + ")";
}

std::string progress_line(const Progress& p) {
  const double percent = p.steps > 0 ? 100.0 * static_cast<double>(p.step) / static_cast<double>(p.steps) : 100.0;
  std::string line = "step " + std::to_string(p.step) + "/" + std::to_string(p.steps) + " (" +
                     format("%.1f", percent) + "%)  t = " + format("%.6g", p.time) + "  " +
                     format("%.4g", p.steps_per_second) + " steps/s";
  if (p.particles > 0) {
    line += " (" + format("%.3g", p.steps_per_second * static_cast<double>(p.particles)) + " particle-steps/s)";
  }
  line += "  ETA " + duration(p.eta_seconds) + "  " + viscosity_text(p.estimates, p.target_error);
  return line;
}

}  // namespace

std::function<void(const Progress&)> stderr_progress() {
  struct State {
    bool terminal = ::isatty(STDERR_FILENO) == 1;
    std::chrono::steady_clock::time_point last_line{};
    std::size_t last_length = 0;
  };
  auto state = std::make_shared<State>();
  return [state](const Progress& p) {
    const auto line = progress_line(p);
    if (state->terminal) {
      // Pad with blanks over a longer previous line; "\r" keeps the cursor on it.
      std::string padded = line;
      if (padded.size() < state->last_length) padded.append(state->last_length - padded.size(), ' ');
      state->last_length = line.size();
      std::fprintf(stderr, "\r%s", padded.c_str());
      if (p.step >= p.steps) std::fputc('\n', stderr);
    } else {
      // A log file gets one line every 10 s (and the last one).
      const auto now = std::chrono::steady_clock::now();
      if (p.step < p.steps && now - state->last_line < std::chrono::seconds(10)) return;
      state->last_line = now;
      std::fprintf(stderr, "%s\n", line.c_str());
    }
    std::fflush(stderr);
  };
}

std::string summary(const RunOutcome& o) {
  const auto& e = o.estimates;
  const double rate = o.wall_seconds > 0 ? static_cast<double>(o.steps) / o.wall_seconds : 0.0;
  std::string s = std::string("run ") + to_string(o.status) + ": " + o.message + "\n";
  s += "  " + std::to_string(o.steps) + " steps in " + duration(o.wall_seconds) + " (" + format("%.4g", rate) +
       " steps/s";
  if (o.particles > 0) s += ", " + format("%.3g", rate * static_cast<double>(o.particles)) + " particle-steps/s";
  s += ")\n";
  if (std::isfinite(e.steady_start_time)) {
    s += "  steady state from t = " + format("%.6g", e.steady_start_time) +
         (e.steady ? "" : " (NOT reliably detected: the run may be too short)") + "; relaxation time " +
         format("%.4g", e.relaxation_time) + (e.relaxation_fit_valid ? "" : " (fit not valid)") + "; " +
         std::to_string(e.steady_samples) + " steady samples, " + format("%.1f", e.effective_samples) +
         " independent\n";
  }
  if (std::isfinite(e.correlation_time)) {
    s += "  tau_int of v_av = " + format("%.4g", e.correlation_time) + " model time";
    if (e.error_scale > 1) {
      s += " (the flux-mode floor rho_s L^2 / (12 mu_s); the blocking estimate " +
           format("%.4g", e.correlation_time_estimate) + " lies below it: errors of v_av, mu_s, Re x " +
           format("%.3g", e.error_scale) + ")";
    } else if (std::isfinite(e.correlation_time_floor)) {
      s += " (blocking; the flux-mode floor is " + format("%.4g", e.correlation_time_floor) + ")";
    }
    s += "\n";
  }
  if (std::isfinite(e.viscosity)) {
    s += "  mu_s (eq. 5)    = " + format("%.6g", e.viscosity) + " +- " + format("%.3g", e.viscosity_stderr) + " (" +
         format("%.2f", 100 * e.viscosity_stderr / e.viscosity) + "%" +
         (e.error_reliable ? "" : ", error NOT reliable: too few blocks") + ")\n";
  }
  if (std::isfinite(e.viscosity_profile)) {
    s += "  mu_s (profile)  = " + format("%.6g", e.viscosity_profile) + " +- " +
         format("%.3g", e.viscosity_profile_stderr) + " (chi2/dof " + format("%.3g", e.profile_fit_chi2) + ")\n";
    if (std::isfinite(e.slip_length)) {
      s += "  slip length b   = " + format("%.4g", e.slip_length) + " +- " + format("%.2g", e.slip_length_stderr) +
           " (model length; mu_s (eq. 5) = mu_s (profile) / (1 + 6 b / L))\n";
    }
  }
  if (std::isfinite(e.density)) {
    s += "  rho_s = " + format("%.6g", e.density) + ", T = " + format("%.6g", e.temperature) + " +- " +
         format("%.2g", e.temperature_stderr) + ", Re = " + format("%.4g", e.reynolds) + " +- " +
         format("%.2g", e.reynolds_stderr) + "\n";
  }
  s += "  result: " + o.result.string() + "\n";
  return s;
}

}  // namespace suspension::channel
