// Disc placement (see placement.hpp).
#include <suspension/common/error.hpp>
#include <suspension/rigid/placement.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace suspension::rigid {

Placement placement_from_name(const std::string& name) {
  if (name == "random") return Placement::random;
  if (name == "lattice") return Placement::lattice;
  if (name == "auto") return Placement::automatic;
  throw Error("placement: unknown name '" + name + "'; allowed: random, lattice, auto");
}

std::string placement_name(Placement p) {
  switch (p) {
    case Placement::random: return "random";
    case Placement::lattice: return "lattice";
    case Placement::automatic: return "auto";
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
