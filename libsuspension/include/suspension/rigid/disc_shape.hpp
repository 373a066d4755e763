// A proppant particle as a rigid set of ring particles (the seed paper, Fig. 1):
//  * an outer ring of n_out = round(2 pi R_r / a) particles at radius R_r (spacing ~ a),
//  * an inner ring of n_in = round(2 pi (R_r - a) / a) particles at radius R_r - a,
//    where R_r = R + ring_offset (the paper: ring_offset = 0, the outer ring at R; issue 12:
//    ring_offset = -a/2 puts the disc's surface, half a spacing outside the ring, at R),
//  * three central particles on a line, (-a, 0), (0, 0), (a, 0), marking the orientation.
// The rigid body has the mass and moment of inertia of a solid disc of radius R and
// density rho_p: m_p = rho_p pi R^2, Theta_p = m_p R^2 / 2 (the members carry no mass of
// their own; they only transmit forces, eq. (7)).
// Offsets are in the body frame (angle 0), relative to the centre of mass (the shape is
// symmetric, so the centre of the rings is the centre of mass).
#pragma once

#include <string>
#include <vector>

namespace suspension::rigid {

struct DiscShape {
  double radius = 0;          // R (nominal: mass, inertia, c = pi R^2 N_p / L^2)
  double ring_radius = 0;     // R_r = R + ring_offset: radius of the outer ring
  double mass = 0;            // m_p
  double inertia = 0;         // Theta_p about the centre
  int outer = 0, inner = 0;   // ring counts (the 3 central particles come last)
  std::vector<double> offset_x, offset_y;  // member offsets, body frame
  int members() const { return static_cast<int>(offset_x.size()); }
};

// R + ring_offset > 2a (so that the inner ring exists and stays outside the central
// particles), a > 0, density > 0. Throws suspension::Error otherwise. `ring_offset` is a
// length (model units), not a multiple of a.
DiscShape make_disc_shape(double radius, double spacing, double density, double ring_offset = 0.0);

// The scene-level form of the same conditions, for the PD and SPH scene readers: with
// discs, R > 2a (key `radius_key`, value R/L) and R_r = R + ring_offset a > 2a (key
// `ring_offset_key`); throws InputError naming `file`, the key, the value and the allowed
// range. `radius`, `ring_radius`, `spacing` and `length` are lengths (model units).
void check_disc_geometry(const std::string& file, const std::string& radius_key, double radius_over_length,
                         const std::string& ring_offset_key, double ring_offset, double radius,
                         double ring_radius, double spacing, double length);

}  // namespace suspension::rigid
