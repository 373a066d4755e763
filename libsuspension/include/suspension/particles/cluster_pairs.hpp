// Cluster-pair list and 4 x 4 tile kernel for the pairs of the fluid (issue 14; PD's scene
// key `pair_kernel: cluster`). The design is the one of GROMACS's nbnxm scheme, written
// here for the 2D channel: particles are grouped into clusters of 4 that are close in
// space, the neighbour list is a list of cluster pairs, and a pair of clusters is
// evaluated as one tile of 4 x 4 pairs in 4-lane registers (the j cluster's 4 particles in
// the lanes, the i cluster's 4 broadcast one after the other). No index gather per pair, no
// scatter per pair: a tile loads the j cluster's x and y as two vectors and subtracts its
// 4 j forces, summed over the tile's 4 rows, from one buffer line with two vector stores.
// The price: every one of the 16 pairs of a tile is evaluated, also those beyond the
// cut-off (the law is exactly 0 there), README.md "Cluster-pair kernel".
//
// What the clusters hold: a fluid particle pairs with every other particle by eq. (6)
// (PD's pair class 0), so the kernel evaluates every pair that has a fluid end: fluid
// clusters i against fluid clusters j > i (and the i cluster against itself, the
// upper triangle of its tile), and fluid clusters against every solid (wall or disc
// member) cluster near them. Pairs of two solid particles (member-wall, member-member:
// both pair classes) stay in the Verlet list's rows (PD's classifier drops the fluid ones).
//
// Clusters: the box is cut into columns of width ~2 a0 (a0 the lattice spacing, so 4
// particles span about a square); in each column the fluid and the solid particles
// separately are ordered by y (a counting sort on bins of a0/4) and cut into runs of 4, the
// last one padded by dummies (at distinct far-away points: exactly zero force). Clusters
// are numbered column by column, a column's fluid clusters before its solid ones.
// A cluster pair is listed when the bounding boxes of the two clusters at the build
// are closer than the list range (cut-off + skin): it stays valid while no particle moves
// more than skin/2, the Verlet list's rebuild rule (both are built together).
// Minimum image: a tile whose particles were at the build closer along x than L/2 - skin
// for every pair (nearly all tiles) takes dx as it is (the minimum image is then the
// identity, exactly); the others ("boundary" tiles, across x = 0 = L) take the per-pair
// minimum image by comparisons, as the row loop does.
//
// Determinism: the list is a function of the positions, kinds and thread count at the
// build; the i clusters are cut into `chunks` fixed contiguous chunks of about equal tile
// counts, chunk t writes force buffer t, the buffers are summed in chunk order. The sum
// order differs from the row loop's (pair_forces.hpp), so the bits differ from
// `pair_kernel: rows4`; within this kernel the same positions and thread count give the
// same bits, in the AVX2 and the baseline x86-64 build (no FMA in either).
#pragma once

#include <suspension/particles/channel_box.hpp>
#include <suspension/particles/pair_forces.hpp>
#include <suspension/particles/particle_arrays.hpp>
#include <suspension/particles/simd.hpp>
#include <suspension/particles/team.hpp>

#include <algorithm>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace suspension::particles {

class ClusterPairList {
 public:
  static constexpr int width = 4;  // particles per cluster (the 4 lanes of a tile)

  // Build from the positions (x need not be wrapped; it must not change by a period until
  // the next build) of the n particles of `kind`: fluid clusters and solid (wall, member)
  // clusters, and the cluster pairs within `range` (cut-off + skin; `skin` bounds how far
  // a pair's dx may change until the next build). column_width ~ 2 a0. Throws
  // suspension::Error if the box is narrower than the columns a range needs.
  void build(const ChannelBox& box, const std::vector<double>& x, const std::vector<double>& y,
             const std::vector<Kind>& kind, double range, double skin, double column_width, int chunks);
  // The check of build() alone (call it outside a parallel region: it throws there).
  static void check(const ChannelBox& box, double range, double column_width);

  std::size_t clusters() const { return cluster_count_; }
  std::size_t i_clusters() const { return i_cluster_.size(); }
  std::size_t tiles() const { return tiles_; }  // cluster pairs incl. the diagonal tiles
  std::size_t builds() const { return builds_; }
  int chunks() const { return static_cast<int>(chunk_first_.size()) - 1; }
  // i clusters [first, second) (positions in i order) of chunk t.
  std::pair<std::size_t, std::size_t> chunk(int t) const {
    return {chunk_first_[static_cast<std::size_t>(t)], chunk_first_[static_cast<std::size_t>(t) + 1]};
  }
  // Clusters [first, second) whose forces chunk t writes.
  std::pair<std::size_t, std::size_t> touched(int t) const { return touched_[static_cast<std::size_t>(t)]; }

  // Cluster-ordered positions: cluster C's x in [8C, 8C + 4), its y in [8C + 4, 8C + 8).
  const double* positions() const { return xc_.data(); }
  // Particle i's x at positions()[offset(i)], its y 4 further.
  std::int32_t offset(std::size_t i) const { return offset_[i]; }
  void pack(std::size_t i, double xi, double yi) {
    const auto o = static_cast<std::size_t>(offset_[i]);
    xc_[o] = xi;
    xc_[o + 4] = yi;
  }
  // The tiles of i cluster q: cluster(q) against itself, then against j_cluster(k) for k in
  // [first_tile(q), first_boundary(q)) with dx as it is, and in [first_boundary(q),
  // first_tile(q + 1)) with the minimum image.
  std::int32_t cluster(std::size_t q) const { return i_cluster_[q]; }
  std::size_t first_tile(std::size_t q) const { return tile_start_[q]; }
  std::size_t first_boundary(std::size_t q) const { return boundary_start_[q]; }
  std::int32_t j_cluster(std::size_t k) const { return j_cluster_[k]; }

 private:
  std::size_t cluster_count_ = 0, tiles_ = 0, builds_ = 0;
  std::vector<double> xc_;
  std::vector<std::int32_t> offset_;
  std::vector<std::int32_t> i_cluster_, j_cluster_;
  std::vector<std::size_t> tile_start_, boundary_start_, chunk_first_;
  std::vector<std::pair<std::size_t, std::size_t>> touched_;
  // build scratch, kept between builds
  std::vector<std::int32_t> count_, order_, key_, group_first_;
  std::vector<double> lo_x_, hi_x_, lo_y_, hi_y_, raw_lo_, raw_hi_, max_hi_y_, min_lo_y_, centre_;
  std::vector<std::int32_t> plain_, boundary_;
};

// Per-chunk force buffers of the clusters (cluster C's f_x in [8C, 8C + 4), f_y after).
class ClusterForces {
 public:
  void reset(std::size_t clusters, int chunks) {
    const auto c = static_cast<std::size_t>(chunks < 1 ? 1 : chunks);
    f_.resize(c);
    for (auto& b : f_) b.assign(8 * clusters, 0.0);
    inner_.resize(c);  // (each chunk sizes its own energy buffers: no resize of these in a region)
    outer_.resize(c);
  }
  std::size_t size() const { return f_.empty() ? 0 : f_[0].size() / 8; }
  int chunks() const { return static_cast<int>(f_.size()); }
  double* f(int t) { return f_[static_cast<std::size_t>(t)].data(); }
  const double* f(int t) const { return f_[static_cast<std::size_t>(t)].data(); }
  // Chunk t's r^2 buffers of the energy (the step before a sample): the pairs within the
  // cut-off on eq. (6)'s k = 1 branch and on its spline branch, room for `pairs` + 24.
  double* inner_r2(int t, std::size_t pairs) { return sized(inner_, t, pairs); }
  double* outer_r2(int t, std::size_t pairs) { return sized(outer_, t, pairs); }

 private:
  static double* sized(std::vector<std::vector<double>>& b, int t, std::size_t pairs) {
    auto& v = b[static_cast<std::size_t>(t)];
    if (v.size() < pairs + 24) v.resize(pairs + 24);
    return v.data();
  }
  std::vector<std::vector<double>> f_, inner_, outer_;
};

namespace detail {
// Unaligned loads and stores of 4 doubles (templates: instantiated only with the kernel,
// whose translation units are compiled with -Wno-psabi; see simd.hpp).
template <class V>
  requires std::same_as<V, Double4>
[[gnu::always_inline]] inline V load4(const double* p) noexcept {
  V v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}
template <class V>
  requires std::same_as<V, Double4>
[[gnu::always_inline]] inline void store4(double* p, V v) noexcept {
  __builtin_memcpy(p, &v, sizeof v);
}

using Double8 = double __attribute__((vector_size(64)));
using Mask8 = std::int64_t __attribute__((vector_size(64)));

// The step's energy: r^2 of every pair within the cut-off, in the order the tiles visit
// them (rows a = 0..3, j lanes 0..3, in every build), into the buffer of its branch of
// eq. (6) (branch-free compaction: each r^2 is written to both, a count advances by the
// lane's masks), summed after the loop by pair_energy_sum (pair_forces.hpp: each branch's
// formula over its own pairs, eight lane sums), as the row kernel does.
struct TileEnergy {
  double* inner;
  double* outer;
  std::size_t inner_count = 0, outer_count = 0;
  double cutoff2 = 0, branch2 = 0;
  template <class V>
  [[gnu::always_inline]] void keep(V r2) {
    constexpr int lanes = sizeof(V) / sizeof(double);
    for (int m = 0; m < lanes; ++m) {
      const double r = r2[m];
      const bool within = r < cutoff2, low = r < branch2;
      inner[inner_count] = r;
      outer[outer_count] = r;
      inner_count += static_cast<std::size_t>(within & low);
      outer_count += static_cast<std::size_t>(within & !low);
    }
  }
};

// One tile, 4 lanes (AVX2 or baseline): the 4 i particles (xi, yi) against cluster J, i
// broadcast row by row (a = 0..3), the j particles in the lanes. The order of every sum is
// fixed so that the 8-lane form below (two rows per evaluation) does the same additions:
//   i forces: fix[a] += g_a (per i, over the j lanes, across the tiles of the i cluster);
//   j forces: (0 + g_0 + g_2) + (0 + g_1 + g_3), subtracted from f's line of J;
//   energy:   r^2 of the pairs within the cut-off kept in row order (TileEnergy).
// `image`: the per-pair minimum image; `diagonal`: J is the i cluster, only the pairs
// j > i count (the others' r^2 replaced by 4 cut-off^2, where the law is exactly 0).
template <bool image, bool diagonal, bool with_energy, class Law>
[[gnu::always_inline]] inline void cluster_tile4(const Law& pair, const double* xc, std::int32_t cluster_j,
                                                 const double (&xi)[4], const double (&yi)[4], Double4 (&fix)[4],
                                                 Double4 (&fiy)[4], double* f, double box_length, double far2,
                                                 TileEnergy& energy) {
  const double* pj = xc + 8 * static_cast<std::size_t>(cluster_j);
  const Double4 xj = load4<Double4>(pj), yj = load4<Double4>(pj + 4);
  const Double4 zero = {0.0, 0.0, 0.0, 0.0};
  Double4 fjx[2] = {zero, zero}, fjy[2] = {zero, zero};
  for (int a = 0; a < 4; ++a) {
    Double4 dx = Double4{xi[a], xi[a], xi[a], xi[a]} - xj;
    if constexpr (image) {
      const Double4 length = zero + box_length, half = zero + 0.5 * box_length;
      dx = dx - select(dx > half, length) + select(dx < -half, length);
    }
    const Double4 dy = Double4{yi[a], yi[a], yi[a], yi[a]} - yj;
    Double4 r2 = dx * dx + dy * dy;
    if constexpr (diagonal) {
      const Mask4 upper = Mask4{0, 1, 2, 3} > Mask4{a, a, a, a};
      r2 = select(upper, r2) + select(~upper, zero + far2);
    }
    const Double4 s = pair.force_over_r_tile(r2);
    const Double4 gx = s * dx, gy = s * dy;
    fix[a] += gx;
    fiy[a] += gy;
    fjx[a & 1] += gx;
    fjy[a & 1] += gy;
    if constexpr (with_energy) energy.keep(r2);
  }
  double* fj = f + 8 * static_cast<std::size_t>(cluster_j);
  store4(fj, load4<Double4>(fj) - (fjx[0] + fjx[1]));
  store4(fj + 4, load4<Double4>(fj + 4) - (fjy[0] + fjy[1]));
}

// The same tile, 8 lanes (AVX-512): rows (0, 1) in one evaluation, rows (2, 3) in the
// next, lanes 0-3 the first row's j lanes, 4-7 the second's: every lane does the 4-lane
// form's operations on the same numbers and the sums above in the same order (fix2[p]
// holds fix[2p] | fix[2p + 1]; the j sums' halves are the 4-lane form's two partial sums;
// the energy's r^2 are kept in the same order), so the same bits.
template <class V4>
[[gnu::always_inline]] inline Double8 join(V4 low, V4 high) noexcept {
  return Double8{low[0], low[1], low[2], low[3], high[0], high[1], high[2], high[3]};
}
template <class V8>
[[gnu::always_inline]] inline Double4 low_half(V8 v) noexcept {
  return Double4{v[0], v[1], v[2], v[3]};
}
template <class V8>
[[gnu::always_inline]] inline Double4 high_half(V8 v) noexcept {
  return Double4{v[4], v[5], v[6], v[7]};
}

template <bool image, bool diagonal, bool with_energy, class Law>
[[gnu::always_inline]] inline void cluster_tile8(const Law& pair, const double* xc, std::int32_t cluster_j,
                                                 const Double8 (&xi)[2], const Double8 (&yi)[2], Double8 (&fix)[2],
                                                 Double8 (&fiy)[2], double* f, double box_length, double far2,
                                                 TileEnergy& energy) {
  const double* pj = xc + 8 * static_cast<std::size_t>(cluster_j);
  const Double4 xj4 = load4<Double4>(pj), yj4 = load4<Double4>(pj + 4);
  const Double8 xj = join(xj4, xj4), yj = join(yj4, yj4);
  const Double8 zero = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  Double8 fjx = zero, fjy = zero;
  for (int p = 0; p < 2; ++p) {
    Double8 dx = xi[p] - xj;
    if constexpr (image) {
      const Double8 length = zero + box_length, half = zero + 0.5 * box_length;
      const Double8 over = dx > half ? length : zero, under = dx < -half ? length : zero;
      dx = dx - over + under;
    }
    const Double8 dy = yi[p] - yj;
    Double8 r2 = dx * dx + dy * dy;
    if constexpr (diagonal) {
      const std::int64_t i0 = 2 * p, i1 = 2 * p + 1;
      const Mask8 upper = Mask8{0, 1, 2, 3, 0, 1, 2, 3} > Mask8{i0, i0, i0, i0, i1, i1, i1, i1};
      r2 = upper ? r2 : zero + far2;
    }
    const Double8 s = pair.force_over_r_tile(r2);
    const Double8 gx = s * dx, gy = s * dy;
    fix[p] += gx;
    fiy[p] += gy;
    fjx += gx;
    fjy += gy;
    if constexpr (with_energy) energy.keep(r2);
  }
  double* fj = f + 8 * static_cast<std::size_t>(cluster_j);
  store4(fj, load4<Double4>(fj) - (low_half(fjx) + high_half(fjx)));
  store4(fj + 4, load4<Double4>(fj + 4) - (low_half(fjy) + high_half(fjy)));
}

// The tiles of i clusters [first, last) into buffer f; with_energy: the r^2 of the pairs
// within the cut-off into *energy_out's buffers (its counts updated).
template <int lanes, class Law, bool with_energy>
[[gnu::always_inline]] inline void cluster_rows(const ClusterPairList& cl, std::size_t first, std::size_t last,
                                                double box_length, const Law& pair, double* f,
                                                TileEnergy* energy_out) {
  const double* xc = cl.positions();
  const double far2 = 4.0 * pair.cutoff2();
  TileEnergy energy = energy_out ? *energy_out : TileEnergy{nullptr, nullptr};
  for (std::size_t q = first; q < last; ++q) {
    const std::int32_t ci = cl.cluster(q);
    const double* pi = xc + 8 * static_cast<std::size_t>(ci);
    const std::size_t boundary = cl.first_boundary(q), end = cl.first_tile(q + 1);
    Double4 sum_x[4], sum_y[4];  // per i, over the j lanes
    if constexpr (lanes == 4) {
      const double xi[4] = {pi[0], pi[1], pi[2], pi[3]}, yi[4] = {pi[4], pi[5], pi[6], pi[7]};
      Double4 fix[4] = {}, fiy[4] = {};
      cluster_tile4<true, true, with_energy>(pair, xc, ci, xi, yi, fix, fiy, f, box_length, far2, energy);
      for (std::size_t k = cl.first_tile(q); k < boundary; ++k) {
        cluster_tile4<false, false, with_energy>(pair, xc, cl.j_cluster(k), xi, yi, fix, fiy, f, box_length, far2,
                                                 energy);
      }
      for (std::size_t k = boundary; k < end; ++k) {
        cluster_tile4<true, false, with_energy>(pair, xc, cl.j_cluster(k), xi, yi, fix, fiy, f, box_length, far2,
                                                energy);
      }
      for (int a = 0; a < 4; ++a) {
        sum_x[a] = fix[a];
        sum_y[a] = fiy[a];
      }
    } else {
      const Double8 xi[2] = {Double8{pi[0], pi[0], pi[0], pi[0], pi[1], pi[1], pi[1], pi[1]},
                             Double8{pi[2], pi[2], pi[2], pi[2], pi[3], pi[3], pi[3], pi[3]}};
      const Double8 yi[2] = {Double8{pi[4], pi[4], pi[4], pi[4], pi[5], pi[5], pi[5], pi[5]},
                             Double8{pi[6], pi[6], pi[6], pi[6], pi[7], pi[7], pi[7], pi[7]}};
      Double8 fix[2] = {}, fiy[2] = {};
      cluster_tile8<true, true, with_energy>(pair, xc, ci, xi, yi, fix, fiy, f, box_length, far2, energy);
      for (std::size_t k = cl.first_tile(q); k < boundary; ++k) {
        cluster_tile8<false, false, with_energy>(pair, xc, cl.j_cluster(k), xi, yi, fix, fiy, f, box_length, far2,
                                                 energy);
      }
      for (std::size_t k = boundary; k < end; ++k) {
        cluster_tile8<true, false, with_energy>(pair, xc, cl.j_cluster(k), xi, yi, fix, fiy, f, box_length, far2,
                                                energy);
      }
      for (int p = 0; p < 2; ++p) {
        sum_x[2 * p] = low_half(fix[p]);
        sum_x[2 * p + 1] = high_half(fix[p]);
        sum_y[2 * p] = low_half(fiy[p]);
        sum_y[2 * p + 1] = high_half(fiy[p]);
      }
    }
    double* fi = f + 8 * static_cast<std::size_t>(ci);
    for (int a = 0; a < 4; ++a) {
      fi[a] += (sum_x[a][0] + sum_x[a][1]) + (sum_x[a][2] + sum_x[a][3]);
      fi[4 + a] += (sum_y[a][0] + sum_y[a][1]) + (sum_y[a][2] + sum_y[a][3]);
    }
  }
  if constexpr (with_energy) *energy_out = energy;
}

// Which build of the kernel runs: the best the CPU has, or the one named by the
// environment variable SUSPENSION_CLUSTER_ISA = baseline | avx2 | avx512 (tests and
// benchmarks: every build gives the same bits).
enum class ClusterIsa { baseline, avx2, avx512 };
ClusterIsa cluster_isa();

template <class Law, bool with_energy>
void cluster_rows_baseline(const ClusterPairList& cl, std::size_t first, std::size_t last, double box_length,
                           const Law& pair, double* f, TileEnergy* energy_out) {
  cluster_rows<4, Law, with_energy>(cl, first, last, box_length, pair, f, energy_out);
}
#if defined(__x86_64__) || defined(__i386__)
// The same compiled for AVX2 and for AVX-512 (8 lanes), chosen at run time. Neither
// enables FMA contraction (ISO C++ mode: -ffp-contract=off), so the bits are the baseline's.
template <class Law, bool with_energy>
__attribute__((target("avx2"))) void cluster_rows_avx2(const ClusterPairList& cl, std::size_t first,
                                                       std::size_t last, double box_length, const Law& pair,
                                                       double* f, TileEnergy* energy_out) {
  cluster_rows<4, Law, with_energy>(cl, first, last, box_length, pair, f, energy_out);
}
// GCC contracts inside a target("avx512f") function unless told not to; clang has no optimize
// attribute and is kept from contracting by -ffp-contract=off for the whole project (CMakeLists.txt).
#if defined(__clang__)
#define SUSPENSION_AVX512_NO_CONTRACT __attribute__((target("avx512f")))
#else
#define SUSPENSION_AVX512_NO_CONTRACT __attribute__((target("avx512f"), optimize("fp-contract=off")))
#endif
template <class Law, bool with_energy>
SUSPENSION_AVX512_NO_CONTRACT void cluster_rows_avx512(const ClusterPairList& cl, std::size_t first,
                                                            std::size_t last, double box_length, const Law& pair,
                                                            double* f, TileEnergy* energy_out) {
  cluster_rows<8, Law, with_energy>(cl, first, last, box_length, pair, f, energy_out);
}
#endif

template <class Law, bool with_energy>
void cluster_rows_dispatch(const ClusterPairList& cl, std::size_t first, std::size_t last, double box_length,
                           const Law& pair, double* f, TileEnergy* energy_out) {
#if defined(__x86_64__) || defined(__i386__)
  static const ClusterIsa isa = cluster_isa();
  if (isa == ClusterIsa::avx512) return cluster_rows_avx512<Law, with_energy>(cl, first, last, box_length, pair, f, energy_out);
  if (isa == ClusterIsa::avx2) return cluster_rows_avx2<Law, with_energy>(cl, first, last, box_length, pair, f, energy_out);
#endif
  cluster_rows_baseline<Law, with_energy>(cl, first, last, box_length, pair, f, energy_out);
}
}  // namespace detail

// The cluster tiles of chunk t into buffer t (every thread of a region calls it for its
// chunks; no barrier at the end). `energy` (optional): per chunk, the chunk's pair energy.
template <class Law>
void compute_cluster_forces_team(const ClusterPairList& cl, const ChannelBox& box, ClusterForces& acc,
                                 double* energy, const Law& law_ref) {
  const Law law = law_ref;  // a local copy: the stores to f cannot alias it
  const int chunks = acc.chunks();
  for_own_chunks(chunks, [&](int t) {
    const auto [lo, hi] = cl.touched(t);
    double* f = acc.f(t);
    std::fill(f + 8 * lo, f + 8 * hi, 0.0);
    const auto [first, last] = cl.chunk(t);
    if (energy) {
      // Room for every pair of the chunk's tiles (16 per tile) and a tile's writes past the counts.
      const std::size_t pairs = 16 * (cl.first_tile(last) - cl.first_tile(first) + (last - first)) + 16;
      detail::TileEnergy e{acc.inner_r2(t, pairs), acc.outer_r2(t, pairs), 0, 0, law.cutoff2(), 0.0};
      if constexpr (TwoBranchEnergy<Law>) {
        e.branch2 = law.energy_branch2();
      } else {
        e.branch2 = 2.0 * law.cutoff2();  // one buffer: every pair within the cut-off is "inner"
      }
      detail::cluster_rows_dispatch<Law, true>(cl, first, last, box.length, law, f, &e);
      energy[t] = pair_energy_sum(law, e.inner, e.inner_count, e.outer, e.outer_count);
    } else {
      detail::cluster_rows_dispatch<Law, false>(cl, first, last, box.length, law, f, nullptr);
    }
  });
}

// The cluster force on particle i after compute_cluster_forces_team: the buffers of the
// chunks that touch its cluster, summed in chunk order.
inline void cluster_force(const ClusterPairList& cl, const ClusterForces& acc, std::size_t i, double& fx,
                          double& fy) {
  const auto o = static_cast<std::size_t>(cl.offset(i));
  const std::size_t c = o / 8;
  if (acc.chunks() == 1) {  // (a cluster no tile touches, e.g. an inner ring's, has no cluster force)
    const auto [lo, hi] = cl.touched(0);
    const bool in = c >= lo && c < hi;
    fx = in ? acc.f(0)[o] : 0.0;
    fy = in ? acc.f(0)[o + 4] : 0.0;
    return;
  }
  double sx = 0.0, sy = 0.0;
  for (int t = 0; t < acc.chunks(); ++t) {
    const auto [lo, hi] = cl.touched(t);
    if (c >= lo && c < hi) {
      sx += acc.f(t)[o];
      sy += acc.f(t)[o + 4];
    }
  }
  fx = sx;
  fy = sy;
}

}  // namespace suspension::particles
