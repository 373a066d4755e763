// `fluid_start: random` (src/methods/sph/fluid_filling.hpp melt_fluid, README "Disordered
// start"): the pure fluid's lattice melted by hard-disc Monte Carlo before the equilibration.
// The start keeps the count (and so the density) of the lattice, has no pair closer than the
// hard-disc diameter, is disordered (the lattice's row and column order gone), is the same
// for the same seed and differs between seeds; the default start is the lattice, untouched.
#include <suspension/methods/sph/fluid_filling.hpp>
#include <suspension/methods/sph/sph_simulation.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>
#include <numbers>
#include <utility>
#include <vector>

using namespace suspension;
using namespace suspension::sph;
using particles::Kind;

namespace {

Parameters pure_fluid(FluidStart start, std::uint64_t seed) {
  Parameters p;
  p.fluid_particles = 50 * 50;
  p.fluid_start = start;
  p.solid_boundary = SolidBoundary::no_slip;
  p.seed = seed;
  p.threads = 1;
  return p;  // equilibration on: it runs lazily, so the constructed state is the start
}

struct Fluid {
  std::vector<double> x, y;
  std::vector<int> tag;
};
Fluid fluid_of(const SphSimulation& sim) {
  Fluid f;
  const auto& p = sim.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::fluid) continue;
    f.x.push_back(p.x[i]);
    f.y.push_back(p.y[i]);
    f.tag.push_back(p.tag[i]);
  }
  return f;
}

double closest_pair(const Fluid& f, double length) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < f.x.size(); ++i) {
    for (std::size_t j = i + 1; j < f.x.size(); ++j) {
      double dx = std::fabs(f.x[i] - f.x[j]);
      dx = std::min(dx, length - dx);
      best = std::min(best, std::hypot(dx, f.y[i] - f.y[j]));
    }
  }
  return best;
}

// |(1/N) sum exp(i k r_j)| at the lattice's row (k along y) or column (k along x) wave
// vector 2 pi n / L: 1 on the lattice; ~1/sqrt(N) for positions without that order.
double lattice_order(const Fluid& f, double length, int n, bool rows) {
  std::complex<double> s = 0.0;
  const double k = 2 * std::numbers::pi * n / length;
  for (std::size_t i = 0; i < f.x.size(); ++i) s += std::polar(1.0, k * (rows ? f.y[i] : f.x[i]));
  return std::abs(s) / static_cast<double>(f.x.size());
}

}  // namespace

TEST(SphFluidStart, RandomStartKeepsTheCountHasNoCloserPairAndIsDisordered) {
  // N = 50^2. Checks: the same number of fluid particles as the lattice start (the density
  // N m / L^2 of the same L); no pair closer than 0.8 a0 (the hard-disc diameter, exact: a
  // move that would make one is rejected; 1e-12 a0 for the round-off of the minimum image);
  // every site within [0.4 a0, L - 0.4 a0] (the wall planes' exclusion); the row and column
  // order parameters below 5/sqrt(N) = 0.1 (for positions without lattice order the modulus
  // has mean square 1/N: 5/sqrt(N) is 5 of its standard deviations; the lattice has 1; the
  // hard walls add a layering of at most ~0.02 here; measured 0.028 and 0.008); the lattice
  // start unchanged (order 1 to 1e-9, closest pair a0).
  SphSimulation lattice(pure_fluid(FluidStart::lattice, 3));
  SphSimulation random(pure_fluid(FluidStart::random, 3));
  const auto& d = random.derived();
  const double a0 = d.spacing, length = d.length;
  const auto fl = fluid_of(lattice), fr = fluid_of(random);
  ASSERT_EQ(fr.x.size(), fl.x.size());
  EXPECT_EQ(fr.x.size(), 2500u);
  const double closest = closest_pair(fr, length);
  EXPECT_GE(closest, random_start_diameter * a0 * (1 - 1e-12));
  EXPECT_NEAR(closest_pair(fl, length), a0, 1e-9 * a0);
  for (const double y : fr.y) {
    EXPECT_GE(y, 0.5 * random_start_diameter * a0);
    EXPECT_LE(y, length - 0.5 * random_start_diameter * a0);
  }
  const int n = 50;
  const double rows = lattice_order(fr, length, n, true), columns = lattice_order(fr, length, n, false);
  EXPECT_LT(rows, 5.0 / n);
  EXPECT_LT(columns, 5.0 / n);
  EXPECT_NEAR(lattice_order(fl, length, n, true), 1.0, 1e-9);
  EXPECT_NEAR(lattice_order(fl, length, n, false), 1.0, 1e-9);
  std::printf("random start: closest pair %.4f a0, row order %.4f, column order %.4f (lattice: 1)\n",
              closest / a0, rows, columns);
}

TEST(SphFluidStart, RandomStartIsTheSameForTheSameSeedAndDiffersBetweenSeeds) {
  // Bit for bit for the same seed; for another seed the positions differ (mean distance
  // between the same tags above 0.5 a0: the sites move 1.4 a0 rms from their lattice site,
  // so two seeds' positions are unrelated beyond the first sweeps; measured 1.71 a0).
  const auto first = fluid_of(SphSimulation(pure_fluid(FluidStart::random, 3)));
  const auto again = fluid_of(SphSimulation(pure_fluid(FluidStart::random, 3)));
  const auto other = fluid_of(SphSimulation(pure_fluid(FluidStart::random, 4)));
  ASSERT_EQ(first.x.size(), again.x.size());
  ASSERT_EQ(first.x.size(), other.x.size());
  EXPECT_EQ(first.x, again.x);
  EXPECT_EQ(first.y, again.y);
  // Compare by tag: the cell sort of the list orders the particles by position.
  auto by_tag = [](const Fluid& f) {
    std::vector<std::pair<double, double>> r(f.x.size());
    for (std::size_t i = 0; i < f.x.size(); ++i) r[static_cast<std::size_t>(f.tag[i])] = {f.x[i], f.y[i]};
    return r;
  };
  const auto a = by_tag(first), b = by_tag(other);
  const double length = SphSimulation(pure_fluid(FluidStart::lattice, 3)).derived().length;
  double mean = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    double dx = std::fabs(a[i].first - b[i].first);
    dx = std::min(dx, length - dx);
    mean += std::hypot(dx, a[i].second - b[i].second);
  }
  mean /= static_cast<double>(a.size());
  const double a0 = SphSimulation(pure_fluid(FluidStart::lattice, 3)).derived().spacing;
  EXPECT_GT(mean, 0.5 * a0);
  std::printf("seeds 3 and 4: mean distance of the same particle %.3f a0\n", mean / a0);
}

TEST(SphFluidStart, MeltCarriesTheSitesAwayFromTheLattice) {
  // melt_fluid itself on the 50 x 50 lattice: the rms displacement exceeds a0 (the sites
  // left their lattice cells, past the neighbouring sites: a disordered state, not a shaken
  // lattice; measured 1.41 a0) and the last sweep's acceptance is within [0.2, 0.6] (delta
  // adapted towards 0.4).
  const auto lattice = particles::make_channel_lattice(50, 1.0, 2);
  particles::Random random(9);
  const auto melted = melt_fluid(lattice.box, lattice.fluid, random_start_diameter, random_start_sweeps, random);
  EXPECT_EQ(melted.sites.size(), lattice.fluid.size());
  EXPECT_GT(melted.rms_displacement, 1.0);
  EXPECT_GT(melted.acceptance, 0.2);
  EXPECT_LT(melted.acceptance, 0.6);
  std::printf("melt: rms displacement %.2f a0, acceptance %.2f\n", melted.rms_displacement, melted.acceptance);
}
