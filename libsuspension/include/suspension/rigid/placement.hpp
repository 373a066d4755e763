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
// Wall clearance: every centre keeps R + clearance from the walls y = 0 and y = L.
#pragma once

#include <suspension/particles/channel_box.hpp>
#include <suspension/particles/random.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace suspension::rigid {

enum class Placement { random, lattice, automatic };
// "random", "lattice", "auto".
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
// Smallest centre distance (minimum image in x) of a set of discs; +inf for < 2 discs.
double minimum_centre_distance(const particles::ChannelBox& box, const std::vector<double>& x,
                               const std::vector<double>& y);

}  // namespace suspension::rigid
