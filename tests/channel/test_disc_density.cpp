// The hydrodynamic-radius estimator (disc_density.hpp) against an analytic target: an
// ideal gas (uniform random points) from which sharp discs of radius R0 are cut out has
// the Gibbs dividing radius R0 exactly, whatever the discs' neighbours and the walls do
// to the measured region. Discs sit close to each other (Voronoi cells matter), at a
// wall (the wall band cuts their shells) and across the periodic seam.
#include <suspension/io/hdf5.hpp>
#include <suspension/particles/random.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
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

// Measurements of samples [from, to) of the gas around the six discs above.
void measure(channel::DiscDensityAccumulator& acc, particles::Random& random, std::int64_t from, std::int64_t to) {
  for (std::int64_t k = from; k < to; ++k) acc.add(k, gas_without_discs(random, centre_x, centre_y, radius));
}

// The accumulator's checkpoint, in group /d of a new file.
void write_checkpoint(const channel::DiscDensityAccumulator& acc, const std::filesystem::path& file) {
  auto f = h5::File::create(file);
  acc.write(f, "/d");
}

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
  measure(acc, random, 0, 35);
  write_checkpoint(acc, dir / "d.h5");
  const auto back = channel::DiscDensityAccumulator::read(h5::File::open_read(dir / "d.h5"), "/d");
  const auto h1 = acc.estimate(0), h2 = back.estimate(0);
  EXPECT_EQ(h1.radius, h2.radius);
  EXPECT_EQ(h1.radius_stderr, h2.radius_stderr);
  EXPECT_EQ(h1.g, h2.g);
  EXPECT_EQ(h1.shear_weight, h2.shear_weight);
  EXPECT_EQ(h1.shear_weight_stderr, h2.shear_weight_stderr);
  EXPECT_EQ(h1.centre_density, h2.centre_density);
}

// Where the discs are (disc_density.hpp): the shear weight <w> of the header in exact
// arithmetic (every w(y_c) is a rational of the centres chosen here, so the only error is
// rounding: 1e-14), the histogram of the centres, and the jackknife error of <w>.
TEST(DiscDensity, ShearWeightAndCentreHistogramOfKnownCentres) {
  const auto g = geometry();  // L = 60, ring radius R_r = 2.9
  channel::DiscDensityAccumulator acc(g, 1, 10);
  particles::Random random(13);
  // Discs at y = 30 (the centre line: w = 3 R_r^2 / L^2) and y = 6 (w = 12 (24^2 + R_r^2/4) / L^2);
  // for the first 100 samples both discs, then only the one at the centre line.
  const std::vector<double> x2{15.0, 45.0}, y2{30.0, 6.0}, x1{15.0}, y1{30.0};
  for (std::int64_t k = 0; k < 200; ++k) {
    acc.add(k, k < 100 ? gas_without_discs(random, x2, y2, radius) : gas_without_discs(random, x1, y1, radius));
  }
  const double r2 = g.ring_radius * g.ring_radius, l2 = length * length;
  const double w_centre = 3.0 * r2 / l2, w_low = 12.0 * (24.0 * 24.0 + 0.25 * r2) / l2;
  const auto all = acc.estimate(0);
  // 100 x 2 + 100 x 1 centres: 200 at the centre line, 100 at y = 6.
  EXPECT_EQ(all.centre_measurements, 300);
  EXPECT_NEAR(all.shear_weight, (200 * w_centre + 100 * w_low) / 300, 1e-14);
  // The window of the last 100 samples sees the centre-line disc only: <w> exact, no spread.
  const auto late = acc.estimate(100);
  EXPECT_NEAR(late.shear_weight, w_centre, 1e-15);
  EXPECT_NEAR(late.shear_weight_stderr, 0.0, 1e-15);
  // The whole window's groups differ (the first half has the disc at y = 6): a positive error.
  EXPECT_GT(all.shear_weight_stderr, 0.01 * all.shear_weight);
  // Histogram: 50 bins of L/50 = 1.2; y = 30 falls in bin 25, y = 6 in bin 5; density integrates to 1.
  ASSERT_EQ(all.centre_density.size(), 50u);
  const double width = length / 50;
  EXPECT_NEAR(all.centre_density[25] * width, 2.0 / 3.0, 1e-14);
  EXPECT_NEAR(all.centre_density[5] * width, 1.0 / 3.0, 1e-14);
  EXPECT_NEAR(all.centre_y[25], 25.5 * width, 1e-12);
  double total = 0;
  for (double d : all.centre_density) total += d * width;
  EXPECT_NEAR(total, 1.0, 1e-14);
}

// Discs spread evenly over the channel give <w> = 1 (the normalisation of w), to the
// sampling error: 20 discs at random heights per measurement, 400 measurements (the
// standard deviation of w for a uniform y_c is 0.8 (w = 12 u^2, u uniform in [-1/2, 1/2]:
// var = 144 (1/80 - 1/144) = 0.8), so sigma(<w>) = 0.8 / sqrt(8000) = 0.009;
// tolerance 4 sigma) plus the ring term 3 R_r^2 / L^2 = 0.007 and the discs' exclusion from
// a strip of R_r at each wall, which is ignored here by drawing centres over all of [0, L].
TEST(DiscDensity, EvenlySpreadDiscsHaveShearWeightOne) {
  channel::DiscDensityAccumulator acc(geometry(), 1, 10);
  particles::Random random(17);
  for (std::int64_t k = 0; k < 400; ++k) {
    channel::Snapshot s;
    s.length = length;
    for (int d = 0; d < 20; ++d) {
      s.disc_x.push_back(random.uniform(0.0, length));
      s.disc_y.push_back(random.uniform(0.0, length));
    }
    // a little fluid so that the density part has points
    for (int p = 0; p < 200; ++p) {
      s.x.push_back(random.uniform(0.0, length));
      s.y.push_back(random.uniform(0.0, length));
      s.kind.push_back(0);
    }
    acc.add(k, s);
  }
  const double ring = 3.0 * geometry().ring_radius * geometry().ring_radius / (length * length);
  const auto h = acc.estimate(0);
  EXPECT_NEAR(h.shear_weight, 1.0 + ring, 4 * 0.009);
  EXPECT_GT(h.shear_weight_stderr, 0.0);
  EXPECT_LT(h.shear_weight_stderr, 3 * 0.009);
}

// A checkpoint written before the disc-centre record (no /centre, /weight): it reads, its
// blocks count no centres, and measurements after the resume do.
TEST(DiscDensity, CheckpointWithoutCentresReadsAndCountsOnlyNewMeasurements) {
  TempDirectory dir;
  channel::DiscDensityAccumulator acc(geometry(), 1, 10);
  particles::Random random(19);
  measure(acc, random, 0, 30);
  write_checkpoint(acc, dir / "d.h5");
  {
    // Strip the new datasets, as a file of the older binary has none.
    auto f = h5::File::create(dir / "old.h5");
    const auto in = h5::File::open_read(dir / "d.h5");
    f.create_group("/d");
    for (const char* name : {"length", "distance", "ring_radius", "window", "average_from", "wall_band", "bin_width",
                             "ghost_spacing"}) {
      f.set_attribute("/d", name, in.attribute_double("/d", name));
    }
    f.set_attribute("/d", "interval", in.attribute_int("/d", "interval"));
    f.set_attribute("/d", "block_samples", in.attribute_int("/d", "block_samples"));
    f.write("/d/block_index", in.read_ints("/d/block_index"));
    f.write("/d/fluid", in.read_doubles("/d/fluid"));
    f.write("/d/ghost", in.read_doubles("/d/ghost"));
    f.write("/d/scalars", in.read_doubles("/d/scalars"));
  }
  auto back = channel::DiscDensityAccumulator::read(h5::File::open_read(dir / "old.h5"), "/d");
  EXPECT_EQ(back.estimate(0).radius, acc.estimate(0).radius);  // the density part unchanged
  EXPECT_TRUE(std::isnan(back.estimate(0).shear_weight));
  EXPECT_EQ(back.estimate(0).centre_measurements, 0);
  measure(back, random, 30, 40);
  const auto h = back.estimate(0);
  EXPECT_EQ(h.centre_measurements, 10 * static_cast<std::int64_t>(centre_x.size()));
  double w = 0;
  for (double y : centre_y) {
    const double u = y - 0.5 * length;
    w += 12.0 * (u * u + 0.25 * geometry().ring_radius * geometry().ring_radius) / (length * length);
  }
  EXPECT_NEAR(h.shear_weight, w / static_cast<double>(centre_y.size()), 1e-14);
}

}  // namespace
}  // namespace suspension::testing
