// The hydrodynamic-radius estimator (disc_density.hpp) against an analytic target: an
// ideal gas (uniform random points) from which sharp discs of radius R0 are cut out has
// the Gibbs dividing radius R0 exactly, whatever the discs' neighbours and the walls do
// to the measured region. Discs sit close to each other (Voronoi cells matter), at a
// wall (the wall band cuts their shells) and across the periodic seam.
#include <suspension/io/hdf5.hpp>
#include <suspension/particles/random.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "disc_density.hpp"
#include "test_support.hpp"

namespace suspension::testing {
namespace {

constexpr double length = 60, a = 0.6, radius = 3.2, density = 2.9;

channel::Snapshot gas_without_discs(particles::Random& random, const std::vector<double>& cx,
                                    const std::vector<double>& cy, double cut) {
  channel::Snapshot s;
  s.length = length;
  s.disc_x = cx;
  s.disc_y = cy;
  const auto points = static_cast<int>(density * length * length);
  for (int k = 0; k < points; ++k) {
    const double x = random.uniform(0.0, length), y = random.uniform(0.0, length);
    bool inside = false;
    for (std::size_t n = 0; n < cx.size(); ++n) {
      double dx = x - cx[n];
      dx -= length * std::round(dx / length);
      if (dx * dx + (y - cy[n]) * (y - cy[n]) < cut * cut) inside = true;
    }
    if (inside) continue;
    s.x.push_back(x);
    s.y.push_back(y);
    s.kind.push_back(0);
  }
  // A few wall particles (kind 1): never counted.
  for (int k = 0; k < 100; ++k) {
    s.x.push_back(0.6 * k);
    s.y.push_back(-0.3);
    s.kind.push_back(1);
  }
  return s;
}

channel::DiscDensityGeometry geometry() {
  channel::DiscDensityGeometry g;
  g.length = length;
  g.distance = a;
  g.ring_radius = radius - 0.5 * a;  // the sharp edge half a spacing outside the "ring"
  return g;
}

const std::vector<double> centre_x{10.0, 17.5, 30.0, 50.0, 58.5, 5.0};
const std::vector<double> centre_y{10.0, 10.0, 4.0, 40.0, 30.0, 55.0};

TEST(DiscDensity, IdealGasGivesTheCutRadius) {
  channel::DiscDensityAccumulator acc(geometry(), 1, 10);
  particles::Random random(7);
  for (std::int64_t k = 0; k < 200; ++k) acc.add(k, gas_without_discs(random, centre_x, centre_y, radius));
  const auto h = acc.estimate(0);
  // Poisson noise of ~1e4 points per measurement over 6 discs x 200 measurements gives
  // sigma(R_h) ~ 0.005 (README); the estimate must be within 4 of its own sigma of R0 and
  // that sigma small; the bulk density equals the gas density within 1% (its Poisson
  // error over ~1e6 far points is 0.1%).
  EXPECT_TRUE(h.reliable) << h.note;
  EXPECT_EQ(h.groups, 16);
  EXPECT_LT(h.radius_stderr, 0.02 * a);
  EXPECT_GT(h.radius_stderr, 0.0);
  EXPECT_NEAR(h.radius, radius, 4 * h.radius_stderr);
  EXPECT_NEAR(h.bulk_density, density, 0.01 * density);
  // g(r) is 0 inside R0 and 1 outside (to the bins' Poisson noise, ~3% at 3 sigma for the
  // least populated outer bin).
  for (std::size_t k = 0; k < h.r.size(); ++k) {
    if (h.r[k] < radius - 0.05 * a) {
      EXPECT_EQ(h.g[k], 0.0) << h.r[k];
    } else if (h.r[k] > radius + 0.05 * a) {
      EXPECT_NEAR(h.g[k], 1.0, 0.06) << h.r[k];
    }
  }
}

TEST(DiscDensity, LargerCutGivesLargerRadiusAndWindowSelectsBlocks) {
  channel::DiscDensityAccumulator acc(geometry(), 2, 10);
  particles::Random random(11);
  // The first 100 samples cut at R0, the later ones at R0 + 0.5 a: a window from sample
  // 100 sees only the larger discs. Measurements every 2nd sample (interval 2).
  for (std::int64_t k = 0; k < 300; ++k) {
    if (!acc.due(k)) continue;
    acc.add(k, gas_without_discs(random, centre_x, centre_y, k < 100 ? radius : radius + 0.5 * a));
  }
  const auto late = acc.estimate(100);
  EXPECT_NEAR(late.radius, radius + 0.5 * a, 4 * late.radius_stderr);
  const auto all = acc.estimate(0);
  EXPECT_GT(all.radius, radius + 0.05 * a);
  EXPECT_LT(all.radius, radius + 0.45 * a);
  EXPECT_EQ(late.measurements, 100);
}

TEST(DiscDensity, NoBulkRegionIsReportedNotGuessed) {
  // A channel so full of discs that no point is farther than r_max from all of them.
  std::vector<double> x, y;
  for (int i = 0; i < 10; ++i) {
    for (int j = 0; j < 10; ++j) {
      x.push_back(3.0 + 6.0 * i);
      y.push_back(3.0 + 6.0 * j);
    }
  }
  channel::DiscDensityAccumulator acc(geometry(), 1, 10);
  particles::Random random(3);
  for (std::int64_t k = 0; k < 20; ++k) acc.add(k, gas_without_discs(random, x, y, radius));
  const auto h = acc.estimate(0);
  EXPECT_FALSE(h.reliable);
  EXPECT_TRUE(std::isnan(h.radius));
  EXPECT_NE(h.note.find("no bulk"), std::string::npos) << h.note;
}

TEST(DiscDensity, CheckpointRoundTripIsExact) {
  TempDirectory dir;
  channel::DiscDensityAccumulator acc(geometry(), 1, 10);
  particles::Random random(5);
  for (std::int64_t k = 0; k < 35; ++k) acc.add(k, gas_without_discs(random, centre_x, centre_y, radius));
  {
    auto f = h5::File::create(dir / "d.h5");
    acc.write(f, "/d");
  }
  const auto back = channel::DiscDensityAccumulator::read(h5::File::open_read(dir / "d.h5"), "/d");
  const auto h1 = acc.estimate(0), h2 = back.estimate(0);
  EXPECT_EQ(h1.radius, h2.radius);
  EXPECT_EQ(h1.radius_stderr, h2.radius_stderr);
  EXPECT_EQ(h1.g, h2.g);
}

}  // namespace
}  // namespace suspension::testing
