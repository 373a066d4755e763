// Rigid discs of ring particles (Fig. 1, eq. 7) and their placement.
#include <suspension/common/error.hpp>
#include <suspension/particles/channel_lattice.hpp>
#include <suspension/rigid/disc_shape.hpp>
#include <suspension/rigid/placement.hpp>
#include <suspension/rigid/rigid_discs.hpp>

#include <gtest/gtest.h>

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
