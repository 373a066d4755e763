// Initial placement of the proppant discs in the channel (§2 of the seed paper):
// "either distributed randomly with uniform spatial distribution (for c <= 0.4) or form
// square lattice (for c > 0.4)", with c = pi R^2 N_p / L^2.
//
//  * random: random sequential addition, deterministic from the generator: each disc
//    tries uniform centres in the allowed strip until it keeps a distance >= 2R + gap to
//    every placed disc (minimum image along x); gives up after `max_attempts` tries in
//    total and throws suspension::Error saying how many discs it placed.
//  * lattice: a square lattice of n x n sites, n = ceil(sqrt(N_p)), pitch L/n along x
//    (periodic) and rows at (j + 1/2) L/n across; when N_p < n^2 the empty sites are
//    chosen at random (so realisations differ). Throws if the pitch is below 2R + gap or
//    the outer rows come closer to a wall than the clearance.
//  * packed (issue 12; the paper has no such placement): random dense configurations at
//    any c the discs can reach, by compression: uniform random centres in the allowed
//    strip (overlaps allowed), then the required centre distance d = 2R + gap is grown
//    from 0.5 d to d in steps of 0.5% (a Lubachevsky-Stillinger-like growth, with the
//    dynamics replaced by overlap removal): at each step, sweeps over all pairs push every
//    overlapping pair apart symmetrically along its centre line to the current distance
//    (+1e-4 relative; Gauss-Seidel, fixed order) and clamp the centres into the strip,
//    until no pair is closer than the current distance; then 500 sweeps of hard-disc
//    Monte Carlo at the final size open the contacts the compression left (every disc at
//    exactly d from a neighbour) into an equilibrium configuration. Deterministic from the generator;
//    different seeds give different configurations. Throws suspension::Error naming the
//    fraction of d reached when a step does not converge within its sweep budget (the
//    discs jam below the target: lower c, the gap or the wall clearance).
// Wall clearance: every centre keeps R + clearance from the walls y = 0 and y = L.
#pragma once

#include <suspension/particles/channel_box.hpp>
#include <suspension/particles/random.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace suspension::rigid {

enum class Placement { random, lattice, automatic, packed };
// "random", "lattice", "auto", "packed".
Placement placement_from_name(const std::string& name);
std::string placement_name(Placement p);
// automatic -> random for c <= 0.4, lattice above (the paper's rule).
Placement resolve_placement(Placement p, double concentration);

struct DiscCentre {
  double x = 0, y = 0;
};

struct PlacementRule {
  double radius = 1;          // R
  double gap = 0;             // minimum surface-to-surface distance between discs
  double wall_clearance = 0;  // minimum distance between a disc surface and a wall plane
  std::int64_t max_attempts = 2'000'000;  // random placement: total tries
};

std::vector<DiscCentre> place_random(const particles::ChannelBox& box, std::size_t count,
                                     const PlacementRule& rule, particles::Random& random);
std::vector<DiscCentre> place_lattice(const particles::ChannelBox& box, std::size_t count,
                                      const PlacementRule& rule, particles::Random& random);
std::vector<DiscCentre> place_packed(const particles::ChannelBox& box, std::size_t count,
                                     const PlacementRule& rule, particles::Random& random);
// The placement `p` (resolved for `concentration`) of `count` discs: the one dispatch both
// engines use.
std::vector<DiscCentre> place_discs(Placement p, double concentration, const particles::ChannelBox& box,
                                    std::size_t count, const PlacementRule& rule, particles::Random& random);
// Smallest centre distance (minimum image in x) of a set of discs; +inf for < 2 discs.
double minimum_centre_distance(const particles::ChannelBox& box, const std::vector<double>& x,
                               const std::vector<double>& y);

}  // namespace suspension::rigid
