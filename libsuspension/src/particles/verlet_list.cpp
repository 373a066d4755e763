// Verlet list (see verlet_list.hpp): the non-template parts.
#include <suspension/particles/verlet_list.hpp>

#include <algorithm>

namespace suspension::particles {

VerletList::VerletList(double cutoff, double skin, int classes)
    : cutoff_(cutoff), skin_(skin), lists_(static_cast<std::size_t>(std::clamp(classes, 1, static_cast<int>(max_classes)))) {}

void VerletList::setup(const ChannelBox& box) { grid_.setup(box, cutoff_ + skin_); }

std::pair<std::size_t, std::size_t> PairList::chunk(int t, int chunks) const {
  const std::size_t n = offsets.empty() ? 0 : offsets.size() - 1;
  const std::size_t total = pair_count();
  // First row whose pairs start at or after the share boundary.
  auto boundary = [&](int s) -> std::size_t {
    if (s <= 0) return 0;
    if (s >= chunks) return n;
    const std::size_t target = total * static_cast<std::size_t>(s) / static_cast<std::size_t>(chunks);
    const auto it = std::lower_bound(offsets.begin(), offsets.end() - 1, target);
    return static_cast<std::size_t>(it - offsets.begin());
  };
  return {boundary(t), boundary(t + 1)};
}

bool VerletList::needs_rebuild(const std::vector<double>& x, const std::vector<double>& y,
                               int threads) const {
  if (x.size() != x_build_.size()) return true;
  const double limit2 = 0.25 * skin_ * skin_;
  const std::size_t n = x.size();
  double worst = 0.0;  // max is exact and order-independent: deterministic
#pragma omp parallel for reduction(max : worst) num_threads(threads < 1 ? 1 : threads)
  for (std::size_t i = 0; i < n; ++i) {
    const double dx = x[i] - x_build_[i], dy = y[i] - y_build_[i];
    worst = std::max(worst, dx * dx + dy * dy);
  }
  return worst > limit2;
}

}  // namespace suspension::particles
