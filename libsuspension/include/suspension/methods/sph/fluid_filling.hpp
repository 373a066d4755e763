// Filling the free space of the channel with the right amount of SPH fluid (§2.2: "The
// remaining space is filled by fluid particles forming perfect square lattice").
//
// The SPH fluid is nearly incompressible, so its final density is set by how many fluid
// particles the free space holds: (L^2 - N_p pi (R + a0/2)^2) / a0^2 at rho0 = m/a0^2 (a
// disc, like a wall, takes the space up to half a spacing beyond its outer ring). Simply
// removing the lattice sites within R + a of a disc centre (a site closer to the ring than
// ~a meets the steep core of (6)) leaves too few: after the equilibration the fluid would
// sit 5% (R = 10 a, c = 0.3) to 9% (R = 4 a) below rho0, at c = 0.6 far more, and its
// dynamic viscosity nu rho with it, biasing mu_s(c)/mu_s(0) by as much. So the lattice
// sites are removed only within R + a0/2 (the capacity's own radius), and the sites
// between R + a0/2 and R + 0.9 a0 are moved radially out to R + 0.9 a0 (where (6) is
// still mild, |F| < 2 f); a moved site that lands within 0.9 a0 of another disc's ring,
// 0.6 a0 of a kept site or 0.4 a0 of a wall plane is dropped. Where the gaps between discs
// are too narrow to hold their share (c = 0.6), a lattice up to 10% finer is laid
// (fluid_at_rest_density). The equilibration (rho_ref = 0.8 times the density of the
// lattice laid, then raised) relaxes the crowded first layer.
#pragma once

#include <suspension/particles/channel_box.hpp>
#include <suspension/particles/channel_lattice.hpp>
#include <suspension/particles/random.hpp>
#include <suspension/rigid/placement.hpp>

#include <cstdint>
#include <vector>

namespace suspension::sph {

// Fluid particles the free space holds at rho0: (L^2 - N_p pi (R + a0/2)^2) / a0^2.
std::int64_t fluid_capacity(double length, double spacing, double radius, std::size_t discs);

// The sites of `lattice` that keep a distance >= `exclusion` from every disc centre
// (minimum image along x): the plain removal.
std::vector<particles::LatticeSite> free_lattice_sites(const particles::ChannelBox& box,
                                                       const std::vector<particles::LatticeSite>& lattice,
                                                       double exclusion,
                                                       const std::vector<rigid::DiscCentre>& discs);

// The removal within R + a0/2 and the radial push to R + 0.9 a0 described above.
std::vector<particles::LatticeSite> fill_free_space(const particles::ChannelBox& box,
                                                    const std::vector<particles::LatticeSite>& lattice,
                                                    double spacing, double radius,
                                                    const std::vector<rigid::DiscCentre>& discs);

// fill_free_space on the n x n lattice of spacing a0 = L/n, or, if that holds fewer than
// fluid_capacity (narrow gaps between discs), on the lattice of n' <= 1.1 n columns whose
// count comes closest. Without discs: the n x n lattice.
struct FluidLattice {
  int columns = 0;  // n' (spacing L / n')
  std::vector<particles::LatticeSite> sites;
};
FluidLattice fluid_at_rest_density(const particles::ChannelBox& box, int columns, double spacing, double radius,
                                   const std::vector<rigid::DiscCentre>& discs);

// The disordered start (`fluid_start: random`, README "Disordered start"): the fluid sites
// (the pure channel's n x n lattice) moved by hard-disc Monte Carlo at the diameter
// `min_distance` (uniform trial moves in a square of side 2 delta, rejected if the moved
// site comes closer than min_distance to another site or than min_distance / 2 to a wall
// plane y = 0, L; delta adapted towards 40% acceptance, as rigid's packed placement), `sweeps`
// sweeps in a fixed order, from `random`. The count and so the density stay; no two sites end
// closer than min_distance if none started so (the lattice: a0 > min_distance). Periodic
// along x (box.minimum_image), sites wrapped into [0, L).
// The random start's diameter (a0) and sweeps: hard discs of 0.8 a0 at the lattice's density
// cover 0.503 of the area, below the hard-disc freezing fraction 0.70, so their equilibrium
// is a fluid; 400 sweeps carry the sites 1.4 a0 rms from their lattice sites (README "Disordered start").
constexpr double random_start_diameter = 0.8;
constexpr int random_start_sweeps = 400;
struct MeltedFluid {
  std::vector<particles::LatticeSite> sites;
  double rms_displacement = 0;  // from the start sites (unwrapped), over all sites
  double acceptance = 0;        // of the last sweep
};
MeltedFluid melt_fluid(const particles::ChannelBox& box, std::vector<particles::LatticeSite> sites,
                       double min_distance, int sweeps, particles::Random& random);

}  // namespace suspension::sph
