// Fig. 1 of the seed paper: the ring-particle representation of a proppant disc.
#include <suspension/core/error.hpp>
#include <suspension/rigid/disc_shape.hpp>

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>

namespace suspension::rigid {

DiscShape make_disc_shape(double radius, double spacing, double density, double ring_offset) {
  const double ring_radius = radius + ring_offset;
  if (!(spacing > 0) || !(ring_radius > 2 * spacing) || !(radius > 0) || !(density > 0)) {
    throw Error("disc shape: need spacing a > 0, ring radius R + ring_offset > 2a and density > 0 (got R = " +
                std::to_string(radius) + ", ring_offset = " + std::to_string(ring_offset) +
                ", a = " + std::to_string(spacing) + ", density = " + std::to_string(density) + ")");
  }
  DiscShape shape;
  shape.radius = radius;
  shape.ring_radius = ring_radius;
  shape.mass = density * std::numbers::pi * radius * radius;
  shape.inertia = 0.5 * shape.mass * radius * radius;
  const double two_pi = 2 * std::numbers::pi;
  auto ring = [&](double r) {
    const int count = static_cast<int>(std::lround(two_pi * r / spacing));
    for (int k = 0; k < count; ++k) {
      const double phi = two_pi * k / count;
      shape.offset_x.push_back(r * std::cos(phi));
      shape.offset_y.push_back(r * std::sin(phi));
    }
    return count;
  };
  shape.outer = ring(ring_radius);
  shape.inner = ring(ring_radius - spacing);
  for (int k = -1; k <= 1; ++k) {
    shape.offset_x.push_back(k * spacing);
    shape.offset_y.push_back(0.0);
  }
  return shape;
}

void check_disc_geometry(const std::string& file, const std::string& radius_key, double radius_over_length,
                         const std::string& ring_offset_key, double ring_offset, double radius,
                         double ring_radius, double spacing, double length) {
  if (!(radius > 2.0 * spacing)) {
    throw InputError(file, radius_key, std::to_string(radius_over_length),
                     "R/L > 2a/L = " + std::to_string(2.0 * spacing / length),
                     "gives discs too small for two rings of particles");
  }
  if (!(ring_radius > 2.0 * spacing)) {
    std::ostringstream allowed;
    allowed << "(" << 2.0 - radius / spacing << ", 2] (the outer ring R + ring_offset a must exceed 2a; R = "
            << radius / spacing << " a at this resolution)";
    throw InputError(file, ring_offset_key, std::to_string(ring_offset), allowed.str(),
                     "leaves no room for the inner ring");
  }
}

}  // namespace suspension::rigid
