// Rigid discs of ring particles (Fig. 1, eq. 7) and their placement.
#include <suspension/core/error.hpp>
#include <suspension/particles/channel_lattice.hpp>
#include <suspension/rigid/disc_shape.hpp>
#include <suspension/rigid/placement.hpp>
#include <suspension/rigid/rigid_discs.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

using namespace suspension;
using particles::ChannelBox;
using particles::Kind;
using particles::ParticleArrays;

namespace {
// The §3 reference: L = 200 x 0.98 a, R = L/20 = 9.8 a.
constexpr double a = 0.3;
const double length = 200 * 0.98 * a;
const double radius = length / 20;
}  // namespace

TEST(DiscShape, RingsOfFigureOne) {
  const double density = 2.0;
  const auto shape = rigid::make_disc_shape(radius, a, density);
  EXPECT_EQ(shape.outer, static_cast<int>(std::lround(2 * std::numbers::pi * radius / a)));
  EXPECT_EQ(shape.outer, 62);
  EXPECT_EQ(shape.inner, 55);
  EXPECT_EQ(shape.members(), 62 + 55 + 3);
  // Neighbour spacing on both rings within 2% of a (round() of the circumference).
  auto spacing = [&](int first) {
    const auto i = static_cast<std::size_t>(first);
    return std::hypot(shape.offset_x[i + 1] - shape.offset_x[i], shape.offset_y[i + 1] - shape.offset_y[i]);
  };
  EXPECT_NEAR(spacing(0), a, 0.02 * a);
  EXPECT_NEAR(spacing(shape.outer), a, 0.02 * a);
  // Inner ring a further in; centre of mass at the origin (symmetric shape).
  EXPECT_NEAR(std::hypot(shape.offset_x[static_cast<std::size_t>(shape.outer)], shape.offset_y[static_cast<std::size_t>(shape.outer)]),
              radius - a, 1e-12);
  double sx = 0, sy = 0;
  for (int k = 0; k < shape.members(); ++k) {
    sx += shape.offset_x[static_cast<std::size_t>(k)];
    sy += shape.offset_y[static_cast<std::size_t>(k)];
  }
  EXPECT_NEAR(sx, 0.0, 1e-12);
  EXPECT_NEAR(sy, 0.0, 1e-12);
  // Solid disc: m = rho pi R^2, Theta = m R^2 / 2.
  EXPECT_DOUBLE_EQ(shape.mass, density * std::numbers::pi * radius * radius);
  EXPECT_DOUBLE_EQ(shape.inertia, 0.5 * shape.mass * radius * radius);
  EXPECT_THROW(rigid::make_disc_shape(1.5 * a, a, 1.0), Error);
}

// Free motion (no forces): the centre moves at constant velocity and the angle at
// constant rate, exactly (to rounding after 1e4 steps: 1e-10 relative), and the members
// keep their distances to the centre and to each other (rigid to 1e-12 a).
TEST(RigidDiscs, FreeTranslationAndRotationAreExact) {
  rigid::RigidDiscs discs(rigid::make_disc_shape(radius, a, 2.0));
  discs.add(10.0, 20.0, 0.3, 0.7, -0.2, 0.9);
  ParticleArrays p;
  discs.add_members(p);
  const double dt = 0.0077;
  const int steps = 10000;
  for (int s = 0; s < steps; ++s) {
    discs.gather_forces(p);  // all member forces are zero
    discs.kick(0.5 * dt, 0.0, 0.0);
    discs.drift(dt);
    discs.place_members(p);
    discs.kick(0.5 * dt, 0.0, 0.0);
  }
  const double t = steps * dt;
  EXPECT_NEAR(discs.x[0], 10.0 + 0.7 * t, 1e-10 * 70);
  EXPECT_NEAR(discs.y[0], 20.0 - 0.2 * t, 1e-10 * 20);
  EXPECT_NEAR(discs.angle[0], 0.3 + 0.9 * t, 1e-10 * 70);
  EXPECT_EQ(discs.vx[0], 0.7);
  EXPECT_EQ(discs.omega[0], 0.9);
  const auto& shape = discs.shape();
  for (int k = 0; k < shape.members(); ++k) {
    const auto i = static_cast<std::size_t>(discs.member_particle(0, k));
    const double r = std::hypot(p.x[i] - discs.x[0], p.y[i] - discs.y[0]);
    EXPECT_NEAR(r, std::hypot(shape.offset_x[static_cast<std::size_t>(k)], shape.offset_y[static_cast<std::size_t>(k)]), 1e-12);
    // Member velocity = V + omega x (r - R).
    EXPECT_NEAR(p.vx[i], 0.7 - 0.9 * (p.y[i] - discs.y[0]), 1e-12);
    EXPECT_NEAR(p.vy[i], -0.2 + 0.9 * (p.x[i] - discs.x[0]), 1e-12);
  }
}

// Forces on members reduce to the total force and the torque about the centre.
TEST(RigidDiscs, GatherForcesGivesForceAndTorque) {
  rigid::RigidDiscs discs(rigid::make_disc_shape(radius, a, 2.0));
  discs.add(5.0, 5.0, 0.0, 0, 0, 0);
  discs.add(15.0, 5.0, 1.0, 0, 0, 0);
  ParticleArrays p;
  p.add(0.0, 0.0, Kind::fluid, -1, 0);  // a non-member first, to check the indexing
  discs.add_members(p);
  // Disc 0: a tangential force F on the member at angle 0 (offset (R, 0)): torque R F.
  const auto i0 = static_cast<std::size_t>(discs.member_particle(0, 0));
  p.fy[i0] = 2.0;
  // Disc 1: equal and opposite forces on two members: no net force, torque from the couple.
  const auto i1 = static_cast<std::size_t>(discs.member_particle(1, 3));
  const auto i2 = static_cast<std::size_t>(discs.member_particle(1, 10));
  p.fx[i1] = 1.5;
  p.fx[i2] = -1.5;
  discs.gather_forces(p);
  EXPECT_DOUBLE_EQ(discs.fx[0], 0.0);
  EXPECT_DOUBLE_EQ(discs.fy[0], 2.0);
  EXPECT_NEAR(discs.torque[0], radius * 2.0, 1e-12);
  EXPECT_NEAR(discs.fx[1], 0.0, 1e-15);
  const double expected = -(p.y[i1] - discs.y[1]) * 1.5 - (p.y[i2] - discs.y[1]) * (-1.5);
  EXPECT_NEAR(discs.torque[1], expected, 1e-12);
  EXPECT_GT(std::abs(expected), 0.1);
  // Re-indexing after a permutation keeps member identities.
  std::vector<std::int32_t> reverse(p.size());
  for (std::size_t k = 0; k < p.size(); ++k) reverse[k] = static_cast<std::int32_t>(p.size() - 1 - k);
  p.permute(reverse);
  discs.index_members(p);
  discs.gather_forces(p);
  EXPECT_NEAR(discs.torque[0], radius * 2.0, 1e-12);
}

namespace {
ChannelBox channel() { return particles::make_channel_lattice(200, 0.98 * a, 2).box; }
std::size_t discs_for(double c) { return static_cast<std::size_t>(std::llround(c * 400 / std::numbers::pi)); }

void expect_valid(const std::vector<rigid::DiscCentre>& centres, const rigid::PlacementRule& rule, const ChannelBox& box) {
  std::vector<double> x, y;
  for (const auto& c : centres) {
    x.push_back(c.x);
    y.push_back(c.y);
    EXPECT_GE(c.y, rule.radius + rule.wall_clearance - 1e-12);
    EXPECT_LE(c.y, box.length - rule.radius - rule.wall_clearance + 1e-12);
    EXPECT_GE(c.x, 0.0);
    EXPECT_LT(c.x, box.length);
  }
  EXPECT_GE(rigid::minimum_centre_distance(box, x, y), 2 * rule.radius + rule.gap - 1e-12);
}
}  // namespace

TEST(Placement, RandomUpToPointFourWithoutOverlap) {
  const ChannelBox box = channel();
  rigid::PlacementRule rule{radius, a, a};
  for (double c : {0.1, 0.3, 0.4}) {
    particles::Random rng(42);
    const auto centres = rigid::place_random(box, discs_for(c), rule, rng);
    ASSERT_EQ(centres.size(), discs_for(c));
    expect_valid(centres, rule, box);
  }
  // Deterministic from the seed, different for another seed.
  particles::Random r1(9), r2(9), r3(10);
  const auto p1 = rigid::place_random(box, 20, rule, r1), p2 = rigid::place_random(box, 20, rule, r2),
             p3 = rigid::place_random(box, 20, rule, r3);
  EXPECT_EQ(p1[5].x, p2[5].x);
  EXPECT_NE(p1[5].x, p3[5].x);
}

TEST(Placement, RandomFailsClearlyWhenImpossible) {
  const ChannelBox box = channel();
  rigid::PlacementRule rule{radius, a, a, 20000};
  particles::Random rng(1);
  try {
    rigid::place_random(box, discs_for(0.7), rule, rng);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("placement: lattice"), std::string::npos) << e.what();
  }
}

TEST(Placement, LatticeAtPointSixAndItsLimit) {
  const ChannelBox box = channel();
  rigid::PlacementRule rule{radius, a, a};
  particles::Random rng(3);
  const auto centres = rigid::place_lattice(box, discs_for(0.6), rule, rng);
  ASSERT_EQ(centres.size(), 76u);
  expect_valid(centres, rule, box);
  // c = 0.7 needs 89 discs: a 10 x 10 lattice of pitch 2R cannot keep a gap.
  EXPECT_THROW(rigid::place_lattice(box, discs_for(0.7), rule, rng), Error);
  EXPECT_EQ(rigid::resolve_placement(rigid::Placement::automatic, 0.4), rigid::Placement::random);
  EXPECT_EQ(rigid::resolve_placement(rigid::Placement::automatic, 0.45), rigid::Placement::lattice);
  EXPECT_EQ(rigid::placement_from_name("lattice"), rigid::Placement::lattice);
  EXPECT_THROW(rigid::placement_from_name("hex"), Error);
}

// ring_offset (issue 12): the rings move to R_r = R + ring_offset, Fig. 1's spacings kept
// (inner ring a inside the outer, central particles a apart); mass and inertia stay those
// of the nominal R; offset 0 is the paper's shape to the bit.
TEST(DiscShape, RingOffsetMovesTheRingsNotTheMass) {
  const auto paper = rigid::make_disc_shape(radius, a, 2.0);
  const auto same = rigid::make_disc_shape(radius, a, 2.0, 0.0);
  EXPECT_EQ(paper.offset_x, same.offset_x);
  EXPECT_EQ(paper.ring_radius, radius);
  const auto moved = rigid::make_disc_shape(radius, a, 2.0, -0.5 * a);
  EXPECT_DOUBLE_EQ(moved.ring_radius, radius - 0.5 * a);
  EXPECT_EQ(moved.outer, static_cast<int>(std::lround(2 * std::numbers::pi * (radius - 0.5 * a) / a)));
  EXPECT_EQ(moved.outer, 58);  // round(2 pi 9.3)
  EXPECT_EQ(moved.inner, static_cast<int>(std::lround(2 * std::numbers::pi * (radius - 1.5 * a) / a)));
  EXPECT_NEAR(std::hypot(moved.offset_x[0], moved.offset_y[0]), radius - 0.5 * a, 1e-12);
  const auto first_inner = static_cast<std::size_t>(moved.outer);
  EXPECT_NEAR(std::hypot(moved.offset_x[first_inner], moved.offset_y[first_inner]), radius - 1.5 * a, 1e-12);
  EXPECT_EQ(moved.mass, paper.mass);
  EXPECT_EQ(moved.inertia, paper.inertia);
  EXPECT_THROW(rigid::make_disc_shape(radius, a, 2.0, -(radius - 1.9 * a)), Error);  // no room for the inner ring
}

// packed (issue 12): random dense configurations by compression. At c = 0.6 (76 discs at
// R = L/20, gap a, clearance a, the §3 geometry) every pair keeps 2R + gap and every
// centre the clearance (tolerance 1e-12: the algorithm ends only when no pair is closer
// than 2R + gap); the same seed gives the same bits, another seed another configuration
// (differing in every disc, not a relabelling: the sorted x differ by more than a).
TEST(Placement, PackedAtPointSixHasNoOverlapAndDiffersBetweenSeeds) {
  const ChannelBox box = channel();
  rigid::PlacementRule rule{radius, a, a};
  particles::Random r1(21), r2(21), r3(22);
  const auto p1 = rigid::place_packed(box, discs_for(0.6), rule, r1);
  const auto p2 = rigid::place_packed(box, discs_for(0.6), rule, r2);
  const auto p3 = rigid::place_packed(box, discs_for(0.6), rule, r3);
  ASSERT_EQ(p1.size(), 76u);
  expect_valid(p1, rule, box);
  expect_valid(p3, rule, box);
  for (std::size_t k = 0; k < p1.size(); ++k) {
    EXPECT_EQ(p1[k].x, p2[k].x);
    EXPECT_EQ(p1[k].y, p2[k].y);
  }
  auto sorted_x = [](const std::vector<rigid::DiscCentre>& p) {
    std::vector<double> x;
    for (const auto& c : p) x.push_back(c.x);
    std::sort(x.begin(), x.end());
    return x;
  };
  const auto x1 = sorted_x(p1), x3 = sorted_x(p3);
  double differ = 0;
  for (std::size_t k = 0; k < x1.size(); ++k) differ = std::max(differ, std::abs(x1[k] - x3[k]));
  EXPECT_GT(differ, a);
  // Not a lattice, nor the compression's contact network (every disc at exactly 2R + gap
  // from a neighbour): the nearest-neighbour distances scatter by more than a.
  std::vector<double> nearest;
  for (std::size_t i = 0; i < p1.size(); ++i) {
    double best = 1e300;
    for (std::size_t j = 0; j < p1.size(); ++j) {
      if (i == j) continue;
      best = std::min(best, std::hypot(box.minimum_image(p1[i].x - p1[j].x), p1[i].y - p1[j].y));
    }
    nearest.push_back(best);
  }
  const auto [lo, hi] = std::minmax_element(nearest.begin(), nearest.end());
  EXPECT_GT(*hi - *lo, a);
  EXPECT_EQ(rigid::placement_from_name("packed"), rigid::Placement::packed);
  EXPECT_EQ(rigid::resolve_placement(rigid::Placement::packed, 0.1), rigid::Placement::packed);
}

// Beyond what the discs can reach (c = 0.85 with gap a: above random close packing once
// the gap is counted), a clear error naming the jam; never overlapping discs.
TEST(Placement, PackedFailsClearlyWhenTheDiscsJam) {
  const ChannelBox box = channel();
  rigid::PlacementRule rule{radius, a, a};
  particles::Random rng(5);
  try {
    rigid::place_packed(box, discs_for(0.85), rule, rng);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("jammed"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("lower the concentration"), std::string::npos) << e.what();
  }
}
