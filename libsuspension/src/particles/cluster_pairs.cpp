// Cluster-pair list (see cluster_pairs.hpp): the build.
#include <suspension/core/error.hpp>
#include <suspension/particles/cluster_pairs.hpp>

#include <cmath>
#include <cstdlib>
#include <string>

namespace suspension::particles {

namespace detail {
ClusterIsa cluster_isa() {
#if defined(__x86_64__) || defined(__i386__)
  ClusterIsa best = ClusterIsa::baseline;
  if (__builtin_cpu_supports("avx2")) best = ClusterIsa::avx2;
  if (__builtin_cpu_supports("avx512f")) best = ClusterIsa::avx512;
  if (const char* want = std::getenv("SUSPENSION_CLUSTER_ISA")) {
    const std::string w = want;
    const ClusterIsa asked = w == "avx512" ? ClusterIsa::avx512 : w == "avx2" ? ClusterIsa::avx2 : ClusterIsa::baseline;
    if (w != "avx512" && w != "avx2" && w != "baseline") {
      throw Error("SUSPENSION_CLUSTER_ISA = '" + w + "': allowed baseline, avx2, avx512");
    }
    if (static_cast<int>(asked) > static_cast<int>(best)) {
      throw Error("SUSPENSION_CLUSTER_ISA = " + w + ": this CPU does not have it");
    }
    best = asked;
  }
  return best;
#else
  return ClusterIsa::baseline;
#endif
}
}  // namespace detail

void ClusterPairList::check(const ChannelBox& box, double range, double column_width) {
  const int columns = std::max(1, static_cast<int>(std::floor(box.length / column_width)));
  const double cw = box.length / columns;
  const int reach = static_cast<int>(std::ceil(range / cw));
  if (columns < 2 * reach + 1 || reach > 32) {
    throw Error("cluster-pair kernel: the box (L = " + std::to_string(box.length) + ") is narrower than the " +
                std::to_string(2 * reach + 1) + " columns of width " + std::to_string(cw) +
                " that pairs within the list range " + std::to_string(range) + " span; use pair_kernel: rows4");
  }
}

void ClusterPairList::build(const ChannelBox& box, const std::vector<double>& x, const std::vector<double>& y,
                            const std::vector<Kind>& kind, double range, double skin, double column_width,
                            int chunks) {
  const std::size_t n = x.size();
  const double length = box.length;
  const int columns = std::max(1, static_cast<int>(std::floor(length / column_width)));
  const double cw = length / columns;
  const int reach = static_cast<int>(std::ceil(range / cw));  // columns on each side a pair can span
  check(box, range, column_width);
  // Fine y bins (a quarter of the column width) over the particles' extent.
  const double y0 = box.y_min - range, bin = 0.25 * column_width;
  const int ybins = static_cast<int>(std::ceil((box.y_max + range - y0) / bin)) + 1;
  const auto groups = static_cast<std::size_t>(2 * columns);  // (column, fluid | solid)
  const std::size_t keys = groups * static_cast<std::size_t>(ybins);
  key_.resize(n);
  count_.assign(keys + 1, 0);
  const double per_column = 1.0 / cw, per_bin = 1.0 / bin;
  for (std::size_t i = 0; i < n; ++i) {
    // The column of x mod L (x within a period or two of [0, L); a particle within
    // rounding of a column boundary may land on either side: both are right).
    int col = static_cast<int>(std::floor(x[i] * per_column));
    while (col >= columns) col -= columns;
    while (col < 0) col += columns;
    int yb = static_cast<int>((y[i] - y0) * per_bin);
    yb = std::clamp(yb, 0, ybins - 1);
    const int group = 2 * col + (kind[i] == Kind::fluid ? 0 : 1);
    key_[i] = group * ybins + yb;
    ++count_[static_cast<std::size_t>(key_[i]) + 1];
  }
  for (std::size_t k = 0; k < keys; ++k) count_[k + 1] += count_[k];
  group_first_.assign(groups + 1, 0);  // first cluster of each group
  // Clusters per group: ceil(particles / 4).
  std::size_t clusters = 0;
  for (std::size_t g = 0; g < groups; ++g) {
    group_first_[g] = static_cast<std::int32_t>(clusters);
    const auto m = static_cast<std::size_t>(count_[(g + 1) * static_cast<std::size_t>(ybins)] -
                                            count_[g * static_cast<std::size_t>(ybins)]);
    clusters += (m + width - 1) / width;
  }
  group_first_[groups] = static_cast<std::int32_t>(clusters);
  cluster_count_ = clusters;
  order_.resize(n);
  for (std::size_t i = 0; i < n; ++i) order_[static_cast<std::size_t>(count_[static_cast<std::size_t>(key_[i])]++)] = static_cast<std::int32_t>(i);
  // count_[k] is now the end of key k: group g's particles are order_[start(g) .. start(g + 1)).
  auto group_start = [&](std::size_t g) -> std::size_t {
    return g == 0 ? 0 : static_cast<std::size_t>(count_[g * static_cast<std::size_t>(ybins) - 1]);
  };
  // Positions: real particles at their slot; dummies at distinct points 2 ranges apart,
  // far below the channel (their pairs with anything are beyond the cut-off: zero force).
  xc_.assign(8 * clusters, 0.0);
  offset_.resize(n);
  const double far_y = box.y_min - 1000.0 * range;
  for (std::size_t c = 0; c < clusters; ++c) {
    for (int l = 0; l < width; ++l) {
      xc_[8 * c + static_cast<std::size_t>(l)] = 0.5 * length;
      xc_[8 * c + 4 + static_cast<std::size_t>(l)] = far_y - 2.0 * range * static_cast<double>(4 * c + static_cast<std::size_t>(l));
    }
  }
  lo_x_.assign(clusters, 0.0);
  hi_x_ = lo_y_ = hi_y_ = raw_lo_ = raw_hi_ = lo_x_;
  for (std::size_t g = 0; g < groups; ++g) {
    const std::size_t s0 = group_start(g), s1 = group_start(g + 1);
    for (std::size_t s = s0; s < s1; ++s) {
      const auto i = static_cast<std::size_t>(order_[s]);
      const std::size_t c = static_cast<std::size_t>(group_first_[g]) + (s - s0) / width;
      const std::size_t l = (s - s0) % width;
      offset_[i] = static_cast<std::int32_t>(8 * c + l);
      xc_[8 * c + l] = x[i];
      xc_[8 * c + 4 + l] = y[i];
      // Bounding box in the frame of the cluster's first particle (minimum image along x),
      // and the raw extent along x (for the boundary test).
      const double ref = x[static_cast<std::size_t>(order_[s0 + (s - s0) / width * width])];
      const double xa = ref + box.minimum_image(x[i] - ref);
      if (l == 0) {
        lo_x_[c] = hi_x_[c] = xa;
        lo_y_[c] = hi_y_[c] = y[i];
        raw_lo_[c] = raw_hi_[c] = x[i];
      } else {
        lo_x_[c] = std::min(lo_x_[c], xa);
        hi_x_[c] = std::max(hi_x_[c], xa);
        lo_y_[c] = std::min(lo_y_[c], y[i]);
        hi_y_[c] = std::max(hi_y_[c], y[i]);
        raw_lo_[c] = std::min(raw_lo_[c], x[i]);
        raw_hi_[c] = std::max(raw_hi_[c], x[i]);
      }
    }
  }
  // Per group, the running maximum of the clusters' top and the running minimum (from the
  // end) of their bottom: monotone, so the clusters whose y range can meet [lo, hi] form
  // one window found by binary search (the clusters are ordered by y only to a bin).
  max_hi_y_.resize(clusters);
  min_lo_y_.resize(clusters);
  centre_.resize(4 * clusters);  // per cluster: x and y of the box centre, half width, half height
  for (std::size_t c = 0; c < clusters; ++c) {
    centre_[4 * c] = 0.5 * (lo_x_[c] + hi_x_[c]);
    centre_[4 * c + 1] = 0.5 * (lo_y_[c] + hi_y_[c]);
    centre_[4 * c + 2] = 0.5 * (hi_x_[c] - lo_x_[c]);
    centre_[4 * c + 3] = 0.5 * (hi_y_[c] - lo_y_[c]);
  }
  for (std::size_t g = 0; g < groups; ++g) {
    const auto c0 = static_cast<std::size_t>(group_first_[g]), c1 = static_cast<std::size_t>(group_first_[g + 1]);
    for (std::size_t c = c0; c < c1; ++c) max_hi_y_[c] = c == c0 ? hi_y_[c] : std::max(max_hi_y_[c - 1], hi_y_[c]);
    for (std::size_t c = c1; c-- > c0;) min_lo_y_[c] = c + 1 == c1 ? lo_y_[c] : std::min(min_lo_y_[c + 1], lo_y_[c]);
  }
  // The cluster pairs.
  const double range2 = range * range;
  const double plain_limit = 0.5 * length - skin;
  // Local views (the stores below would otherwise make the compiler reload every member).
  const double* const centre = centre_.data();
  const double* const raw_lo = raw_lo_.data();
  const double* const raw_hi = raw_hi_.data();
  const double* const max_hi_y = max_hi_y_.data();
  const double* const min_lo_y = min_lo_y_.data();
  const std::int32_t* const group_first = group_first_.data();
  const ChannelBox frame = box;
  // Room for every candidate of an i cluster (at most all clusters of 2 reach + 1 columns).
  {
    std::size_t widest = 0;
    for (std::size_t g = 0; g < groups; ++g) {
      widest = std::max(widest, static_cast<std::size_t>(group_first_[g + 1] - group_first_[g]));
    }
    const std::size_t room = 2 * static_cast<std::size_t>(2 * reach + 1) * widest + 1;
    if (plain_.size() < room) plain_.resize(room);
    if (boundary_.size() < room) boundary_.resize(room);
  }
  std::int32_t* const plain_out = plain_.data();
  std::int32_t* const boundary_out = boundary_.data();
  i_cluster_.clear();
  j_cluster_.clear();
  tile_start_.clear();
  boundary_start_.clear();
  for (int col = 0; col < columns; ++col) {
    const auto g = static_cast<std::size_t>(2 * col);
    // Per neighbour group, the first cluster that can meet an i cluster from here on: its
    // running top reaches the lowest bottom of the i clusters still to come (a monotone
    // bound, so the pointer only moves forward).
    std::size_t from[2 * 64 + 2];
    int others[64 + 1];  // the neighbour columns, periodic
    for (int dc = -reach; dc <= reach; ++dc) {
      const int other = ((col + dc) % columns + columns) % columns;
      others[dc + reach] = other;
      for (int solid = 0; solid < 2; ++solid) {
        from[2 * (dc + reach) + solid] = static_cast<std::size_t>(group_first_[static_cast<std::size_t>(2 * other + solid)]);
      }
    }
    for (auto ci = group_first_[g]; ci < group_first_[g + 1]; ++ci) {
      const auto c = static_cast<std::size_t>(ci);
      std::size_t plains = 0, boundaries = 0;
      const double cx = centre_[4 * c], cy = centre_[4 * c + 1], hx = centre_[4 * c + 2], hy = centre_[4 * c + 3];
      const double want_lo = min_lo_y[c] - range, want_hi = hi_y_[c] + range;
      const double raw_lo_c = raw_lo[c], raw_hi_c = raw_hi[c];
      for (int dc = -reach; dc <= reach; ++dc) {
        const int other = others[dc + reach];
        for (int solid = 0; solid < 2; ++solid) {
          const auto h = static_cast<std::size_t>(2 * other + solid);
          const auto c1 = static_cast<std::size_t>(group_first[h + 1]);
          // The window: from the first cluster whose running top reaches the lowest bottom
          // of the i clusters still to come (less the range; the pointer only moves forward)
          // to where the running bottom exceeds this cluster's top plus the range.
          std::size_t& k0 = from[2 * (dc + reach) + solid];
          while (k0 < c1 && max_hi_y[k0] < want_lo) ++k0;
          // A pair of fluid clusters once, from the lower index.
          std::size_t k = solid == 0 ? std::max(k0, c + 1) : k0;
          // Branch-free compaction (about half of the candidates are near): each
          // candidate is written to both lists, a count advances by its outcome.
          for (; k < c1 && min_lo_y[k] <= want_hi; ++k) {
            const double* b = centre + 4 * k;
            // (the boxes are in their first particle's frame: x may be a period apart)
            const double gx = std::max(0.0, std::fabs(frame.minimum_image(cx - b[0])) - (hx + b[2]));
            const double gy = std::max(0.0, std::fabs(cy - b[1]) - (hy + b[3]));
            const bool listed = gx * gx + gy * gy < range2;
            const double spread = std::max(raw_hi_c - raw_lo[k], raw_hi[k] - raw_lo_c);
            const bool plain = spread < plain_limit;
            plain_out[plains] = static_cast<std::int32_t>(k);
            boundary_out[boundaries] = static_cast<std::int32_t>(k);
            plains += static_cast<std::size_t>(listed & plain);
            boundaries += static_cast<std::size_t>(listed & !plain);
          }
        }
      }
      // (in the order found: columns left to right, y upwards in each)
      i_cluster_.push_back(ci);
      tile_start_.push_back(j_cluster_.size());
      j_cluster_.insert(j_cluster_.end(), plain_.begin(), plain_.begin() + static_cast<std::ptrdiff_t>(plains));
      boundary_start_.push_back(j_cluster_.size());
      j_cluster_.insert(j_cluster_.end(), boundary_.begin(), boundary_.begin() + static_cast<std::ptrdiff_t>(boundaries));
    }
  }
  tile_start_.push_back(j_cluster_.size());
  const std::size_t rows = i_cluster_.size();
  tiles_ = j_cluster_.size() + rows;
  // Chunks of about equal tile counts (each i cluster: its list and its diagonal tile).
  const std::size_t parts = static_cast<std::size_t>(chunks < 1 ? 1 : chunks);
  chunk_first_.assign(parts + 1, rows);
  chunk_first_[0] = 0;
  touched_.assign(parts, {0, 0});
  {
    std::size_t t = 1;
    for (std::size_t q = 0; q < rows && t < parts; ++q) {
      const std::size_t done = tile_start_[q] + q;  // tiles before row q
      while (t < parts && done >= tiles_ * t / parts) chunk_first_[t++] = q;
    }
  }
  for (std::size_t t = 0; t < parts; ++t) {
    std::size_t lo = clusters, hi = 0;
    for (std::size_t q = chunk_first_[t]; q < chunk_first_[t + 1]; ++q) {
      lo = std::min(lo, static_cast<std::size_t>(i_cluster_[q]));
      hi = std::max(hi, static_cast<std::size_t>(i_cluster_[q]) + 1);
      for (std::size_t k = tile_start_[q]; k < tile_start_[q + 1]; ++k) {
        lo = std::min(lo, static_cast<std::size_t>(j_cluster_[k]));
        hi = std::max(hi, static_cast<std::size_t>(j_cluster_[k]) + 1);
      }
    }
    touched_[t] = lo < hi ? std::make_pair(lo, hi) : std::make_pair(std::size_t{0}, std::size_t{0});
  }
  ++builds_;
}

}  // namespace suspension::particles
