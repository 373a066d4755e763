// "What c means" (issue 12): the hydrodynamic area of a proppant disc, measured from the
// time-averaged fluid number density around the disc centres, for every run with discs
// and for every method (PD and SPH alike: the driver feeds it their snapshots, so the
// measurement exists once, below both engines).
//
// The estimator (README "Hydrodynamic radius"): the Gibbs dividing radius R_h at which
// the fluid missing inside equals the fluid a sharp disc of radius R_h would displace,
//     pi R_h^2 n_b = integral_0^r_max (n_b - n(r)) 2 pi r dr,
// with n(r) the fluid number density at distance r from a disc centre and n_b the bulk
// density of the same run. Pooled over discs and samples:
//  * every fluid particle (and every point of a ghost grid, see below) is assigned to its
//    nearest disc centre (the Voronoi cell of the disc; all discs have the same radius),
//    and binned by its distance r from it if r < r_max = ring + window a;
//  * points within `wall_band` of a wall plane (y < band or y > L - band) are left out:
//    the fluid layered against the wall rows is not the disc's;
//  * the accessible area of each radial bin (inside the disc's own Voronoi cell, out of
//    the wall bands) is measured with a ghost grid: a square grid of spacing h (default
//    a/2) with a random offset per measurement (a hash of the sample index, so the
//    simulation's own random numbers are never touched), binned exactly like the fluid;
//    so g(r) = N_fluid(bin) / (n_b A(bin)) is the ratio of the fluid's count to an ideal
//    gas's over the same region, and the missing area is sum (1 - g) over the full
//    annuli (the depletion taken as isotropic; the neighbourhoods of other discs and the
//    walls only remove area from the measurement, they do not enter it);
//  * n_b = fluid count / ghost area in the "far" region: farther than r_max from every
//    disc centre and out of the wall bands. When that region is empty (dense lattices)
//    there is no bulk in the run: R_h is NaN and `reliable` false, with the reason.
//  * inside r_core = ring - a (the inner ring) no fluid can be; the area pi r_core^2 is
//    counted as excluded exactly (fluid found there, if any, is subtracted).
//  * the running area A(r) = integral_0^r (1 - g) 2 pi r' dr' oscillates with the fluid's
//    layers about its limit (period ~ a); pi R_h^2 is its mean over r in
//    (ring + average_from a, ring + window a] = (ring + a, ring + 3a], about two periods.
// Standard error: delete-one-group jackknife over up to 16 groups of consecutive blocks of
// the steady window (blocks of `block_samples` samples), so the nonlinear estimator's
// error includes the correlation in time of both n(r) and n_b.
//
// The same measurements record where the discs are across the channel (issue 12: the
// dilute limit, discs held at the walls): a histogram of the disc centres' y, and the
// shear weight of the discs
//     <w> = mean over discs and measurements of w(y_c),  w(y_c) = 12 ((y_c - L/2)^2 + R_r^2/4) / L^2,
// the mean over a disc of radius R_r (the ring) centred at y_c of 12 (y - L/2)^2 / L^2. For a
// body-force channel a small local change of viscosity mu0 delta(y) changes the flux by
// dQ/Q = -integral delta(y) w(y) dy / L with that w (the shear stress is linear in y, and
// the flux weights a layer by its squared distance from the centre line; w = 1 on average
// over the channel), so the dilute limit of eq. (5) with discs of intrinsic viscosity 2
// (Einstein, 2D) is mu_r = 1 + 2 c <w>: <w> = 1 for discs spread evenly, less when they
// gather at the centre line, more at the walls. Jackknife error as for R_h.
#pragma once

#include <suspension/engine/simulation.hpp>
#include <suspension/io/hdf5.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace suspension::channel {

struct DiscDensityGeometry {
  double length = 0;       // L (model length); walls at y = 0 and y = L
  double distance = 0;     // a (model length)
  double ring_radius = 0;  // radius of the outer ring (R + ring_offset), model length
  double window = 3;       // (a): integrate to r_max = ring_radius + window a
  double average_from = 1; // (a): R_h^2 from the mean running area over (ring + this a, r_max]
  double wall_band = 3;    // (a): points closer than this to a wall plane are left out
  double bin_width = 0.1;  // (a): radial bins of g(r)
  double ghost_spacing = 0.5;  // (a): spacing h of the ghost grid
  int centre_bins = 50;        // bins of the disc-centre histogram across the channel, [0, L]
};

// The time-averaged result over a window of samples.
struct HydrodynamicRadius {
  double radius = 0, radius_stderr = 0;  // R_h, model length
  double bulk_density = 0;               // n_b, fluid particles per model length^2
  double bulk_area_fraction = 0;         // area of the far region / L^2 (mean)
  std::int64_t measurements = 0;         // density measurements averaged
  std::int64_t groups = 0;               // jackknife groups
  bool reliable = false;                 // a bulk exists and >= 8 groups
  std::string note;                      // why not reliable
  std::vector<double> r, g;              // bin centres (model length) and g(r) = n(r)/n_b
  // Where the discs are (header): the shear weight <w> (1) and its jackknife error, the
  // disc-centre probability density across the channel (1/model length; integrates to 1)
  // at the bin centres centre_y (model length). NaN / empty when no measurement recorded
  // the centres (a checkpoint of a binary before them holds only older blocks).
  double shear_weight = 0, shear_weight_stderr = 0;
  std::int64_t centre_measurements = 0;  // disc centres counted (discs x measurements)
  std::vector<double> centre_y, centre_density;
};

class DiscDensityAccumulator {
 public:
  static constexpr std::int64_t default_interval = 10;        // a measurement every 10th sample
  static constexpr std::int64_t default_block_samples = 100;  // samples per block

  DiscDensityAccumulator() = default;
  DiscDensityAccumulator(const DiscDensityGeometry& geometry, std::int64_t interval = default_interval,
                         std::int64_t block_samples = default_block_samples);

  bool enabled() const { return bins_ > 0; }
  bool due(std::int64_t sample_index) const { return enabled() && sample_index % interval_ == 0; }
  // One measurement: the fluid particles (kind 0) and the disc centres of `s`.
  void add(std::int64_t sample_index, const Snapshot& s);
  // Over the blocks that start at or after `first_sample`.
  HydrodynamicRadius estimate(std::int64_t first_sample) const;

  const DiscDensityGeometry& geometry() const { return geometry_; }
  std::int64_t interval() const { return interval_; }
  std::int64_t block_samples() const { return block_samples_; }

  // Complete state (checkpoint), bit-exact.
  void write(h5::File& file, const std::string& group) const;
  static DiscDensityAccumulator read(const h5::File& file, const std::string& group);

 private:
  // One block's sums: per bin the fluid and ghost counts; the far region's; the core's.
  struct Sums {
    std::vector<double> fluid, ghost, centre;
    double far_fluid = 0, far_ghost = 0, core_fluid = 0, disc_measurements = 0, measurements = 0;
    double weight = 0, centres = 0;  // sum of w(y_c) and the number of centres in it
    void add(const Sums& o);
  };
  Sums block_sums(std::size_t b) const;
  // R_h from sums; NaN when there is no bulk.
  double radius_from(const Sums& s) const;

  DiscDensityGeometry geometry_;
  std::int64_t interval_ = default_interval, block_samples_ = default_block_samples;
  int bins_ = 0;
  double core_ = 0, outer_ = 0;  // r_core, r_max (model length)
  // Blocks (the last one may still be filling): index = sample / block_samples.
  std::vector<std::int64_t> block_index_;
  std::vector<double> fluid_, ghost_;  // blocks x bins
  std::vector<double> scalars_;        // blocks x 5: far_fluid, far_ghost, core_fluid, disc_measurements, measurements
  std::vector<double> centre_;         // blocks x centre_bins: disc centres per bin of y
  std::vector<double> weight_;         // blocks x 2: sum of w(y_c), centres counted
};

}  // namespace suspension::channel
