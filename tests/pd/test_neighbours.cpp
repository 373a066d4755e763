// Neighbour structures against brute force O(N^2): the cell grid's half-stencil pair
// loop, the Verlet list (also after moves within the skin), the threaded force loop,
// and the spatial sort. Configurations: random, lattice, and particles crowded at the
// periodic seam and at the walls.
#include <suspension/core/error.hpp>
#include <suspension/particles/cell_grid.hpp>
#include <suspension/particles/channel_lattice.hpp>
#include <suspension/particles/pair_forces.hpp>
#include <suspension/particles/particle_arrays.hpp>
#include <suspension/particles/random.hpp>
#include <suspension/particles/verlet_list.hpp>
#include <suspension/interactions/spline_pair.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <set>
#include <tuple>
#include <string>
#include <utility>

using namespace suspension::particles;

namespace {
using PairSet = std::set<std::pair<std::size_t, std::size_t>>;

std::pair<std::size_t, std::size_t> ordered(std::size_t i, std::size_t j) { return {std::min(i, j), std::max(i, j)}; }

PairSet brute_force(const ChannelBox& box, const std::vector<double>& x, const std::vector<double>& y, double cutoff) {
  PairSet pairs;
  for (std::size_t i = 0; i < x.size(); ++i) {
    for (std::size_t j = i + 1; j < x.size(); ++j) {
      const double dx = box.minimum_image(x[i] - x[j]), dy = y[i] - y[j];
      if (dx * dx + dy * dy < cutoff * cutoff) pairs.insert({i, j});
    }
  }
  return pairs;
}

struct Config {
  ChannelBox box;
  std::vector<double> x, y;
};

// A channel lattice of `columns` columns at spacing 0.98 a, every site moved by up to
// `jitter` a in x and y (pairs on both branches of eq. 6 and in the skin), with the
// positions also interleaved (x0, y0, x1, ...) for the packed pair loop.
struct JitteredLattice {
  Config c;
  std::vector<double> xy;
};
JitteredLattice jittered_lattice(int columns, double a, double jitter, std::uint64_t seed) {
  JitteredLattice out;
  const auto lattice = make_channel_lattice(columns, 0.98 * a, 2);
  out.c.box = lattice.box;
  Random rng(seed);
  for (const auto& s : lattice.fluid) {
    out.c.x.push_back(s.x + rng.uniform(-jitter, jitter) * a);
    out.c.y.push_back(s.y + rng.uniform(-jitter, jitter) * a);
  }
  out.xy.resize(2 * out.c.x.size());
  for (std::size_t i = 0; i < out.c.x.size(); ++i) {
    out.xy[2 * i] = out.c.x[i];
    out.xy[2 * i + 1] = out.c.y[i];
  }
  return out;
}

// The two pair laws of the PD step (eq. (6) cut at 2.1 a, and its repulsive branch) at
// a = f = 0.3, on a jittered lattice whose rows are listed in two classes: every third
// row's pairs repulsive (class 1), the rest spline (class 0).
struct TwoLawLattice {
  static constexpr double a = 0.3, f = 0.3;
  suspension::interactions::SplinePair spline{suspension::interactions::SplinePair::make(a, f, 2.1)};
  suspension::interactions::RepulsivePair repulsive{suspension::interactions::RepulsivePair::make(a, f)};
  JitteredLattice lattice;
  TwoLawLattice(int columns, double jitter, std::uint64_t seed) : lattice(jittered_lattice(columns, a, jitter, seed)) {}
  // The list in `chunks` chunks (skin 0.4 a, sorted every 2 builds).
  void build(VerletList& list, int chunks) const {
    const Config& c = lattice.c;
    list.build(c.box, c.x, c.y, [](std::size_t i, std::size_t) { return i % 3 == 0 ? 1 : 0; }, chunks);
  }
  static VerletList empty_list() { return VerletList(2.1 * a, 0.4 * a, 2); }
};

// Random positions over the whole box incl. the wall region; a third of them crowded
// within one cut-off of the seam x = 0 = L or of the walls.
Config random_config(std::size_t n, std::uint64_t seed) {
  Config c;
  c.box.length = 12.0;
  c.box.y_min = -0.5;
  c.box.y_max = 12.5;
  Random rng(seed);
  for (std::size_t i = 0; i < n; ++i) {
    double px = rng.uniform(0.0, c.box.length), py = rng.uniform(c.box.y_min, c.box.y_max);
    if (i % 3 == 1) px = rng.uniform(-0.6, 0.6);            // at the seam (some x < 0: unwrapped)
    if (i % 6 == 2) py = rng.uniform(c.box.y_min, 0.8);     // at the lower wall
    if (i % 6 == 5) py = rng.uniform(11.2, c.box.y_max);    // at the upper wall
    c.x.push_back(px);
    c.y.push_back(py);
  }
  return c;
}

Config lattice_config() {
  const auto lattice = make_channel_lattice(20, 0.6, 2);
  Config c;
  c.box = lattice.box;
  for (const auto& s : lattice.fluid) {
    c.x.push_back(s.x);
    c.y.push_back(s.y);
  }
  for (const auto& s : lattice.walls) {
    c.x.push_back(s.x);
    c.y.push_back(s.y);
  }
  return c;
}
}  // namespace

TEST(ParticleArrays, StableIdsAreUniqueAfterRemovalsAndSurviveASort) {
  // Fluid tags 0..5 with 1 and 4 removed (as PD removes trapped fluid after tagging), walls
  // 6, 7, two discs of 3 members (slots 0..2): ids unique, members after the largest tag.
  ParticleArrays p;
  for (std::int32_t t : {0, 2, 3, 5}) p.add(t, 0, Kind::fluid, -1, t);
  for (std::int32_t t : {6, 7}) p.add(t, 1, Kind::wall, -1, t);
  for (std::int32_t d = 0; d < 2; ++d) {
    for (std::int32_t slot = 0; slot < 3; ++slot) p.add(d, 2, Kind::member, d, slot);
  }
  const auto ids = p.stable_ids(3);
  EXPECT_EQ(ids, (std::vector<std::int32_t>{0, 2, 3, 5, 6, 7, 8, 9, 10, 11, 12, 13}));
  // The id follows the particle through a reordering.
  std::vector<std::int32_t> order(p.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<std::int32_t>(order.size() - 1 - i);
  p.permute(order);
  auto reversed = ids;
  std::reverse(reversed.begin(), reversed.end());
  EXPECT_EQ(p.stable_ids(3), reversed);
}

TEST(CellGrid, PairsEqualBruteForce) {
  const double cutoff = 1.3;
  for (const Config& c : {random_config(700, 1), random_config(300, 2), lattice_config()}) {
    CellGrid grid;
    grid.build(c.box, cutoff, c.x, c.y);
    PairSet found;
    std::size_t visits = 0;
    grid.for_each_pair(c.box, c.x, c.y, cutoff * cutoff,
                       [&](std::size_t i, std::size_t j, double dx, double dy, double r2) {
                         ++visits;
                         found.insert(ordered(i, j));
                         // dx is the minimum image of x_i - x_j, r2 consistent.
                         EXPECT_NEAR(dx, c.box.minimum_image(c.x[i] - c.x[j]), 1e-12);
                         EXPECT_NEAR(r2, dx * dx + dy * dy, 1e-12);
                       });
    const PairSet expected = brute_force(c.box, c.x, c.y, cutoff);
    EXPECT_EQ(visits, found.size()) << "a pair was visited twice";
    EXPECT_EQ(found, expected);
    EXPECT_FALSE(expected.empty());
  }
}

TEST(CellGrid, RejectsBoxNarrowerThanThreeCells) {
  ChannelBox box{2.0, 0.0, 2.0};
  CellGrid grid;
  EXPECT_THROW(grid.build(box, 1.0, {0.5}, {0.5}), suspension::Error);
}

TEST(SpatialOrder, IsAPermutationSortedByCell) {
  const Config c = random_config(500, 3);
  const auto order = spatial_order(c.box, 1.0, c.x, c.y);
  std::vector<std::int32_t> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t i = 0; i < sorted.size(); ++i) ASSERT_EQ(sorted[i], static_cast<std::int32_t>(i));
  CellGrid grid;
  grid.build(c.box, 1.0, c.x, c.y);
  for (std::size_t p = 1; p < order.size(); ++p) {
    const auto i = static_cast<std::size_t>(order[p - 1]), j = static_cast<std::size_t>(order[p]);
    EXPECT_LE(grid.cell_of(c.x[i], c.y[i]), grid.cell_of(c.x[j], c.y[j]));
  }
}

TEST(VerletList, EqualsBruteForceAndStaysValidWithinTheSkin) {
  const double cutoff = 1.3, skin = 0.4;
  for (std::uint64_t seed : {4u, 5u}) {
    Config c = random_config(600, seed);
    VerletList list(cutoff, skin, 1);
    list.build(c.box, c.x, c.y, [](std::size_t, std::size_t) { return 0; }, 2);
    PairSet found;
    list.for_each_pair(0, c.box, c.x, c.y, [&](std::size_t i, std::size_t j, double, double, double) {
      found.insert(ordered(i, j));
    });
    EXPECT_EQ(found, brute_force(c.box, c.x, c.y, cutoff));
    EXPECT_FALSE(list.needs_rebuild(c.x, c.y, 1));
    // Move every particle by less than skin/2 in a random direction: still complete.
    Random rng(seed + 100);
    for (std::size_t i = 0; i < c.x.size(); ++i) {
      const double phi = rng.uniform(0.0, 6.283185307179586), d = rng.uniform(0.0, 0.49 * skin);
      c.x[i] += d * std::cos(phi);
      c.y[i] += d * std::sin(phi);
    }
    EXPECT_FALSE(list.needs_rebuild(c.x, c.y, 2));
    found.clear();
    list.for_each_pair(0, c.box, c.x, c.y, [&](std::size_t i, std::size_t j, double, double, double) {
      found.insert(ordered(i, j));
    });
    EXPECT_EQ(found, brute_force(c.box, c.x, c.y, cutoff));
    // One particle moving more than skin/2 triggers a rebuild.
    c.x[7] += 0.51 * skin;
    EXPECT_TRUE(list.needs_rebuild(c.x, c.y, 2));
  }
}

// A row of one class (row_class, PD's fluid rows) is built four candidates at a time
// (issue 14); the list must be the per-pair loop's list exactly (the same pairs in the
// same order: the order of every force sum rests on it), unsorted (slots through the
// grid's order) and after the spatial sort (slots = particles), for 1-3 chunks.
TEST(VerletList, UniformRowsEqualThePerPairLoopExactly) {
  struct PerPair {
    int operator()(std::size_t, std::size_t) const { return 0; }
  };
  struct Uniform {
    int operator()(std::size_t, std::size_t) const { return 0; }
    int row_class(std::size_t) const { return 0; }
  };
  const double cutoff = 1.3, skin = 0.4;
  Config c = random_config(700, 8);
  auto expect_same = [](const VerletList& a, const VerletList& b, const std::string& what) {
    EXPECT_EQ(a.pairs(0).offsets, b.pairs(0).offsets) << what;
    EXPECT_EQ(a.pairs(0).neighbours, b.pairs(0).neighbours) << what;
    EXPECT_GT(a.pairs(0).pair_count(), 1000u) << what;
  };
  for (int chunks : {1, 2, 3}) {
    VerletList per_pair(cutoff, skin, 1), uniform(cutoff, skin, 1);
    per_pair.build(c.box, c.x, c.y, PerPair{}, chunks);
    uniform.build(c.box, c.x, c.y, Uniform{}, chunks);
    expect_same(per_pair, uniform, "unsorted, chunks " + std::to_string(chunks));
    // Sorted: the grid binned on the original positions, the particles put in its order.
    CellGrid grid;
    grid.build(c.box, cutoff + skin, c.x, c.y);
    std::vector<double> xs, ys;
    for (const auto i : grid.sorted()) {
      xs.push_back(c.x[static_cast<std::size_t>(i)]);
      ys.push_back(c.y[static_cast<std::size_t>(i)]);
    }
    VerletList sorted(cutoff, skin, 1), reference(cutoff, skin, 1);
    sorted.setup(c.box);
#pragma omp parallel num_threads(chunks)
    sorted.build_team(c.box, xs, ys, Uniform{}, chunks, &grid);
    reference.build(c.box, xs, ys, PerPair{}, chunks);
    expect_same(reference, sorted, "sorted, chunks " + std::to_string(chunks));
  }
}

TEST(VerletList, ClassesAndExclusions) {
  const Config c = random_config(400, 6);
  VerletList list(1.2, 0.3, 2);
  // Class by parity of i + j; skip pairs where both are multiples of 5.
  auto classify = [](std::size_t i, std::size_t j) -> int {
    if (i % 5 == 0 && j % 5 == 0) return -1;
    return static_cast<int>((i + j) % 2);
  };
  list.build(c.box, c.x, c.y, classify, 1);
  PairSet found[2];
  for (int k = 0; k < 2; ++k) {
    list.for_each_pair(k, c.box, c.x, c.y, [&](std::size_t i, std::size_t j, double, double, double) {
      EXPECT_EQ(classify(i, j), k);
      found[k].insert(ordered(i, j));
    });
  }
  PairSet expected[2];
  for (const auto& pr : brute_force(c.box, c.x, c.y, 1.2)) {
    const int k = classify(pr.first, pr.second);
    if (k >= 0) expected[k].insert(pr);
  }
  EXPECT_EQ(found[0], expected[0]);
  EXPECT_EQ(found[1], expected[1]);
}

TEST(VerletList, BuildIsIndependentOfThreadCount) {
  const Config c = random_config(900, 7);
  VerletList one(1.3, 0.3, 1), two(1.3, 0.3, 1);
  auto all = [](std::size_t, std::size_t) { return 0; };
  one.build(c.box, c.x, c.y, all, 1);
  two.build(c.box, c.x, c.y, all, 2);
  EXPECT_EQ(one.pairs(0).offsets, two.pairs(0).offsets);
  EXPECT_EQ(one.pairs(0).neighbours, two.pairs(0).neighbours);
}

// The threaded pair loop gives the brute-force force sum (to rounding: 1e-12 of the
// largest force), obeys Newton's third law (total force 0 to rounding), and is
// bit-identical between repeated runs at the same chunk count.
TEST(PairForces, MatchBruteForceAndNewtonsThirdLaw) {
  const double a = 0.3, f = 0.3;
  const suspension::interactions::SplinePair pair(suspension::interactions::SplinePair::make(a, f, 2.1));
  // A jittered lattice of spacing 0.98 a (no overlaps closer than ~0.8 a).
  Config c;
  const auto lattice = make_channel_lattice(24, 0.98 * a, 2);
  c.box = lattice.box;
  Random rng(11);
  for (const auto& s : lattice.fluid) {
    c.x.push_back(s.x + rng.uniform(-0.08, 0.08) * a);
    c.y.push_back(s.y + rng.uniform(-0.08, 0.08) * a);
  }
  const std::size_t n = c.x.size();
  std::vector<double> bx(n, 0.0), by(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      if (i == j) continue;
      const double dx = c.box.minimum_image(c.x[i] - c.x[j]), dy = c.y[i] - c.y[j];
      const double s = pair.force_over_r(dx * dx + dy * dy);
      bx[i] += s * dx;
      by[i] += s * dy;
    }
  }
  for (int chunks : {1, 2, 3}) {
    VerletList list(2.1 * a, 0.3 * a, 1);
    list.build(c.box, c.x, c.y, [](std::size_t, std::size_t) { return 0; }, chunks);
    ForceAccumulator acc;
    std::vector<double> fx, fy, gx, gy;
    for (int repeat = 0; repeat < 2; ++repeat) {
      acc.reset(n, chunks);
      add_pair_forces(list, 0, c.box, c.x, c.y, pair, acc);
      acc.reduce(repeat == 0 ? fx : gx, repeat == 0 ? fy : gy);
    }
    EXPECT_EQ(fx, gx);
    EXPECT_EQ(fy, gy);
    double scale = 0.0, sum_x = 0.0, sum_y = 0.0;
    for (std::size_t i = 0; i < n; ++i) scale = std::max({scale, std::abs(bx[i]), std::abs(by[i])});
    for (std::size_t i = 0; i < n; ++i) {
      EXPECT_NEAR(fx[i], bx[i], 1e-12 * scale);
      EXPECT_NEAR(fy[i], by[i], 1e-12 * scale);
      sum_x += fx[i];
      sum_y += fy[i];
    }
    EXPECT_LT(std::abs(sum_x), 1e-12 * scale * static_cast<double>(n));
    EXPECT_LT(std::abs(sum_y), 1e-12 * scale * static_cast<double>(n));
  }
}

// The PD step's pair loop (interleaved layout, four pairs per evaluation, force buffers
// zeroed and summed only where a chunk writes, inside one parallel region): the same
// forces as the SoA loop above to rounding (1e-12 of the largest force), whatever the
// chunk count; the AVX2 and the baseline builds of the loop give the same bits. Both
// pair laws (the repulsive one is 0 for most listed pairs: the masked tail must be too).
TEST(PairForces, PackedTeamLoopMatchesTheSoaLoop) {
  const TwoLawLattice system(24, 0.12, 13);
  const auto& [spline, repulsive] = std::tie(system.spline, system.repulsive);
  const Config& c = system.lattice.c;
  const std::vector<double>& xy = system.lattice.xy;
  const std::size_t n = c.x.size();
  for (int chunks : {1, 2, 3}) {
    VerletList list = TwoLawLattice::empty_list();
    system.build(list, chunks);
    ForceAccumulator soa;
    soa.reset(n, chunks);
    add_pair_forces(list, 0, c.box, c.x, c.y, spline, soa);
    add_pair_forces(list, 1, c.box, c.x, c.y, repulsive, soa);
    std::vector<double> fx, fy;
    soa.reduce(fx, fy);
    PackedForces packed;
    packed.reset(n, chunks);
    std::vector<double> gx(n), gy(n);
#pragma omp parallel num_threads(chunks)
    {
      compute_packed_forces_team(list, c.box, xy.data(), packed, nullptr, spline, repulsive);
#pragma omp barrier
#pragma omp for
      for (std::size_t i = 0; i < n; ++i) touched_force(list, packed, i, gx[i], gy[i]);
    }
    double scale = 0.0;
    for (std::size_t i = 0; i < n; ++i) scale = std::max({scale, std::abs(fx[i]), std::abs(fy[i])});
    for (std::size_t i = 0; i < n; ++i) {
      ASSERT_NEAR(gx[i], fx[i], 1e-12 * scale) << "chunks " << chunks << " particle " << i;
      ASSERT_NEAR(gy[i], fy[i], 1e-12 * scale) << "chunks " << chunks << " particle " << i;
    }
  }
#if defined(__x86_64__) || defined(__i386__)
  if (cpu_has_avx2()) {
    VerletList list = TwoLawLattice::empty_list();
    system.build(list, 1);
    std::vector<double> base(2 * n, 0.0), wide(2 * n, 0.0);
    for (int k = 0; k < 2; ++k) {
      const auto& pl = list.pairs(k);
      if (k == 0) {
        packed_rows4_baseline(pl, 0, n, c.box, xy.data(), spline, base.data());
        packed_rows4_avx2(pl, 0, n, c.box, xy.data(), spline, wide.data());
      } else {
        packed_rows4_baseline(pl, 0, n, c.box, xy.data(), repulsive, base.data());
        packed_rows4_avx2(pl, 0, n, c.box, xy.data(), repulsive, wide.data());
      }
    }
    EXPECT_EQ(base, wide);
  }
#endif
}

// |U| of a law, for the bound on a sum's rounding below.
template <class Law>
struct AbsoluteEnergy {
  Law law;
  double energy(double r2) const { return std::fabs(law.energy(r2)); }
};

// The potential energy summed by the pair loop of the step before a sample
// (compute_packed_forces_team with PairEnergySums, issue 14) is the separate pass
// step_pair_energy bit for bit: the same r^2 of the same pairs, the same energy per pair
// (each branch's energy4_inner / energy4_outer = energy), added in the same order (eq. 6
// by branch in eight lane sums, the repulsive law one by one in list order:
// pair_energy_sum). Exact equality is the claim (a sample's U is either one, PD's
// potential_energy() is the separate pass). Against pair_energy (list order, one sum)
// the lanes reorder the sum: the two differ by at most
// pairs x 2^-52 x sum |U| (each of the <= pairs additions rounds by <= 2^-53 of a partial
// sum, itself <= sum |U|; a factor 2 of margin). Pairs from 0.7 a to beyond the cut-off
// (both branches of U, the skin), two classes, 1-3 chunks.
TEST(PairEnergy, FusedWithTheForceLoopEqualsTheSeparatePassBitForBit) {
  const TwoLawLattice system(23, 0.15, 29);
  const auto& [spline, repulsive] = std::tie(system.spline, system.repulsive);
  const double a = TwoLawLattice::a;
  const Config& c = system.lattice.c;
  const std::vector<double>& xy = system.lattice.xy;
  const std::size_t n = c.x.size();
  for (int chunks : {1, 2, 3}) {
    VerletList list = TwoLawLattice::empty_list();
    system.build(list, chunks);
    const double separate = step_pair_energy(list, 0, c.box, c.x, c.y, spline, chunks) +
                            step_pair_energy(list, 1, c.box, c.x, c.y, repulsive, chunks);
    const double list_order = pair_energy(list, 0, c.box, c.x, c.y, spline, chunks) +
                              pair_energy(list, 1, c.box, c.x, c.y, repulsive, chunks);
    const AbsoluteEnergy<std::decay_t<decltype(spline)>> spline_abs{spline};
    const AbsoluteEnergy<std::decay_t<decltype(repulsive)>> repulsive_abs{repulsive};
    const double magnitude = pair_energy(list, 0, c.box, c.x, c.y, spline_abs, chunks) +
                             pair_energy(list, 1, c.box, c.x, c.y, repulsive_abs, chunks);
    const auto pairs = static_cast<double>(list.pairs(0).pair_count() + list.pairs(1).pair_count());
    EXPECT_NEAR(separate, list_order, pairs * 0x1.0p-52 * magnitude) << chunks << " chunks";
    EXPECT_EQ(step_pair_energy(list, 1, c.box, c.x, c.y, repulsive, chunks),
              pair_energy(list, 1, c.box, c.x, c.y, repulsive, chunks));  // one formula: list order
    PackedForces with, without;
    with.reset(n, chunks);
    without.reset(n, chunks);
    PairEnergySums sums;
    sums.reset(2, chunks);
#pragma omp parallel num_threads(chunks)
    {
      compute_packed_forces_team(list, c.box, xy.data(), with, &sums, spline, repulsive);
      compute_packed_forces_team(list, c.box, xy.data(), without, nullptr, spline, repulsive);
    }
    EXPECT_EQ(std::bit_cast<std::uint64_t>(sums.total()), std::bit_cast<std::uint64_t>(separate))
        << chunks << " chunks: " << sums.total() << " vs " << separate;
    EXPECT_GT(std::fabs(separate), 1.0);  // many pairs on both branches: not a trivially zero sum
    for (int t = 0; t < chunks; ++t) {  // the forces are those of the loop without the energy
      const auto [lo, hi] = list.touched(t);
      for (std::size_t i = 2 * lo; i < 2 * hi; ++i) ASSERT_EQ(with.f(t)[i], without.f(t)[i]) << "chunk " << t;
    }
  }
  // Single distances, lane by lane, across U's branches, its cut-off and every lane position.
  for (int k = 0; k < 400; ++k) {
    const double r = (0.7 + 1.5 * k / 400.0) * a;
    const double r2 = r * r;
    const Double4 e = spline.energy4(Double4{r2, 1.01 * r2, 0.99 * r2, r2 * 1.2});
    const double want[4] = {spline.energy(r2), spline.energy(1.01 * r2), spline.energy(0.99 * r2),
                            spline.energy(r2 * 1.2)};
    for (int m = 0; m < 4; ++m) {
      EXPECT_EQ(std::bit_cast<std::uint64_t>(e[m]), std::bit_cast<std::uint64_t>(want[m])) << "r/a = " << r / a;
    }
  }
  // Each branch alone is energy() on its side of energy_branch2(), the inner one +0 beyond
  // it, the outer one +0 beyond the cut-off; also at the doubles next to the split.
  const double split = spline.energy_branch2();
  EXPECT_NEAR(split, spline.params().b2, 1e-15 * split);
  std::vector<double> probes = {std::nextafter(split, 0.0), split, std::nextafter(split, 1e300),
                                std::nextafter(spline.cutoff2(), 0.0), spline.cutoff2(), 4.0 * spline.cutoff2()};
  for (int k = 0; k < 400; ++k) probes.push_back(std::pow((0.7 + 1.5 * k / 400.0) * a, 2));
  for (std::size_t k = 0; k < probes.size(); k += 4) {
    Double4 r2 = {probes[0], probes[0], probes[0], probes[0]};
    for (std::size_t m = 0; m < 4 && k + m < probes.size(); ++m) r2[m] = probes[k + m];
    const Double4 inner = spline.energy4_inner(r2), outer = spline.energy4_outer(r2);
    for (int m = 0; m < 4; ++m) {
      const bool is_inner = r2[m] < split;
      const double want = spline.energy(r2[m]);
      EXPECT_EQ(std::bit_cast<std::uint64_t>(is_inner ? inner[m] : outer[m]), std::bit_cast<std::uint64_t>(want))
          << "r^2 = " << r2[m];
      if (!is_inner) {
        EXPECT_EQ(std::bit_cast<std::uint64_t>(inner[m]), std::bit_cast<std::uint64_t>(0.0)) << "r^2 = " << r2[m];
      }
    }
  }
}
