// Disc placement (see placement.hpp).
#include <suspension/core/error.hpp>
#include <suspension/rigid/placement.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>

namespace suspension::rigid {

Placement placement_from_name(const std::string& name) {
  if (name == "random") return Placement::random;
  if (name == "lattice") return Placement::lattice;
  if (name == "auto") return Placement::automatic;
  if (name == "packed") return Placement::packed;
  throw Error("placement: unknown name '" + name + "'; allowed: random, lattice, auto, packed");
}

std::string placement_name(Placement p) {
  switch (p) {
    case Placement::random: return "random";
    case Placement::lattice: return "lattice";
    case Placement::automatic: return "auto";
    case Placement::packed: return "packed";
  }
  return "auto";
}

Placement resolve_placement(Placement p, double concentration) {
  if (p != Placement::automatic) return p;
  return concentration <= 0.4 ? Placement::random : Placement::lattice;
}

std::vector<DiscCentre> place_random(const particles::ChannelBox& box, std::size_t count,
                                     const PlacementRule& rule, particles::Random& random) {
  std::vector<DiscCentre> placed;
  placed.reserve(count);
  const double low = rule.radius + rule.wall_clearance;
  const double high = box.length - rule.radius - rule.wall_clearance;
  if (count > 0 && !(high > low)) {
    throw Error("disc placement: discs of radius " + std::to_string(rule.radius) +
                " with wall clearance " + std::to_string(rule.wall_clearance) +
                " do not fit across a channel of width " + std::to_string(box.length));
  }
  const double min_distance = 2 * rule.radius + rule.gap;
  const double min2 = min_distance * min_distance;
  std::int64_t attempts = 0;
  while (placed.size() < count) {
    if (attempts >= rule.max_attempts) {
      throw Error("random disc placement: placed only " + std::to_string(placed.size()) + " of " +
                  std::to_string(count) + " discs without overlap after " + std::to_string(attempts) +
                  " attempts; lower the concentration or use placement: lattice");
    }
    ++attempts;
    const DiscCentre trial{random.uniform(0.0, box.length), random.uniform(low, high)};
    const bool free = std::none_of(placed.begin(), placed.end(), [&](const DiscCentre& p) {
      const double dx = box.minimum_image(trial.x - p.x), dy = trial.y - p.y;
      return dx * dx + dy * dy < min2;
    });
    if (free) placed.push_back(trial);
  }
  return placed;
}

std::vector<DiscCentre> place_lattice(const particles::ChannelBox& box, std::size_t count,
                                      const PlacementRule& rule, particles::Random& random) {
  if (count == 0) return {};
  const auto n = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(count)) - 1e-9));
  const double pitch = box.length / static_cast<double>(n);
  const double min_distance = 2 * rule.radius + rule.gap;
  if (pitch < min_distance) {
    const auto fit = static_cast<std::size_t>(std::floor(box.length / min_distance));
    throw Error("lattice disc placement: " + std::to_string(count) + " discs need a " + std::to_string(n) +
                " x " + std::to_string(n) + " square lattice of pitch " + std::to_string(pitch) +
                ", less than 2R + gap = " + std::to_string(min_distance) + "; at most " +
                std::to_string(fit * fit) + " discs fit");
  }
  if (0.5 * pitch < rule.radius + rule.wall_clearance) {
    throw Error("lattice disc placement: the outer rows of the " + std::to_string(n) + " x " +
                std::to_string(n) + " lattice come closer than the wall clearance " +
                std::to_string(rule.wall_clearance) + " to a wall");
  }
  // Choose which sites stay empty: a seeded shuffle of the sites, keep the first `count`,
  // then restore the lattice order (row by row) so the output is easy to read.
  std::vector<std::size_t> sites(n * n);
  std::iota(sites.begin(), sites.end(), std::size_t{0});
  for (std::size_t k = sites.size() - 1; k > 0; --k) std::swap(sites[k], sites[random.below(k + 1)]);
  sites.resize(count);
  std::sort(sites.begin(), sites.end());
  std::vector<DiscCentre> placed;
  placed.reserve(count);
  for (std::size_t s : sites) {
    const double i = static_cast<double>(s % n), j = static_cast<double>(s / n);
    placed.push_back({(i + 0.5) * pitch, (j + 0.5) * pitch});
  }
  return placed;
}

std::vector<DiscCentre> place_packed(const particles::ChannelBox& box, std::size_t count,
                                     const PlacementRule& rule, particles::Random& random) {
  if (count == 0) return {};
  const double low = rule.radius + rule.wall_clearance;
  const double high = box.length - rule.radius - rule.wall_clearance;
  if (!(high > low)) {
    throw Error("packed disc placement: discs of radius " + std::to_string(rule.radius) + " with wall clearance " +
                std::to_string(rule.wall_clearance) + " do not fit across a channel of width " +
                std::to_string(box.length));
  }
  std::vector<DiscCentre> c(count);
  for (auto& p : c) p = {random.uniform(0.0, box.length), random.uniform(low, high)};
  const double target = 2 * rule.radius + rule.gap;
  constexpr double start = 0.5, growth = 0.005, overshoot = 1e-4;
  constexpr int sweeps_per_step = 4000, mc_sweeps = 500;
  // One sweep at the required distance d: returns whether some pair was closer than d.
  auto sweep = [&](double d) {
    bool overlap = false;
    const double push = d * (1 + overshoot);
    for (std::size_t i = 0; i < count; ++i) {
      for (std::size_t j = i + 1; j < count; ++j) {
        double dx = box.minimum_image(c[j].x - c[i].x), dy = c[j].y - c[i].y;
        const double r = std::sqrt(dx * dx + dy * dy);
        if (r >= d) continue;
        overlap = true;
        if (r < 1e-12 * d) {  // coincident centres: a random direction
          const double phi = random.uniform(0.0, 2 * std::numbers::pi);
          dx = std::cos(phi);
          dy = std::sin(phi);
        } else {
          dx /= r;
          dy /= r;
        }
        // Each of the two moves by half the missing distance (the wall clamp may take
        // some of it back; the next sweep finishes the job).
        const double half = 0.5 * (push - r);
        c[i].x = box.wrap(c[i].x - half * dx);
        c[i].y = std::clamp(c[i].y - half * dy, low, high);
        c[j].x = box.wrap(c[j].x + half * dx);
        c[j].y = std::clamp(c[j].y + half * dy, low, high);
      }
    }
    return overlap;
  };
  for (double scale = start;; scale = std::min(1.0, scale + growth)) {
    int sweeps = 0;
    while (sweep(scale * target)) {
      if (++sweeps >= sweeps_per_step) {
        throw Error("packed disc placement: " + std::to_string(count) + " discs jammed at " +
                    std::to_string(scale) + " of the required centre distance 2R + gap = " +
                    std::to_string(target) + " (no configuration without overlap found); lower the "
                    "concentration, disc_gap or wall_clearance");
      }
    }
    if (scale >= 1.0) break;
  }
  // Compression leaves every disc touching a neighbour at exactly 2R + gap (a contact
  // network, not a typical configuration). Hard-disc Monte Carlo at the final size
  // (uniform trial moves in a square of side 2 delta, rejected on any overlap or outside
  // the strip; delta adapted towards ~40% acceptance) turns it into an equilibrium
  // hard-disc configuration at that density: the contacts open into a spread of gaps.
  double delta = 0.1 * target;
  const double target2 = target * target;
  for (int s = 0; s < mc_sweeps; ++s) {
    int accepted = 0;
    for (std::size_t i = 0; i < count; ++i) {
      const DiscCentre trial{box.wrap(c[i].x + random.uniform(-delta, delta)), c[i].y + random.uniform(-delta, delta)};
      if (trial.y < low || trial.y > high) continue;
      bool free = true;
      for (std::size_t j = 0; j < count && free; ++j) {
        if (j == i) continue;
        const double dx = box.minimum_image(trial.x - c[j].x), dy = trial.y - c[j].y;
        free = dx * dx + dy * dy >= target2;
      }
      if (free) {
        c[i] = trial;
        ++accepted;
      }
    }
    const double rate = static_cast<double>(accepted) / static_cast<double>(count);
    delta = std::clamp(delta * (rate > 0.4 ? 1.1 : 0.9), 1e-4 * target, 0.5 * target);
  }
  return c;
}

std::vector<DiscCentre> place_discs(Placement p, double concentration, const particles::ChannelBox& box,
                                    std::size_t count, const PlacementRule& rule, particles::Random& random) {
  switch (resolve_placement(p, concentration)) {
    case Placement::random: return place_random(box, count, rule, random);
    case Placement::packed: return place_packed(box, count, rule, random);
    default: return place_lattice(box, count, rule, random);
  }
}

double minimum_centre_distance(const particles::ChannelBox& box, const std::vector<double>& x,
                               const std::vector<double>& y) {
  double best2 = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < x.size(); ++i) {
    for (std::size_t j = i + 1; j < x.size(); ++j) {
      const double dx = box.minimum_image(x[i] - x[j]), dy = y[i] - y[j];
      best2 = std::min(best2, dx * dx + dy * dy);
    }
  }
  return std::sqrt(best2);
}

}  // namespace suspension::rigid
