// The hydrodynamic radius of the discs from the fluid density around them (see
// disc_density.hpp for the estimator and its error).
#include "disc_density.hpp"

#include <suspension/core/error.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

namespace suspension::channel {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr std::size_t scalar_count = 5;

// SplitMix64: the ghost grid's offset of measurement `k` (never the simulation's RNG).
double hashed_uniform(std::uint64_t k) {
  std::uint64_t z = k + 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-53;
}

// Nearest disc centre within `reach` of a point: discs binned in square cells of side
// >= reach (periodic in x), so the 3 x 3 neighbourhood holds every disc within reach.
// Each cell keeps the discs of its neighbourhood in one list (built once per
// measurement), so a point scans one contiguous list; the nearest squared distance is a
// minimum of the same numbers in any order (issue 14: ~50 000 points per measurement).
class DiscCells {
 public:
  DiscCells(const std::vector<double>& x, const std::vector<double>& y, double length, double reach)
      : x_(x), y_(y), length_(length), half_(0.5 * length), reach2_(reach * reach) {
    cells_ = std::max(1, static_cast<int>(std::floor(length / reach)));
    if (cells_ < 3) cells_ = 1;  // too few cells: every point checks every disc
    side_ = length / cells_;
    const auto cells = static_cast<std::size_t>(cells_ * cells_);
    std::vector<std::vector<std::uint32_t>> bins(cells);
    for (std::size_t n = 0; n < x.size(); ++n) bins[cell_of(x[n], y[n])].push_back(static_cast<std::uint32_t>(n));
    start_.assign(cells + 1, 0);
    for (int cy = 0; cy < cells_; ++cy) {
      for (int cx = 0; cx < cells_; ++cx) {
        auto add = [&](const std::vector<std::uint32_t>& bin) { near_.insert(near_.end(), bin.begin(), bin.end()); };
        if (cells_ == 1) {
          add(bins[0]);
        } else {
          for (int j = std::max(0, cy - 1); j <= std::min(cells_ - 1, cy + 1); ++j) {
            for (int i = cx - 1; i <= cx + 1; ++i) add(bins[static_cast<std::size_t>(j * cells_ + (i + cells_) % cells_)]);
          }
        }
        start_[static_cast<std::size_t>(cy * cells_ + cx) + 1] = near_.size();
      }
    }
  }
  // Squared distance to the nearest disc within reach, or +inf.
  double nearest2(double px, double py) const {
    double best = std::numeric_limits<double>::infinity();
    const std::size_t cell = cells_ == 1 ? 0 : cell_of(px, py);
    for (std::size_t k = start_[cell]; k < start_[cell + 1]; ++k) {
      const std::size_t n = near_[k];
      double dx = px - x_[n];
      if (cells_ == 1) {
        dx -= length_ * nearest_integer(dx / length_);  // minimum image along x
      } else {
        // The same image without the division: it differs from the line above only for
        // |dx| within an ulp of L/2, where both images lie >= L/2 >= 1.5 reach away (L >= 3
        // cells of side >= reach), beyond reach either way: the result is the same.
        dx = dx > half_ ? dx - length_ : dx < -half_ ? dx + length_ : dx;
      }
      const double dy = py - y_[n];
      const double d2 = dx * dx + dy * dy;
      if (d2 < best) best = d2;
    }
    return best < reach2_ ? best : std::numeric_limits<double>::infinity();
  }

 private:
  int column(double px) const {
    const double w = px - length_ * std::floor(px / length_);
    return std::clamp(static_cast<int>(w / side_), 0, cells_ - 1);
  }
  int row(double py) const { return std::clamp(static_cast<int>(std::floor(py / side_)), 0, cells_ - 1); }
  std::size_t cell_of(double px, double py) const {
    return static_cast<std::size_t>(row(py) * cells_ + column(px));
  }
  // std::round(q) (halves away from zero) without a libm call for |q| < 1.5, the case of
  // wrapped positions (|q| < 1); std::round beyond.
  static double nearest_integer(double q) {
    if (!(std::fabs(q) < 1.5)) return std::round(q);
    return static_cast<double>(static_cast<int>(q >= 0.5) - static_cast<int>(q <= -0.5));
  }
  const std::vector<double>& x_;
  const std::vector<double>& y_;
  double length_, half_, reach2_;
  int cells_ = 1;
  double side_ = 1;
  std::vector<std::size_t> start_;    // cell c's neighbourhood: near_[start_[c], start_[c + 1])
  std::vector<std::uint32_t> near_;   // disc indices
};

}  // namespace

void DiscDensityAccumulator::Sums::add(const Sums& o) {
  if (fluid.empty()) {
    fluid.assign(o.fluid.size(), 0.0);
    ghost.assign(o.ghost.size(), 0.0);
    centre.assign(o.centre.size(), 0.0);
  }
  for (std::size_t k = 0; k < fluid.size(); ++k) {
    fluid[k] += o.fluid[k];
    ghost[k] += o.ghost[k];
  }
  for (std::size_t k = 0; k < centre.size(); ++k) centre[k] += o.centre[k];
  weight += o.weight;
  centres += o.centres;
  far_fluid += o.far_fluid;
  far_ghost += o.far_ghost;
  core_fluid += o.core_fluid;
  disc_measurements += o.disc_measurements;
  measurements += o.measurements;
}

DiscDensityAccumulator::DiscDensityAccumulator(const DiscDensityGeometry& geometry, std::int64_t interval,
                                               std::int64_t block_samples)
    : geometry_(geometry), interval_(interval), block_samples_(block_samples) {
  const double a = geometry.distance;
  if (!(a > 0) || !(geometry.length > 0) || !(geometry.ring_radius > a) || !(geometry.bin_width > 0) ||
      !(geometry.window > 0) || !(geometry.ghost_spacing > 0) || geometry.centre_bins < 1 || interval < 1 ||
      block_samples < 1) {
    throw Error("disc density: invalid geometry (a = " + std::to_string(a) + ", L = " +
                std::to_string(geometry.length) + ", ring radius = " + std::to_string(geometry.ring_radius) + ")");
  }
  core_ = geometry.ring_radius - a;  // the inner ring: no fluid inside
  outer_ = geometry.ring_radius + geometry.window * a;
  bins_ = static_cast<int>(std::ceil((outer_ - core_) / (geometry.bin_width * a) - 1e-9));
}

void DiscDensityAccumulator::add(std::int64_t sample_index, const Snapshot& s) {
  if (!enabled() || s.disc_x.empty()) return;
  const auto n = static_cast<std::size_t>(bins_);
  const std::int64_t index = sample_index / block_samples_;
  if (block_index_.empty() || block_index_.back() != index) {
    block_index_.push_back(index);
    fluid_.resize(fluid_.size() + n, 0.0);
    ghost_.resize(ghost_.size() + n, 0.0);
    scalars_.resize(scalars_.size() + scalar_count, 0.0);
    centre_.resize(centre_.size() + static_cast<std::size_t>(geometry_.centre_bins), 0.0);
    weight_.resize(weight_.size() + 2, 0.0);
  }
  double* fluid = &fluid_[fluid_.size() - n];
  double* ghost = &ghost_[ghost_.size() - n];
  double* scalars = &scalars_[scalars_.size() - scalar_count];

  const double a = geometry_.distance, length = geometry_.length;
  const double band = geometry_.wall_band * a, width = geometry_.bin_width * a;
  const DiscCells cells(s.disc_x, s.disc_y, length, outer_);
  const double core2 = core_ * core_;
  // One point (fluid or ghost) into the sums; returns nothing, counts into `bin_counts`.
  auto place = [&](double px, double py, double* bin_counts, double& far, bool count_core) {
    if (py < band || py > length - band) return;
    const double d2 = cells.nearest2(px, py);
    if (!std::isfinite(d2)) {
      far += 1.0;
      return;
    }
    if (d2 < core2) {
      if (count_core) scalars[2] += 1.0;
      return;
    }
    const auto k = std::min(n - 1, static_cast<std::size_t>((std::sqrt(d2) - core_) / width));
    bin_counts[k] += 1.0;
  };
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    if (s.kind[i] == 0) place(s.x[i], s.y[i], fluid, scalars[0], true);
  }
  // The ghost grid: spacing h, one random offset per measurement (hash of the sample).
  const double h = geometry_.ghost_spacing * a;
  const auto key = static_cast<std::uint64_t>(sample_index);
  const double ox = hashed_uniform(2 * key) * h, oy = hashed_uniform(2 * key + 1) * h;
  const auto columns = static_cast<std::int64_t>(std::floor(length / h));
  const double hx = length / static_cast<double>(columns);  // the period holds a whole number of columns
  for (std::int64_t j = 0;; ++j) {
    const double py = oy + static_cast<double>(j) * h;
    if (py > length) break;
    for (std::int64_t i = 0; i < columns; ++i) {
      place(ox * hx / h + static_cast<double>(i) * hx, py, ghost, scalars[1], false);
    }
  }
  scalars[3] += static_cast<double>(s.disc_x.size());
  scalars[4] += 1.0;
  // Where the discs are: their centres' y, and the shear weight w(y_c) (header).
  const auto cb = static_cast<std::size_t>(geometry_.centre_bins);
  double* centre = &centre_[centre_.size() - cb];
  double* weight = &weight_[weight_.size() - 2];
  const double ring2 = geometry_.ring_radius * geometry_.ring_radius;
  for (double yc : s.disc_y) {
    const double u = yc - 0.5 * length;
    weight[0] += 12.0 * (u * u + 0.25 * ring2) / (length * length);
    weight[1] += 1.0;
    const double bin = std::floor(yc / length * static_cast<double>(cb));
    centre[static_cast<std::size_t>(std::clamp(bin, 0.0, static_cast<double>(cb - 1)))] += 1.0;
  }
}

DiscDensityAccumulator::Sums DiscDensityAccumulator::block_sums(std::size_t b) const {
  const auto n = static_cast<std::size_t>(bins_);
  Sums s;
  s.fluid.assign(fluid_.begin() + static_cast<std::ptrdiff_t>(b * n),
                 fluid_.begin() + static_cast<std::ptrdiff_t>((b + 1) * n));
  s.ghost.assign(ghost_.begin() + static_cast<std::ptrdiff_t>(b * n),
                 ghost_.begin() + static_cast<std::ptrdiff_t>((b + 1) * n));
  const double* v = &scalars_[b * scalar_count];
  s.far_fluid = v[0];
  s.far_ghost = v[1];
  s.core_fluid = v[2];
  s.disc_measurements = v[3];
  s.measurements = v[4];
  const auto cb = static_cast<std::size_t>(geometry_.centre_bins);
  s.centre.assign(centre_.begin() + static_cast<std::ptrdiff_t>(b * cb),
                  centre_.begin() + static_cast<std::ptrdiff_t>((b + 1) * cb));
  s.weight = weight_[2 * b];
  s.centres = weight_[2 * b + 1];
  return s;
}

double DiscDensityAccumulator::radius_from(const Sums& s) const {
  if (!(s.far_ghost > 0) || !(s.disc_measurements > 0)) return nan;
  const double a = geometry_.distance;
  const double h = geometry_.ghost_spacing * a;
  const double columns = std::floor(geometry_.length / h);
  const double cell = (geometry_.length / columns) * h;  // area of one ghost point
  const double bulk = s.far_fluid / (s.far_ghost * cell);
  if (!(bulk > 0)) return nan;
  const double width = geometry_.bin_width * a;
  // The running Gibbs area up to the outer edge r_k+1 of bin k,
  //   A(r_k+1) = pi r_core^2 - (fluid inside r_core)/n_b + sum_j<=k (1 - g_j) pi (r_j+1^2 - r_j^2),
  // oscillates with the fluid's layers (period ~ a, amplitude ~ 0.1 a in R_h at 3a from
  // the ring); its mean over r_k+1 in (ring + average_from a, ring + window a] (about two
  // periods) cancels most of the oscillation: that mean is pi R_h^2.
  double area = std::numbers::pi * core_ * core_ - s.core_fluid / (bulk * s.disc_measurements);
  double sum = 0, terms = 0;
  const double from = geometry_.ring_radius + geometry_.average_from * a;
  for (int k = 0; k < bins_; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    const double r0 = core_ + k * width, r1 = std::min(outer_, r0 + width);
    const double annulus = std::numbers::pi * (r1 * r1 - r0 * r0);
    if (!(s.ghost[kk] > 0)) {
      if (s.fluid[kk] > 0) return nan;  // fluid where no area was seen: too few measurements
      area += annulus;                  // a bin never reached (no measurement): excluded
      if (r1 > from + 1e-9 * a) {
        sum += area;
        terms += 1;
      }
      continue;
    }
    const double g = s.fluid[kk] / (bulk * s.ghost[kk] * cell);
    area += (1.0 - g) * annulus;
    if (r1 > from + 1e-9 * a) {
      sum += area;
      terms += 1;
    }
  }
  const double mean = terms > 0 ? sum / terms : area;
  return mean > 0 ? std::sqrt(mean / std::numbers::pi) : nan;
}

HydrodynamicRadius DiscDensityAccumulator::estimate(std::int64_t first_sample) const {
  HydrodynamicRadius out;
  out.radius = out.radius_stderr = out.bulk_density = nan;
  if (!enabled()) {
    out.note = "no discs";
    return out;
  }
  std::vector<std::size_t> used;
  for (std::size_t b = 0; b < block_index_.size(); ++b) {
    if (block_index_[b] * block_samples_ >= first_sample) used.push_back(b);
  }
  Sums total;
  for (std::size_t b : used) total.add(block_sums(b));
  const double a = geometry_.distance, width = geometry_.bin_width * a;
  const double h = geometry_.ghost_spacing * a;
  const double columns = std::floor(geometry_.length / h);
  const double cell = (geometry_.length / columns) * h;
  out.measurements = static_cast<std::int64_t>(total.measurements);
  if (used.empty()) {
    out.note = "no density measurement in the window";
    return out;
  }
  out.bulk_area_fraction =
      total.far_ghost * cell / (total.measurements * geometry_.length * geometry_.length);
  out.bulk_density = total.far_ghost > 0 ? total.far_fluid / (total.far_ghost * cell) : nan;
  out.radius = radius_from(total);
  for (int k = 0; k < bins_; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    out.r.push_back(core_ + (k + 0.5) * width);
    out.g.push_back(total.ghost[kk] > 0 && out.bulk_density > 0
                        ? total.fluid[kk] / (out.bulk_density * total.ghost[kk] * cell)
                        : nan);
  }
  // Where the discs are.
  out.centre_measurements = static_cast<std::int64_t>(total.centres);
  out.shear_weight = total.centres > 0 ? total.weight / total.centres : nan;
  out.shear_weight_stderr = nan;
  if (total.centres > 0) {
    const double width_y = geometry_.length / static_cast<double>(geometry_.centre_bins);
    for (int k = 0; k < geometry_.centre_bins; ++k) {
      out.centre_y.push_back((k + 0.5) * width_y);
      out.centre_density.push_back(total.centre[static_cast<std::size_t>(k)] / (total.centres * width_y));
    }
  }
  // Jackknife over G groups of consecutive blocks.
  const std::size_t groups = std::min<std::size_t>(16, used.size());
  out.groups = static_cast<std::int64_t>(groups);
  if (groups >= 2) {
    std::vector<Sums> group(groups);
    for (std::size_t u = 0; u < used.size(); ++u) group[u * groups / used.size()].add(block_sums(used[u]));
    std::vector<double> leave_out(groups), leave_out_w(groups);
    double mean = 0, mean_w = 0;  // a leave-one-out set without centres makes <w>'s error NaN
    for (std::size_t g = 0; g < groups; ++g) {
      Sums rest;
      for (std::size_t o = 0; o < groups; ++o) {
        if (o != g) rest.add(group[o]);
      }
      leave_out[g] = radius_from(rest);
      mean += leave_out[g] / static_cast<double>(groups);
      leave_out_w[g] = rest.centres > 0 ? rest.weight / rest.centres : nan;
      mean_w += leave_out_w[g] / static_cast<double>(groups);
    }
    const double factor = static_cast<double>(groups - 1) / static_cast<double>(groups);
    double var = 0, var_w = 0;
    for (double v : leave_out) var += (v - mean) * (v - mean);
    for (double v : leave_out_w) var_w += (v - mean_w) * (v - mean_w);
    out.radius_stderr = std::sqrt(var * factor);
    out.shear_weight_stderr = std::sqrt(var_w * factor);
  }
  if (!(total.far_ghost > 0)) {
    out.note = "no bulk region (every point lies within r_max of a disc or in a wall band)";
  } else if (out.bulk_area_fraction < 0.02) {
    out.note = "bulk region below 2% of the channel: n_b uncertain";
  } else if (groups < 8) {
    out.note = "fewer than 8 jackknife groups in the window";
  }
  out.reliable = out.note.empty() && std::isfinite(out.radius);
  return out;
}

void DiscDensityAccumulator::write(h5::File& file, const std::string& group) const {
  file.create_group(group);
  const auto& g = geometry_;
  file.set_attribute(group, "length", g.length);
  file.set_attribute(group, "distance", g.distance);
  file.set_attribute(group, "ring_radius", g.ring_radius);
  file.set_attribute(group, "window", g.window);
  file.set_attribute(group, "average_from", g.average_from);
  file.set_attribute(group, "wall_band", g.wall_band);
  file.set_attribute(group, "bin_width", g.bin_width);
  file.set_attribute(group, "ghost_spacing", g.ghost_spacing);
  file.set_attribute(group, "centre_bins", static_cast<std::int64_t>(g.centre_bins));
  file.set_attribute(group, "interval", interval_);
  file.set_attribute(group, "block_samples", block_samples_);
  file.write(group + "/block_index", block_index_);
  file.write(group + "/fluid", fluid_);
  file.write(group + "/ghost", ghost_);
  file.write(group + "/scalars", scalars_);
  file.write(group + "/centre", centre_);
  file.write(group + "/weight", weight_);
}

DiscDensityAccumulator DiscDensityAccumulator::read(const h5::File& file, const std::string& group) {
  DiscDensityGeometry g;
  g.length = file.attribute_double(group, "length");
  g.distance = file.attribute_double(group, "distance");
  g.ring_radius = file.attribute_double(group, "ring_radius");
  g.window = file.attribute_double(group, "window");
  g.average_from = file.attribute_double(group, "average_from");
  g.wall_band = file.attribute_double(group, "wall_band");
  g.bin_width = file.attribute_double(group, "bin_width");
  g.ghost_spacing = file.attribute_double(group, "ghost_spacing");
  // A checkpoint of a binary before the disc-centre record: the default bins, and its
  // blocks hold no centres (they count nothing in <w> and the histogram).
  const bool centres = file.exists(group + "/centre");
  if (centres) g.centre_bins = static_cast<int>(file.attribute_int(group, "centre_bins"));
  DiscDensityAccumulator d(g, file.attribute_int(group, "interval"), file.attribute_int(group, "block_samples"));
  d.block_index_ = file.read_ints(group + "/block_index");
  d.fluid_ = file.read_doubles(group + "/fluid");
  d.ghost_ = file.read_doubles(group + "/ghost");
  d.scalars_ = file.read_doubles(group + "/scalars");
  const auto blocks = d.block_index_.size(), n = static_cast<std::size_t>(d.bins_);
  const auto cb = static_cast<std::size_t>(g.centre_bins);
  if (centres) {
    d.centre_ = file.read_doubles(group + "/centre");
    d.weight_ = file.read_doubles(group + "/weight");
  } else {
    d.centre_.assign(blocks * cb, 0.0);
    d.weight_.assign(blocks * 2, 0.0);
  }
  if (d.fluid_.size() != blocks * n || d.ghost_.size() != blocks * n || d.scalars_.size() != blocks * scalar_count ||
      d.centre_.size() != blocks * cb || d.weight_.size() != blocks * 2) {
    throw Error(file.path().string() + ": the disc-density checkpoint in " + group + " is inconsistent");
  }
  return d;
}

}  // namespace suspension::channel
