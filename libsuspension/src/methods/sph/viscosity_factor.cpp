// Continuum and layered shear factors of the SPH viscous term (see viscosity_factor.hpp).
// Both integrands are smooth on their intervals (G ~ (1 - r/h)^2, no singularity), so a
// composite Simpson rule with 4000 intervals is exact to ~1e-12.
#include <suspension/methods/sph/viscosity_factor.hpp>

#include <cmath>
#include <numbers>

namespace suspension::sph {

namespace {
template <class F>
double simpson(F&& f, double a, double b, int intervals = 4000) {
  const double h = (b - a) / intervals;
  double sum = f(a) + f(b);
  for (int i = 1; i < intervals; ++i) sum += (i % 2 ? 4.0 : 2.0) * f(a + i * h);
  return sum * h / 3.0;
}
// (1 - cos(k y)) * 8 / k^2, and its k -> 0 limit 4 y^2.
double wave_weight(double k, double y) {
  if (k * std::abs(y) < 1e-4) return 4.0 * y * y * (1.0 - k * k * y * y / 12.0);
  return 8.0 * (1.0 - std::cos(k * y)) / (k * k);
}
}  // namespace

double continuum_shear_factor(const SmoothingKernel& kernel, double k, double eps_a2) {
  const double pi = std::numbers::pi;
  auto integrand = [&](double r) {
    if (r <= 0.0) return 0.0;
    const double g = kernel.gradient_over_r(r) * r * r / (r * r + eps_a2);
    const double z = k * r;
    // angular integral of (1 - cos(z sin t)) cos^2 t over [0, 2 pi], times 8/k^2
    double angular;
    if (z < 1e-3) {
      angular = pi * r * r * (1.0 - z * z / 24.0);  // (8/k^2) (pi z^2/8)(1 - z^2/24)
    } else {
      angular = 8.0 * (pi - 2.0 * pi * std::cyl_bessel_j(1.0, z) / z) / (k * k);
    }
    return r * g * angular;
  };
  return simpson(integrand, 0.0, kernel.support());
}

double layered_shear_factor(const SmoothingKernel& kernel, double spacing, double k, double eps_a2) {
  const double h = kernel.support();
  double total = 0.0;
  for (int n = 1; n * spacing < h; ++n) {
    const double y = n * spacing;
    const double half_width = std::sqrt(h * h - y * y);
    auto integrand = [&](double x) {
      const double r2 = x * x + y * y;
      return x * x * kernel.gradient_over_r(std::sqrt(r2)) / r2 * r2 / (r2 + eps_a2);
    };
    // rows at +y and -y, each of line density 1/a0 and volume a0^2 per particle
    total += 2.0 * spacing * wave_weight(k, y) * simpson(integrand, -half_width, half_width);
  }
  return total;
}

}  // namespace suspension::sph
