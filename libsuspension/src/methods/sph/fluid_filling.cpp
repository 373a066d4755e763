// Filling the free space with fluid at rho0 (see fluid_filling.hpp).
#include <suspension/methods/sph/fluid_filling.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace suspension::sph {

std::int64_t fluid_capacity(double length, double spacing, double radius, std::size_t discs) {
  const double own = std::numbers::pi * (radius + 0.5 * spacing) * (radius + 0.5 * spacing);
  return static_cast<std::int64_t>(
      std::llround((length * length - static_cast<double>(discs) * own) / (spacing * spacing)));
}

namespace {
// Distance from a site to a disc centre (minimum image in x) and the offset.
struct Offset {
  double dx, dy, r;
};
Offset offset(const particles::ChannelBox& box, const particles::LatticeSite& s, const rigid::DiscCentre& c) {
  const double dx = box.minimum_image(s.x - c.x), dy = s.y - c.y;
  return {dx, dy, std::sqrt(dx * dx + dy * dy)};
}
}  // namespace

std::vector<particles::LatticeSite> free_lattice_sites(const particles::ChannelBox& box,
                                                       const std::vector<particles::LatticeSite>& lattice,
                                                       double exclusion,
                                                       const std::vector<rigid::DiscCentre>& discs) {
  std::vector<particles::LatticeSite> sites;
  for (const auto& site : lattice) {
    const bool covered = std::any_of(discs.begin(), discs.end(), [&](const rigid::DiscCentre& c) {
      return offset(box, site, c).r < exclusion;
    });
    if (!covered) sites.push_back(site);
  }
  return sites;
}

std::vector<particles::LatticeSite> fill_free_space(const particles::ChannelBox& box,
                                                    const std::vector<particles::LatticeSite>& lattice,
                                                    double spacing, double radius,
                                                    const std::vector<rigid::DiscCentre>& discs) {
  const double own = radius + 0.5 * spacing, ring = radius + 0.9 * spacing;
  std::vector<particles::LatticeSite> kept, moved;
  for (const auto& site : lattice) {
    bool inside = false, crowded = false;
    particles::LatticeSite target = site;
    for (const auto& c : discs) {
      const auto o = offset(box, site, c);
      if (o.r < own) {
        inside = true;
        break;
      }
      if (o.r < ring) {  // push radially out to the first-layer circle
        crowded = true;
        target = {box.wrap(c.x + o.dx * ring / o.r), c.y + o.dy * ring / o.r};
      }
    }
    if (inside) continue;
    (crowded ? moved : kept).push_back(target);
  }
  const double close2 = 0.6 * 0.6 * spacing * spacing;
  std::vector<particles::LatticeSite> out = kept;
  for (const auto& s : moved) {
    if (s.y < 0.4 * spacing || s.y > box.length - 0.4 * spacing) continue;
    const bool near_a_ring = std::any_of(discs.begin(), discs.end(), [&](const rigid::DiscCentre& c) {
      return offset(box, s, c).r < ring - 1e-9 * spacing;
    });
    if (near_a_ring) continue;
    const bool crowding = std::any_of(out.begin(), out.end(), [&](const particles::LatticeSite& o) {
      const double dx = box.minimum_image(s.x - o.x), dy = s.y - o.y;
      return dx * dx + dy * dy < close2;
    });
    if (!crowding) out.push_back(s);
  }
  return out;
}

FluidLattice fluid_at_rest_density(const particles::ChannelBox& box, int columns, double spacing, double radius,
                                   const std::vector<rigid::DiscCentre>& discs) {
  FluidLattice best{columns, fill_free_space(box, particles::make_channel_lattice(columns, spacing, 1).fluid,
                                             spacing, radius, discs)};
  if (discs.empty()) return best;
  const auto target = static_cast<double>(fluid_capacity(box.length, spacing, radius, discs.size()));
  auto miss = [&](std::size_t count) { return std::abs(static_cast<double>(count) - target); };
  for (int n = columns + 1; n <= columns + std::max(1, columns / 10) && static_cast<double>(best.sites.size()) < target;
       ++n) {
    auto sites = fill_free_space(box, particles::make_channel_lattice(n, box.length / n, 1).fluid, spacing, radius, discs);
    if (miss(sites.size()) < miss(best.sites.size())) best = {n, std::move(sites)};
  }
  return best;
}

}  // namespace suspension::sph

namespace suspension::sph {

MeltedFluid melt_fluid(const particles::ChannelBox& box, std::vector<particles::LatticeSite> sites,
                       double min_distance, int sweeps, particles::Random& random) {
  const double length = box.length, d2 = min_distance * min_distance;
  const double low = 0.5 * min_distance, high = length - 0.5 * min_distance;
  // Cells of side >= min_distance (periodic in x, closed in y): a site's conflicts lie in
  // its own and the eight neighbouring cells.
  const int cells = std::max(1, static_cast<int>(std::floor(length / min_distance)));
  const double side = length / cells;
  auto cell_of = [&](const particles::LatticeSite& s) {
    const int cx = std::clamp(static_cast<int>(s.x / side), 0, cells - 1);
    const int cy = std::clamp(static_cast<int>(s.y / side), 0, cells - 1);
    return cy * cells + cx;
  };
  std::vector<std::vector<std::size_t>> members(static_cast<std::size_t>(cells) * cells);
  std::vector<int> home(sites.size());
  for (std::size_t i = 0; i < sites.size(); ++i) {
    home[i] = cell_of(sites[i]);
    members[home[i]].push_back(i);
  }
  auto free_at = [&](std::size_t i, const particles::LatticeSite& t) {
    const int c = cell_of(t), cx = c % cells, cy = c / cells;
    for (int oy = -1; oy <= 1; ++oy) {
      const int y = cy + oy;
      if (y < 0 || y >= cells) continue;
      for (int ox = -1; ox <= 1; ++ox) {
        const int x = ((cx + ox) % cells + cells) % cells;
        for (const std::size_t j : members[static_cast<std::size_t>(y) * cells + x]) {
          if (j == i) continue;
          const double dx = box.minimum_image(t.x - sites[j].x), dy = t.y - sites[j].y;
          if (dx * dx + dy * dy < d2) return false;
        }
      }
    }
    return true;
  };
  std::vector<double> shift_x(sites.size(), 0.0), shift_y(sites.size(), 0.0);
  double delta = 0.1 * min_distance, acceptance = 0.0;
  for (int s = 0; s < sweeps; ++s) {
    std::size_t accepted = 0;
    for (std::size_t i = 0; i < sites.size(); ++i) {
      const double mx = random.uniform(-delta, delta), my = random.uniform(-delta, delta);
      const particles::LatticeSite trial{box.wrap(sites[i].x + mx), sites[i].y + my};
      if (trial.y < low || trial.y > high || !free_at(i, trial)) continue;
      sites[i] = trial;
      shift_x[i] += mx;
      shift_y[i] += my;
      ++accepted;
      const int c = cell_of(trial);
      if (c != home[i]) {
        auto& old = members[home[i]];
        old.erase(std::find(old.begin(), old.end(), i));
        members[c].push_back(i);
        home[i] = c;
      }
    }
    acceptance = sites.empty() ? 0.0 : static_cast<double>(accepted) / static_cast<double>(sites.size());
    delta = std::clamp(delta * (acceptance > 0.4 ? 1.1 : 0.9), 1e-4 * min_distance, 0.5 * min_distance);
  }
  double msd = 0.0;
  for (std::size_t i = 0; i < sites.size(); ++i) msd += shift_x[i] * shift_x[i] + shift_y[i] * shift_y[i];
  const double rms = sites.empty() ? 0.0 : std::sqrt(msd / static_cast<double>(sites.size()));
  return {std::move(sites), rms, acceptance};
}

}  // namespace suspension::sph
