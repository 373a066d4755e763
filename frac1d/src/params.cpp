#include <suspension/core/error.hpp>
#include <suspension/frac1d/params.hpp>

#include <cmath>
#include <string>

namespace suspension::frac1d {

bool Params::has_proppant() const {
  for (const auto& s : schedule)
    if (s.concentration > 0.0) return true;
  return false;
}

double Params::front_concentration() const {
  if (bridging_concentration > 0.0) return bridging_concentration;
  for (const auto& s : schedule)
    if (s.concentration > 0.0) return 0.5 * s.concentration;
  return 0.0;
}

void Params::validate() const {
  const auto fail = [](const std::string& what) {
    throw Error("frac1d: invalid parameters: " + what);
  };
  if (!(height > 0) || !(plane_strain_modulus > 0) || !(viscosity > 0))
    fail("height, plane_strain_modulus and viscosity must be > 0");
  if (!(leakoff_coefficient >= 0)) fail("leakoff_coefficient must be >= 0");
  if (schedule.empty()) fail("the schedule needs at least one stage");
  double previous = 0.0;
  for (const auto& s : schedule) {
    if (!(s.until > previous)) fail("stage end times must increase");
    if (!(s.concentration >= 0 && s.concentration < max_concentration))
      fail("stage concentration must be in [0, max_concentration)");
    if (!(s.rate >= 0)) fail("stage rate must be >= 0");
    previous = s.until;
  }
  if (!(schedule.front().rate > 0)) fail("the first stage must inject (rate > 0)");
  if (!closure) fail("no closure");
  if (!(closure->domain_end() > max_concentration))
    fail("the closure must be finite up to max_concentration (regularise it)");
  if (!(proppant_diameter > 0) || !(bridging_factor >= 0) || !(bridging_ramp > 0))
    fail("proppant diameter and bridging ramp must be > 0, the bridging factor >= 0");
  if (!(max_concentration > 0 && max_concentration < 1)) fail("max_concentration in (0, 1)");
  if (cells < 4) fail("at least 4 cells");
  if (!(rtol > 0) || !(atol > 0)) fail("tolerances must be > 0");
  if (!(start_time >= 0 && start_time < schedule.front().until))
    fail("start_time must be in [0, end of the first stage)");
  if (!(closed_width > 0)) fail("closed_width must be > 0");
  for (double t : output_times)
    if (!(t > 0 && t <= end_time())) fail("output times must be in (0, end time]");
}

}  // namespace suspension::frac1d
